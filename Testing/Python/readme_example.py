from vtkmodules.vtkFiltersSources import vtkSphereSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter
from surfacegeodesics import vtkSurfaceGeodesicPath

sphere = vtkSphereSource()  # radius 0.5
sphere.SetThetaResolution(64)
sphere.SetPhiResolution(32)
path = vtkSurfaceGeodesicPath()
path.SetInputConnection(sphere.GetOutputPort())
path.AddWaypoint(0.5, 0.0, 0.0)  # coordinates are projected onto the surface
path.AddWaypoint(0.0, 0.0, 0.5)
writer = vtkXMLPolyDataWriter()
writer.SetInputConnection(path.GetOutputPort())
writer.SetFileName("path.vtp")
writer.SetDataModeToBinary()  # inline data: Debian 12's VTK 9.2 misreads appended data
writer.Write()
length = path.GetOutput().GetFieldData().GetArray("GeodesicLength").GetValue(0)
print(f"{length:.12f}")  # 12 digits: the same with every VTK build tested
