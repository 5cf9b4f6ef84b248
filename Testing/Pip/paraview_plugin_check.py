"""Loads the ParaView Python plugin (surfacegeodesics_plugin.py) in pvpython
with the pip package on PYTHONPATH, runs baseline cases through the proxy
SurfaceGeodesicPath and prints, as JSON, its property defaults, output port
count and each case's output (point count, length, arc lengths, Length
Annotation text, Endpoints count). test_paraview_plugin.py
runs this and compares with the C++ filter.

    PYTHONPATH=<pip install --target dir> pvpython paraview_plugin_check.py CASE...
"""
import inspect
import json
import os
import sys

# Debian 12's ParaView 5.11 runs Python 3.11, whose inspect module no longer
# has getargspec, which its paraview.detail.pythonalgorithm imports: every
# Python plugin fails to load there ("Failed to import
# paraview.detail.pythonalgorithm"). ParaView's own binaries are not
# affected; for this test, give it the function (same .args).
if not hasattr(inspect, "getargspec"):
    inspect.getargspec = inspect.getfullargspec

from paraview import servermanager, simple  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

import surfacegeodesics  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pip_cases  # noqa: E402

PROPERTIES = ("Global", "UseCoordinates", "StartVertex", "EndVertex", "StartPoint", "EndPoint", "ClosedLoop",
              "OutputInitialPath", "SplitLegs", "NumberOfThreads", "MaximumIterations", "ConvergenceTolerance", "WaypointIds")


def main(names):
    plugin = os.path.join(os.path.dirname(surfacegeodesics.__file__), "surfacegeodesics_plugin.py")
    simple.LoadPlugin(plugin, ns=globals())
    cases = {case["name"]: case for case in pip_cases.comparison_cases()}
    report = {"implementation": surfacegeodesics.IMPLEMENTATION, "cases": {}}
    for name in names:
        case = cases[name]
        reader = simple.XMLPolyDataReader(FileName=[pip_cases.baseline_cases.mesh_file(case)])
        reader.UpdatePipeline()
        geodesic = globals()["SurfaceGeodesicPath"](Input=reader)  # made by LoadPlugin
        if "defaults" not in report:
            report["defaults"] = {p: list(geodesic.GetPropertyValue(p)) if p in ("StartPoint", "EndPoint", "WaypointIds")
                                  else geodesic.GetPropertyValue(p) for p in PROPERTIES}
            report["bounds"] = list(reader.GetDataInformation().GetBounds())
            # The far-apart default endpoints, as the filter computes them.
            finder = surfacegeodesics.vtkSurfaceGeodesicPath()
            finder.SetInputData(servermanager.Fetch(reader))
            report["default_points"] = [list(finder.GetDefaultStartPoint()), list(finder.GetDefaultEndPoint())]
            report["output_ports"] = geodesic.SMProxy.GetNumberOfOutputPorts()
        for key, value in pip_cases.baseline_cases.plugin_properties(case).items():
            geodesic.SetPropertyWithName(key, value)
        geodesic.UpdatePipeline()
        output = servermanager.Fetch(geodesic)
        report["cases"][name] = {
            "points": output.GetNumberOfPoints(),
            "GeodesicLength": output.GetFieldData().GetArray("GeodesicLength").GetValue(0),
            "ArcLength": vtk_to_numpy(output.GetPointData().GetArray("ArcLength")).tolist(),
            "annotation": servermanager.Fetch(geodesic, idx=1).GetColumnByName("Text").GetValue(0),
            "endpoints": servermanager.Fetch(geodesic, idx=2).GetNumberOfPoints()}
        simple.Delete(geodesic)
        simple.Delete(reader)
    print("PLUGIN-REPORT " + json.dumps(report))


if __name__ == "__main__":
    main(sys.argv[1:])
