"""One baseline case through the ParaView plugin: XMLPolyDataReader ->
SurfaceGeodesicPath (properties from cases.json) in pvpython, the output
fetched and compared with the committed baseline by vtkGeodesicPathComparison.

    pvpython TestPluginBaselines.py CASE

with SURFACEGEODESICS_PLUGIN set to the plugin library and PYTHONPATH to the
build's site-packages.
"""
import os
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin, XMLPolyDataReader

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import baseline_cases as bc  # noqa: E402
from surfacegeodesics import vtkGeodesicPathComparison  # noqa: E402
from geodesic_compare_checks import Checks  # noqa: E402


def main(name):
    defaults, case = bc.find_case(name)
    check = Checks("pvpython " + name)
    print("case %s: %s, %s" % (name, case["mesh"], case["description"]))
    # ns must be a non-empty namespace (an empty dict is skipped): globals().
    namespace = globals()
    LoadPlugin(os.environ["SURFACEGEODESICS_PLUGIN"], remote=False, ns=namespace)
    check.true("SurfaceGeodesicPath" in namespace, "the plugin defines SurfaceGeodesicPath")

    reader = XMLPolyDataReader(FileName=[bc.mesh_file(case)])
    properties = bc.plugin_properties(case)
    print("properties:", properties)
    path = namespace["SurfaceGeodesicPath"](Input=reader, **properties)
    path.UpdatePipeline()
    result = servermanager.Fetch(path)
    check.true(path.GetDataInformation().GetNumberOfPoints() == result.GetNumberOfPoints(),
               "the proxy's data information agrees with the fetched output")
    for problem in bc.case_problems(case, result):
        check.fail("result: " + problem)

    baseline = bc.read_polydata(bc.baseline_file(case))
    comparison = bc.make_comparison(defaults, case)
    passed = comparison.Compare(result, baseline)
    print(comparison.GetReport())
    check.true(passed, "the plugin's path matches the baseline (report above)")

    # The plugin runs the same filter: identical to the Python wrapping.
    direct = bc.run_case(case)
    exact = vtkGeodesicPathComparison()
    exact.SetLengthTolerance(0.0)
    exact.SetHausdorffTolerance(0.0)
    exact.SetArcLengthTolerance(0.0)
    check.true(exact.Compare(result, direct),
               "plugin and Python wrapping give the same path: " + exact.GetReport())
    return check.finish()


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: pvpython TestPluginBaselines.py CASE")
    sys.exit(main(sys.argv[1]))
