"""vtkSurfaceGeodesicPath in Python, for VTK from pip (the vtk wheel ships no
headers, so the C++ module cannot be built against it). It has the C++
class's properties, defaults, ports, output and error behaviour (see
Filters/Geodesic/vtkSurfaceGeodesicPath.h): errors go to the ErrorEvent (or
VTK's output window) and leave an empty output (an empty vtkPoints and
empty line cells, as vtkDijkstraGraphGeodesicPath leaves it); the topology
is built once per input and reused while only endpoints or options change.

Not mirrored: the MPI gather of the C++ filter (pip VTK has no MPI
controller), PrintSelf."""
from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
from vtkmodules.vtkCommonCore import (VTK_DOUBLE, vtkCommand, vtkIdList, vtkObject, vtkOutputWindow,
                                      vtkPoints)
from vtkmodules.vtkCommonDataModel import vtkDataObject, vtkDataSet, vtkPointSet, vtkPolyData, vtkTable
from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm, vtkDemandDrivenPipeline

from . import _core
from .mesh import GeodesicMesh
from .vtk_arrays import OutputReuse
from .vtk_annotation import annotation_text, set_annotation_text, waypoint_markers
from .vtk_surface import Welding, convert_dataset, empty_output, path_polydata
from .vtk_properties import define_properties

_REQUEST_DATA = vtkDemandDrivenPipeline.REQUEST_DATA()


class _TopologyCache:
    """The mesh of the last input, keyed on its address, modification time and
    the welding setting (as vtkSurfaceGeodesicTopology.cxx)."""

    def __init__(self):
        self.key = None
        self.mesh = None
        self.triangle_cell = None
        self.welding = None
        self.error = None

    def update(self, polydata, merge, tolerance, warnings):
        """Rebuilds for a new or modified input; returns True if it did."""
        key = (polydata.__this__, polydata.GetMTime(), bool(merge), float(tolerance))
        if key == self.key:
            return False
        self.key, self.mesh, self.triangle_cell, self.welding, self.error = key, None, None, None, None
        self.points = None
        try:
            surface = convert_dataset(polydata)
            if surface.n_verts + surface.n_lines > 0:
                warnings.append("The input's %d vertex and %d line cells are ignored: only polygons "
                                "and triangle strips define the surface." % (surface.n_verts, surface.n_lines))
            if surface.skipped_cells > 0:
                warnings.append("%d polygons or strips with fewer than 3 points are ignored."
                                % surface.skipped_cells)
            if surface.fan_triangulated > 0:
                warnings.append(_core.fanned_polygons_warning(surface.fan_triangulated))
            # Computed either way: with welding off, the coincident count is
            # what tells a soup apart from a surface that is really slit.
            self.welding = Welding(surface, merge, tolerance)
            self.mesh = GeodesicMesh(surface.points, self.welding.triangles, warn=False, merge_tolerance=None,
                                     representative=self.welding.representative)
            warnings.extend(self.mesh.warnings)
            self.triangle_cell = surface.triangle_cell
            self.points = surface.points
        except ValueError as error:
            self.error = str(error)
        except BaseException:
            self.key = None  # not a valid build of this input: the next update tries again
            raise
        return True

    def soup_hint(self):
        """The sentence appended to errors when welding is off and the input
        has coincident points (SurfaceTopology::SoupHint), else ""."""
        if self.welding is None or self.welding.merged or self.welding.coincident == 0:
            return ""
        return (" The input looks like a triangle soup: %d of its %d points coincide exactly with "
                "another point, so the faces there are not connected; turn MergeCoincidentPoints on "
                "(the default) to weld them." % (self.welding.coincident,
                                                 self.mesh.n_points if self.mesh else 0))


