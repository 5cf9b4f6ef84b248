"""The Length Annotation (output port 1, a vtkTable) and Endpoints (output
port 2) outputs of the pure-Python filter, as the C++ filter makes them
(Filters/Geodesic/vtkSurfaceGeodesicAnnotation.cxx and BuildWaypointMarkers
in vtkSurfaceGeodesicConversion.cxx)."""
import numpy as np
from vtkmodules.util.numpy_support import numpy_to_vtk
from vtkmodules.vtkCommonCore import VTK_DOUBLE, vtkIntArray, vtkPoints, vtkStringArray
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData


def _field_value(path, name):
    """The field value, or -1 when the array is missing."""
    array = path.GetFieldData().GetArray(name)
    return array.GetTuple1(0) if array is not None and array.GetNumberOfTuples() > 0 else -1.0


def length_annotation(path):
    """'Geodesic length: L (verdict)' for a path output, '' for an empty one."""
    length = _field_value(path, "GeodesicLength") if path is not None else -1.0
    if path is None or path.GetNumberOfPoints() == 0 or length < 0.0:
        return ""
    global_ = _field_value(path, "GloballyShortest")
    local = _field_value(path, "LocallyShortest")
    # GloballyShortest is missing from outputs of older versions (files).
    if global_ == 1.0:
        verdict = "certified globally shortest"
    elif local != 1.0:
        verdict = "not fully relaxed"
    elif global_ == 0.0:
        verdict = "locally shortest, not certified globally shortest"
    else:
        verdict = "locally shortest"
    return "Geodesic length: %.6g (%s)" % (length, verdict)


def set_annotation_text(table, text):
    """The table's one string column "Text" with one row."""
    column = vtkStringArray()
    column.SetName("Text")
    column.SetNumberOfValues(1)
    column.SetValue(0, text)
    table.Initialize()
    table.AddColumn(column)


def waypoint_markers(path, closed_loop):
    """A vertex cell at every waypoint of `path` (a GeodesicPath), with the
    point array WaypointIndex; a closed loop does not repeat its first."""
    indices = [int(i) for i in path.leg_starts]
    if not indices or indices[0] != 0:
        indices.insert(0, 0)
    last = len(path.points) - 1
    if not closed_loop and last > indices[-1]:
        indices.append(last)
    points = vtkPoints()
    points.SetData(numpy_to_vtk(np.ascontiguousarray(path.points[indices], dtype=np.float64),
                                deep=True, array_type=VTK_DOUBLE))
    vertices = vtkCellArray()
    waypoint_index = vtkIntArray()
    waypoint_index.SetName("WaypointIndex")
    for k in range(len(indices)):
        vertices.InsertNextCell(1)
        vertices.InsertCellPoint(k)
        waypoint_index.InsertNextValue(k)
    markers = vtkPolyData()
    markers.SetPoints(points)
    markers.SetVerts(vertices)
    markers.GetPointData().AddArray(waypoint_index)
    return markers
