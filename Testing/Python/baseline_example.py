"""Regression-test your own pipeline against a baseline polyline.

    /usr/bin/python3 baseline_example.py [BASELINE.vtp]

The first run records the baseline (review it and commit it); every later
run compares the pipeline's path with it and exits 1 with an explanation if
they differ.
"""
import os
import sys

from surfacegeodesics import vtkGeodesicPathComparison, vtkSurfaceGeodesicPath
from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

baseline_file = sys.argv[1] if len(sys.argv) > 1 else "my_path_baseline.vtp"

# Your pipeline: a mesh and the geodesic between two picked points.
sphere = vtkSphereSource()
sphere.SetThetaResolution(64)
sphere.SetPhiResolution(32)
path = vtkSurfaceGeodesicPath()
path.SetInputConnection(sphere.GetOutputPort())
path.UseCoordinatesOn()
path.SetStartPoint(1.0, 0.0, 0.2)
path.SetEndPoint(-0.3, 0.9, 0.4)

if not os.path.exists(baseline_file):
    writer = vtkXMLPolyDataWriter()
    writer.SetInputConnection(path.GetOutputPort())
    writer.SetFileName(baseline_file)
    writer.SetDataModeToBinary()  # inline binary: VTK 9.2 cannot read back appended data
    writer.Write()
    print("recorded the baseline", baseline_file)

baseline = vtkXMLPolyDataReader()
baseline.SetFileName(baseline_file)
comparison = vtkGeodesicPathComparison()
comparison.SetInputConnection(0, path.GetOutputPort())  # the result
comparison.SetBaselineConnection(baseline.GetOutputPort())
comparison.SetLengthTolerance(1e-6)  # relative
comparison.SetHausdorffTolerance(1e-6)  # absolute, in the mesh's units
comparison.Update()
print(comparison.GetReport())
sys.exit(0 if comparison.GetPassed() else 1)