@define_properties
class vtkSurfaceGeodesicPath(VTKPythonAlgorithmBase):
    """Exact locally-shortest geodesic path on a triangulated surface
    (input port 0: any vtkDataSet, its outer surface for non-polygonal data;
    optional port 1: a vtkPointSet of waypoints)."""

    def __init__(self):
        VTKPythonAlgorithmBase.__init__(self, nInputPorts=2, nOutputPorts=3, outputType="vtkPolyData")
        self._annotation = None  # port 1 during RequestData
        self._values = dict(self._defaults)
        self._waypoint_ids = None
        self._waypoints = None
        self._observed = {}
        self._cache = _TopologyCache()
        # The objects of the last outputs, refilled when nobody else holds them.
        self._path_objects, self._marker_objects = OutputReuse(), OutputReuse()
        self._annotation_objects = OutputReuse()
        # Those of the empty outputs every update starts from (and fails with).
        self._empty_path_objects, self._empty_marker_objects = OutputReuse(), OutputReuse()
        self._topology_build_count = 0
        self._endpoint_source = 0
        self._defaults_key = None
        self._default_points = ((0.0, 0.0, 0.0), (1.0, 1.0, 1.0))
        # The message of the last run's error, None if it succeeded (Python
        # only: the PyVista functions raise it).
        self.last_error = None

    # Ports, and the vtkPolyDataAlgorithm conveniences the C++ class has.
    def FillInputPortInformation(self, port, info):
        if port == 0:
            info.Set(vtkAlgorithm.INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet")
        else:
            info.Set(vtkAlgorithm.INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet")
            info.Set(vtkAlgorithm.INPUT_IS_OPTIONAL(), 1)
        return 1

    def FillOutputPortInformation(self, port, info):
        # Path (0), Length Annotation (1, a vtkTable), Endpoints (2).
        info.Set(vtkDataObject.DATA_TYPE_NAME(), "vtkTable" if port == 1 else "vtkPolyData")
        return 1

    def GetAnnotationOutput(self):
        return self.GetOutputDataObject(1)

    def GetWaypointMarkersOutput(self):
        return self.GetOutputDataObject(2)

    def SetInputData(self, *args):
        port, data = (0, args[0]) if len(args) == 1 else args
        self.SetInputDataObject(port, data)

    def GetOutput(self, port=0):
        return self.GetOutputDataObject(port)

    def GetInput(self, port=0):
        return self.GetInputDataObject(port, 0) if self.GetNumberOfInputConnections(port) else None

    def SetWaypointsConnection(self, output):
        self.SetInputConnection(1, output)

    def SetWaypointsData(self, data):
        self.SetInputDataObject(1, data)

    # Waypoint lists: changes to them modify the filter, like the C++ GetMTime.
    def _observe(self, name, obj):
        old = getattr(self, name)
        if old is obj:
            return
        if old is not None:
            old.RemoveObserver(self._observed.pop(name))
        setattr(self, name, obj)
        if obj is not None:
            self._observed[name] = obj.AddObserver(vtkCommand.ModifiedEvent, lambda *_: self.Modified())
        self.Modified()

    def SetWaypointIds(self, ids):
        self._observe("_waypoint_ids", ids)

    def GetWaypointIds(self):
        return self._waypoint_ids

    def AddWaypointId(self, point_id):
        if self._waypoint_ids is None:
            self._observe("_waypoint_ids", vtkIdList())
        self._waypoint_ids.InsertNextId(point_id)
        self.Modified()  # InsertNextId fires no ModifiedEvent

    def RemoveAllWaypointIds(self):
        self._observe("_waypoint_ids", None)

    def SetWaypoints(self, points):
        self._observe("_waypoints", points)

    def GetWaypoints(self):
        return self._waypoints

    def AddWaypoint(self, x, y, z):
        if self._waypoints is None:
            points = vtkPoints()
            points.SetDataType(VTK_DOUBLE)
            self._observe("_waypoints", points)
        self._waypoints.InsertNextPoint(x, y, z)
        self.Modified()  # InsertNextPoint fires no ModifiedEvent

    def RemoveAllWaypoints(self):
        self._observe("_waypoints", None)

    # The far-apart default endpoints as coordinates, for the GUI's Start and
    # End Point defaults ((0, 0, 0) and (1, 1, 1) without a usable input).
    def _update_default_endpoints(self):
        data = self.GetInputDataObject(0, 0) if self.GetNumberOfInputConnections(0) else None
        surface = data if isinstance(data, vtkDataSet) else None
        key = (surface.__this__, surface.GetMTime()) if surface is not None else None
        if key is not None and key == self._defaults_key:
            return
        self._defaults_key = key
        self._default_points = ((0.0, 0.0, 0.0), (1.0, 1.0, 1.0))
        if surface is None or surface.GetNumberOfPoints() == 0:
            return
        self._update_topology(surface)  # the topology RequestData then reuses
        ends = self._cache.mesh.default_endpoints() if self._cache.mesh else None
        if ends is not None:
            self._default_points = tuple(tuple(float(c) for c in self._cache.points[v]) for v in ends)

    def GetDefaultStartPoint(self):
        self._update_default_endpoints()
        return self._default_points[0]

    def GetDefaultEndPoint(self):
        self._update_default_endpoints()
        return self._default_points[1]

    def GetDefaultStartPointRange(self):
        return tuple(c for x in self.GetDefaultStartPoint() for c in (x, x))

    def GetDefaultEndPointRange(self):
        return tuple(c for x in self.GetDefaultEndPoint() for c in (x, x))

    def GetTopologyBuildCount(self):
        return self._topology_build_count

    def GetEndpointSource(self):
        return self._endpoint_source

    # Messages: vtkErrorMacro / vtkWarningMacro do this in C++.
    def _report(self, event, kind, message):
        text = "%s: In %s\n%s (%s): %s\n\n" % (kind, __file__, type(self).__name__, self.__this__, message)
        if self.HasObserver(event):
            self.InvokeEvent(event, text)
        elif vtkObject.GetGlobalWarningDisplay():
            window = vtkOutputWindow.GetInstance()
            (window.DisplayErrorText if kind == "ERROR" else window.DisplayWarningText)(text)

    def _fail(self, output, message):
        message += self._cache.soup_hint()
        self.last_error = message
        self._report(vtkCommand.ErrorEvent, "ERROR", message)
        empty_output(output, self._empty_path_objects)
        if self._values["ShowLengthAnnotation"] and self._annotation is not None:
            set_annotation_text(self._annotation, "No geodesic path: " + message,
                                self._annotation_objects)
        return 1

    def _waypoint_list(self, in_info):
        """(source, [(name, id or point)]) in the documented order of precedence."""
        if self.GetNumberOfInputConnections(1) > 0:
            self._endpoint_source = 1
            data = vtkPointSet.GetData(in_info[1], 0)
            points = data.GetPoints() if data else None
            if points is None or points.GetNumberOfPoints() == 0:
                raise ValueError("The Waypoints input (port 1) has no points: give it at least two, "
                                 "or disconnect it to use the other endpoint settings.")
            return "the Waypoints input (port 1)", [("Waypoints input point %d" % i, points.GetPoint(i))
                                                    for i in range(points.GetNumberOfPoints())]
        if self._waypoints is not None and self._waypoints.GetNumberOfPoints() > 0:
            self._endpoint_source = 2
            return "Waypoints", [("Waypoints point %d" % i, self._waypoints.GetPoint(i))
                                 for i in range(self._waypoints.GetNumberOfPoints())]
        if self._waypoint_ids is not None and self._waypoint_ids.GetNumberOfIds() > 0:
            self._endpoint_source = 3
            return "WaypointIds", [("WaypointIds[%d]" % i, self._waypoint_ids.GetId(i))
                                   for i in range(self._waypoint_ids.GetNumberOfIds())]
        if self._values["UseCoordinates"]:
            self._endpoint_source = 4
            return "StartPoint/EndPoint", [("StartPoint", self._values["StartPoint"]),
                                           ("EndPoint", self._values["EndPoint"])]
        if self._values["StartVertex"] == -1 and self._values["EndVertex"] == -1:
            # Nothing set: a path that shows something on the first run.
            self._endpoint_source = 6
            ends = self._cache.mesh.default_endpoints()
            if ends is None:
                raise ValueError("")
            return "the default endpoints (far apart on the largest piece)", [
                ("default start", ends[0]), ("default end", ends[1])]
        self._endpoint_source = 5
        return "StartVertex/EndVertex", [("StartVertex", self._values["StartVertex"]),
                                         ("EndVertex", self._values["EndVertex"])]

    def _update_topology(self, surface):
        """Rebuilds the topology if needed (reporting the build's warnings);
        False when the input has no usable topology."""
        warnings = []
        if self._cache.update(surface, self._values["MergeCoincidentPoints"],
                              self._values["MergeTolerance"], warnings):
            self._topology_build_count += 1
            for warning in warnings:
                self._report(vtkCommand.WarningEvent, "Warning", warning)
        return not self._cache.error

    # The core calls back into Python (the GIL taken) a dozen times a path to
    # report progress, a tenth of a short path's time: only when someone
    # observes the ProgressEvent (ParaView does; it is also how a run is
    # aborted, AbortExecuteOn() from an observer).
    def _progress(self, fraction):
        self.UpdateProgress(0.05 + 0.9 * fraction)
        return not self.GetAbortExecute()

    def ProcessRequest(self, request, in_info, out_info):
        # The filter only implements RequestData: the base class's dispatch
        # tests each of the Update's half-dozen requests against four keys.
        if request.Has(_REQUEST_DATA):
            return self.RequestData(request, in_info, out_info)
        return 1

    def RequestData(self, request, in_info, out_info):
        output = vtkPolyData.GetData(out_info, 0)
        self._annotation = vtkTable.GetData(out_info, 1)
        markers = vtkPolyData.GetData(out_info, 2)
        empty_output(output, self._empty_path_objects)
        empty_output(markers, self._empty_marker_objects)
        set_annotation_text(self._annotation, "", self._annotation_objects)
        self._endpoint_source = 0
        self.last_error = None
        # Every error leaves the output empty and returns 1, so that a bad
        # endpoint does not break the pipeline downstream.
        surface = vtkDataSet.GetData(in_info[0], 0)
        if surface is None:
            return self._fail(output, "No input surface: connect a dataset with a surface to input port 0.")
        if not self._update_topology(surface):
            return self._fail(output, self._cache.error)
        self.UpdateProgress(0.05)
        v = self._values
        try:
            source, waypoints = self._waypoint_list(in_info)
            path = self._cache.mesh.compute(
                waypoints, source, closed_loop=v["ClosedLoop"], global_=v["Global"],
                max_iterations=v["MaximumIterations"],
                convergence_tolerance=v["ConvergenceTolerance"], initial_path=v["OutputInitialPath"],
                progress=self._progress if self.HasObserver(vtkCommand.ProgressEvent) else None,
                warn=False, threads=v["NumberOfThreads"])
        except ValueError as error:
            if getattr(error, "cancelled", False) and self.GetAbortExecute():
                # AbortExecuteOn() during the run: an empty output, as VTK's
                # filters leave it; not an error (as in the C++ filter).
                empty_output(output, self._empty_path_objects)
                return 1
            return self._fail(output, str(error))
        if self.GetAbortExecute():
            empty_output(output, self._empty_path_objects)
            return 1
        for warning in path.warnings:
            self._report(vtkCommand.WarningEvent, "Warning", warning)
        path_polydata(path, self._cache.triangle_cell, v["SplitLegs"], self._cache.welding, output,
                      self._path_objects)
        waypoint_markers(path, v["ClosedLoop"], markers, self._marker_objects)
        if v["ShowLengthAnnotation"]:
            # length_annotation(output)'s text, from the path (not read back).
            text = annotation_text(path.length, float(path.globally_shortest), float(path.locally_shortest))
            set_annotation_text(self._annotation, text, self._annotation_objects)
        self.UpdateProgress(1.0)
        return 1

