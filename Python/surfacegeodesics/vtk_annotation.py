"""The Length Annotation (output port 1, a vtkTable) and Endpoints (output
port 2) outputs of the pure-Python filter, as the C++ filter makes them
(Filters/Geodesic/vtkSurfaceGeodesicAnnotation.cxx and BuildWaypointMarkers
in vtkSurfaceGeodesicConversion.cxx)."""
import numpy as np
from vtkmodules.vtkCommonCore import vtkIntArray, vtkStringArray
from vtkmodules.vtkCommonDataModel import vtkPolyData

from . import _core
from .vtk_arrays import OutputReuse


def _field_value(path, name):
    """The field value, or -1 when the array is missing."""
    array = path.GetFieldData().GetArray(name)
    return array.GetTuple1(0) if array is not None and array.GetNumberOfTuples() > 0 else -1.0


def length_annotation(path):
    """'Geodesic length: L (verdict)' for a path output, '' for an empty one."""
    length = _field_value(path, "GeodesicLength") if path is not None else -1.0
    if path is None or path.GetNumberOfPoints() == 0 or length < 0.0:
        return ""
    return annotation_text(length, _field_value(path, "GloballyShortest"),
                           _field_value(path, "LocallyShortest"))


def annotation_text(length, global_, local):
    """The annotation of a path of `length` whose GloballyShortest and
    LocallyShortest values are global_ and local (-1 when missing, as in
    outputs of older versions (files), which have no GloballyShortest): the
    core's sentence (geodesic::lengthAnnotationText), as the C++ filter's."""
    return _core.length_annotation_text(float(length), float(global_), float(local))


def set_annotation_text(table, text, reuse=None):
    """The table's one string column "Text" with one row, from `reuse`
    (vtk_arrays.OutputReuse, the filter's for this output; a new column by
    default)."""
    table.Initialize()
    table.AddColumn((reuse or OutputReuse()).value(vtkStringArray, text, "Text"))


def waypoint_markers(path, closed_loop, markers=None, reuse=None):
    """A vertex cell at every waypoint of `path` (a GeodesicPath), with the
    point array WaypointIndex; a closed loop does not repeat its first. Made
    in `markers` (an empty vtkPolyData, a new one by default), returned, with
    the objects of `reuse` (vtk_arrays.OutputReuse; new ones by default)."""
    reuse = reuse or OutputReuse()
    indices = [int(i) for i in path.leg_starts]
    if not indices or indices[0] != 0:
        indices.insert(0, 0)
    last = len(path.points) - 1
    if not closed_loop and last > indices[-1]:
        indices.append(last)
    count = np.arange(len(indices))
    if markers is None:
        markers = vtkPolyData()
    markers.SetPoints(reuse.points(path.points[indices]))
    markers.SetVerts(reuse.cells(np.arange(len(indices) + 1), count))
    markers.GetPointData().AddArray(reuse.array(vtkIntArray, count, "WaypointIndex"))
    return markers
