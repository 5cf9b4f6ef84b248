"""The baseline cases of cases.json: load them, run one through
vtkSurfaceGeodesicPath, read and write baseline polylines, and configure a
vtkGeodesicPathComparison with a case's tolerances.

Shared by the tests (TestBaselines.py, TestPluginBaselines.py) and by the
regeneration command (regenerate_baselines.py, via
Tools/regenerate-baselines.sh), so that both read the same table.

Needs `surfacegeodesics` on PYTHONPATH (the build's site-packages). The pip
package's tests (Testing/Pip) use load_cases, configure_filter and
read_polydata with the pip package, which has no vtkGeodesicPathComparison:
hence the imports inside run_case and make_comparison.
"""
import json
import os
import re

from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand, vtkIdList, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

BASELINE_DIR = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(BASELINE_DIR))
DATA_DIR = os.environ.get("SURFACEGEODESICS_DATA_DIR", os.path.join(ROOT, "Data"))
CASES_FILE = os.path.join(BASELINE_DIR, "cases.json")

# The keys a case may have: endpoints (exactly one way), options, tolerances.
ENDPOINT_KEYS = {"start_vertex", "end_vertex", "waypoint_ids", "start_point", "end_point",
                 "waypoints"}
OPTION_KEYS = {"global", "closed_loop", "split_legs", "output_initial_path",
               "maximum_iterations", "convergence_tolerance"}
TOLERANCE_KEYS = {"point_count", "length", "hausdorff", "arc_length"}
OTHER_KEYS = {"name", "mesh", "description", "tolerances", "through_vertex"}


class ReadError(RuntimeError):
    pass


def load_cases():
    """(default tolerances, list of cases) from cases.json, checked for typos."""
    with open(CASES_FILE) as f:
        table = json.load(f)
    defaults = table["tolerances"]
    if set(defaults) != TOLERANCE_KEYS:
        raise ValueError("cases.json: tolerances must have exactly " + ", ".join(TOLERANCE_KEYS))
    names = set()
    for case in table["cases"]:
        unknown = set(case) - ENDPOINT_KEYS - OPTION_KEYS - OTHER_KEYS
        if unknown:
            raise ValueError("case %s: unknown keys %s" % (case.get("name"), sorted(unknown)))
        if case["name"] in names:
            raise ValueError("duplicate case name " + case["name"])
        names.add(case["name"])
        unknown = set(case.get("tolerances", {})) - TOLERANCE_KEYS
        if unknown:
            raise ValueError("case %s: unknown tolerances %s" % (case["name"], sorted(unknown)))
    return defaults, table["cases"]


def find_case(name):
    defaults, cases = load_cases()
    for case in cases:
        if case["name"] == name:
            return defaults, case
    raise KeyError("no case %r in %s" % (name, CASES_FILE))


def baseline_file(case):
    return os.path.join(BASELINE_DIR, case["name"] + ".vtp")


def mesh_file(case):
    return os.path.join(DATA_DIR, case["mesh"])


def read_polydata(path):
    """Reads a .vtp; raises ReadError with VTK's message when it cannot."""
    if not os.path.isfile(path):
        raise ReadError("no such file: " + path)
    reader = vtkXMLPolyDataReader()
    errors = []

    def on_error(caller, event, text=None):
        # "ERROR: In file.cxx, line N\nvtkClass (0x...): message" -> "vtkClass: message"
        lines = [l for l in (text or "").strip().splitlines() if not l.startswith("ERROR: In ")]
        line = lines[0] if lines else ""
        errors.append(re.sub(r" \(0x[0-9a-f]+\)", "", line).split(" for request:")[0])
    on_error.CallDataType = VTK_STRING
    reader.AddObserver(vtkCommand.ErrorEvent, on_error)
    reader.GetExecutive().AddObserver(vtkCommand.ErrorEvent, on_error)
    reader.SetFileName(path)
    reader.Update()
    if errors or reader.GetErrorCode() != 0:
        raise ReadError("cannot read %s: %s (a .vtp in appended mode cannot be read by VTK 9.2 "
                        "on Debian 12: write it with SetDataModeToBinary())"
                        % (path, "; ".join(errors) or "read error"))
    data = vtkPolyData()
    data.DeepCopy(reader.GetOutput())
    return data


def write_polydata(data, path):
    """Writes a small, deterministic .vtp: inline binary (not appended, which
    Debian 12's VTK 9.2 cannot read back), zlib, 32-bit ids."""
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(data)
    writer.SetDataModeToBinary()
    writer.SetCompressorTypeToZLib()
    writer.SetIdTypeToInt32()
    if writer.Write() != 1:
        raise RuntimeError("could not write " + path)


def configure_filter(geodesic, case):
    """Sets the endpoints and options of `case` on a vtkSurfaceGeodesicPath."""
    ways = [k for k in ("waypoint_ids", "waypoints") if k in case]
    if "start_vertex" in case or "end_vertex" in case:
        ways.append("start_vertex/end_vertex")
        geodesic.SetStartVertex(case["start_vertex"])
        geodesic.SetEndVertex(case["end_vertex"])
    if "start_point" in case or "end_point" in case:
        ways.append("start_point/end_point")
        geodesic.UseCoordinatesOn()
        geodesic.SetStartPoint(case["start_point"])
        geodesic.SetEndPoint(case["end_point"])
    if len(ways) != 1:
        raise ValueError("case %s: give the endpoints one way, not %s" % (case["name"], ways))
    if "waypoint_ids" in case:
        ids = vtkIdList()
        for i in case["waypoint_ids"]:
            ids.InsertNextId(i)
        geodesic.SetWaypointIds(ids)
    if "waypoints" in case:
        points = vtkPoints()
        points.SetDataTypeToDouble()
        for p in case["waypoints"]:
            points.InsertNextPoint(p)
        geodesic.SetWaypoints(points)
    geodesic.SetGlobal(case.get("global", True))
    geodesic.SetClosedLoop(case.get("closed_loop", False))
    geodesic.SetSplitLegs(case.get("split_legs", False))
    geodesic.SetOutputInitialPath(case.get("output_initial_path", False))
    if "maximum_iterations" in case:
        geodesic.SetMaximumIterations(case["maximum_iterations"])
    if "convergence_tolerance" in case:
        geodesic.SetConvergenceTolerance(case["convergence_tolerance"])
    return geodesic


def run_case(case):
    """The case's mesh through vtkSurfaceGeodesicPath: (the output, a copy)."""
    from surfacegeodesics import vtkSurfaceGeodesicPath
    geodesic = configure_filter(vtkSurfaceGeodesicPath(), case)
    geodesic.SetInputData(read_polydata(mesh_file(case)))
    geodesic.Update()
    result = vtkPolyData()
    result.DeepCopy(geodesic.GetOutput())
    return result


def tolerances(defaults, case):
    t = dict(defaults)
    t.update(case.get("tolerances", {}))
    return t


def make_comparison(defaults, case):
    """A vtkGeodesicPathComparison with the case's tolerances."""
    from surfacegeodesics import vtkGeodesicPathComparison
    t = tolerances(defaults, case)
    comparison = vtkGeodesicPathComparison()
    comparison.SetPointCountTolerance(t["point_count"])
    comparison.SetLengthTolerance(t["length"])
    comparison.SetHausdorffTolerance(t["hausdorff"])
    comparison.SetArcLengthTolerance(t["arc_length"])
    return comparison


def plugin_properties(case):
    """The case as properties of the ParaView proxy SurfaceGeodesicPath.

    Raises ValueError for coordinate waypoint lists, which the proxy takes
    only through its Waypoints input."""
    if "waypoints" in case:
        raise ValueError("case %s: coordinate waypoints need the Waypoints input" % case["name"])
    props = {
        "Global": int(case.get("global", True)),
        "ClosedLoop": int(case.get("closed_loop", False)),
        "SplitLegs": int(case.get("split_legs", False)),
        "OutputInitialPath": int(case.get("output_initial_path", False)),
    }
    if "maximum_iterations" in case:
        props["MaximumIterations"] = case["maximum_iterations"]
    if "convergence_tolerance" in case:
        props["ConvergenceTolerance"] = case["convergence_tolerance"]
    if "waypoint_ids" in case:
        props["WaypointIds"] = list(case["waypoint_ids"])
    if "start_vertex" in case:
        props.update(UseCoordinates=0, StartVertex=case["start_vertex"],
                     EndVertex=case["end_vertex"])
    if "start_point" in case:
        props.update(UseCoordinates=1, StartPoint=case["start_point"],
                     EndPoint=case["end_point"])
    return props


def case_problems(case, result):
    """What is wrong with a case's result regardless of its baseline: empty,
    not locally shortest (unless it is the initial edge path), not certified
    globally shortest in the global mode, or missing
    the case's through_vertex. A baseline is only written for a result
    without problems."""
    problems = []
    n = result.GetNumberOfPoints()
    if n < 2:
        return ["the filter produced %d points (did it report an error?)" % n]
    locally = result.GetFieldData().GetArray("LocallyShortest")
    if not case.get("output_initial_path", False) and (locally is None or locally.GetValue(0) != 1):
        problems.append("the path is not locally shortest")
    globally = result.GetFieldData().GetArray("GloballyShortest")
    if (case.get("global", True) and not case.get("output_initial_path", False)
            and (globally is None or globally.GetValue(0) != 1)):
        problems.append("the path is not certified globally shortest")
    if "through_vertex" in case:
        types = result.GetPointData().GetArray("ElementType")
        ids = result.GetPointData().GetArray("ElementId")
        hits = [i for i in range(1, n - 1)
                if types.GetValue(i) == 0 and ids.GetValue(i) == case["through_vertex"]]
        if not hits:
            problems.append("the path does not pass through vertex %d" % case["through_vertex"])
    return problems
