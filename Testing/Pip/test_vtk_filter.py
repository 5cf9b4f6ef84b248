"""The pure-Python vtkSurfaceGeodesicPath (pip VTK) against the C++ filter on
the same inputs: outputs, defaults, errors and warnings; and its pipeline
behaviour (topology cache, waypoint lists, ports)."""
import math

import numpy as np
import pytest
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIdList, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkFiltersSources import vtkLineSource, vtkSphereSource

import surfacegeodesics
from surfacegeodesics.vtk_filter import vtkSurfaceGeodesicPath

import pip_cases
from conftest import assert_same_output

CASES = {case["name"]: case for case in pip_cases.comparison_cases()}


def test_the_package_uses_the_python_filter_with_pip_vtk():
    assert surfacegeodesics.IMPLEMENTATION == "python"
    assert surfacegeodesics.vtkSurfaceGeodesicPath is vtkSurfaceGeodesicPath


@pytest.mark.parametrize("name", sorted(CASES))
def test_same_output_as_the_cxx_filter(name, cxx_reference):
    geodesic, output = pip_cases.run(vtkSurfaceGeodesicPath, CASES[name])
    actual = pip_cases.output_arrays(output)
    assert_same_output(actual, cxx_reference.arrays(name), name)
    assert output.GetPointData().GetScalars().GetName() == "ArcLength"
    assert geodesic.GetTopologyBuildCount() == 1
    # The Length Annotation (port 1) and Endpoints (port 2) outputs.
    extra, expected = pip_cases.extra_outputs(geodesic), cxx_reference.arrays(name)
    np.testing.assert_allclose(extra.pop("markers"), expected["markers"], rtol=0, atol=1e-12, err_msg=name)
    np.testing.assert_array_equal(extra.pop("WaypointIndex"), expected["WaypointIndex"], err_msg=name)
    assert extra == cxx_reference.extra_outputs[name]
    assert extra["annotation"].startswith("Geodesic length: ") or not CASES[name].get("show_length_annotation", True)


def test_same_defaults_and_ports(cxx_reference):
    ours = pip_cases.defaults(vtkSurfaceGeodesicPath)
    theirs = dict(cxx_reference.defaults)
    # Path, Length Annotation and Endpoints outputs.
    assert ours["OutputPorts"] == 3
    assert ours == theirs


@pytest.mark.parametrize("name", sorted(pip_cases.BAD_INPUTS))
def test_same_errors_and_warnings(name, cxx_reference):
    errors, warnings, points, annotation = pip_cases.run_bad_input(vtkSurfaceGeodesicPath, name)
    expected = cxx_reference.bad_inputs[name]
    assert errors == expected["errors"]
    assert warnings == expected["warnings"]
    assert points == expected["points"]
    assert annotation == expected["annotation"]
    if errors or name == "aborted":
        # As vtkDijkstraGraphGeodesicPath leaves it: empty points and lines, not None.
        assert points == [True, 0, 0]


@pytest.mark.parametrize("name", sorted(pip_cases.DEFAULT_INPUTS))
def test_same_default_endpoints(name, cxx_reference):
    """No endpoint set: far apart on the largest piece, as the C++ filter
    finds them (GetDefaultStartPointRange, the path, EndpointSource 6)."""
    output, ours = pip_cases.run_default_endpoints(vtkSurfaceGeodesicPath, name)
    theirs = cxx_reference.default_endpoints[name]
    np.testing.assert_allclose(ours.pop("ranges"), theirs.pop("ranges"), rtol=0, atol=1e-12)
    assert ours == theirs
    expected = cxx_reference.arrays("default_" + name)
    if name == "no_input":
        assert output.GetNumberOfPoints() == 0 and len(expected["points"]) == 0
        return
    assert ours["source"] == 6 and len(expected["points"]) > 1
    assert_same_output(pip_cases.output_arrays(output), expected, name)


def test_clamped_options():
    geodesic = vtkSurfaceGeodesicPath()
    geodesic.SetMaximumIterations(-3)
    geodesic.SetConvergenceTolerance(2.5)
    assert geodesic.GetMaximumIterations() == 0
    assert geodesic.GetConvergenceTolerance() == 1.0


def sphere_pipeline():
    sphere = vtkSphereSource()
    sphere.SetThetaResolution(32)
    sphere.SetPhiResolution(16)
    geodesic = vtkSurfaceGeodesicPath()
    geodesic.SetInputConnection(sphere.GetOutputPort())
    return sphere, geodesic


def length(geodesic):
    return geodesic.GetOutput().GetFieldData().GetArray("GeodesicLength").GetValue(0)


def fresh_length(sphere, start, end):
    """The same query through a new filter (no cache)."""
    geodesic = vtkSurfaceGeodesicPath()
    geodesic.SetInputConnection(sphere.GetOutputPort())
    geodesic.UseCoordinatesOn()
    geodesic.SetStartPoint(start)
    geodesic.SetEndPoint(end)
    geodesic.Update()
    return length(geodesic)


def test_topology_is_cached_until_the_input_changes():
    sphere, geodesic = sphere_pipeline()
    geodesic.SetStartVertex(0)
    geodesic.SetEndVertex(100)
    geodesic.Update()
    geodesic.SetEndVertex(200)
    geodesic.Update()
    geodesic.UseCoordinatesOn()
    geodesic.SetStartPoint(0.5, 0, 0)
    geodesic.SetEndPoint((0, 0.5, 0))
    geodesic.Update()
    assert geodesic.GetTopologyBuildCount() == 1
    assert length(geodesic) == pytest.approx(math.pi / 4, rel=1e-2)
    sphere.SetRadius(2.0)
    geodesic.Update()
    assert geodesic.GetTopologyBuildCount() == 2
    assert length(geodesic) == fresh_length(sphere, (0.5, 0, 0), (0, 0.5, 0))
    assert length(geodesic) > 2.5  # the sphere of radius 2


def test_an_update_refills_only_the_objects_nobody_else_holds():
    # As the C++ filter (TestSurfaceGeodesicPath.AnUpdateRefillsOnlyTheObjects
    # NobodyElseHolds): the last outputs' objects are refilled when free,
    # never when a Python variable, a numpy view or a shallow copy holds them.
    sphere, geodesic = sphere_pipeline()
    geodesic.SetStartVertex(0)
    geodesic.SetEndVertex(1)
    geodesic.Update()

    def address(name):  # the array's VTK object, without keeping a reference to it
        return geodesic.GetOutput().GetPointData().GetArray(name).__this__

    first = address("ArcLength"), geodesic.GetOutput().GetPoints().__this__, \
        geodesic.GetOutput(2).GetPoints().__this__
    geodesic.SetEndVertex(20)
    geodesic.Update()
    assert (address("ArcLength"), geodesic.GetOutput().GetPoints().__this__,
            geodesic.GetOutput(2).GetPoints().__this__) == first
    length_to_20 = length(geodesic)

    held_array = geodesic.GetOutput().GetPointData().GetArray("ElementId")
    held_values = held_array.GetValue(held_array.GetNumberOfTuples() - 1)
    view = vtk_to_numpy(geodesic.GetOutput().GetPointData().GetArray("ArcLength"))
    view_copy = view.copy()
    copy, markers_copy = vtkPolyData(), vtkPolyData()
    copy.ShallowCopy(geodesic.GetOutput())
    markers_copy.ShallowCopy(geodesic.GetOutput(2))
    copy_points = vtk_to_numpy(copy.GetPoints().GetData()).copy()
    markers_points = vtk_to_numpy(markers_copy.GetPoints().GetData()).copy()
    geodesic.SetEndVertex(300)
    geodesic.Update()
    assert address("ElementId") != held_array.__this__ and address("ArcLength") != first[0]
    assert held_array.GetValue(held_array.GetNumberOfTuples() - 1) == held_values
    np.testing.assert_array_equal(view, view_copy)
    np.testing.assert_array_equal(vtk_to_numpy(copy.GetPoints().GetData()), copy_points)
    np.testing.assert_array_equal(vtk_to_numpy(markers_copy.GetPoints().GetData()), markers_points)
    assert copy.GetFieldData().GetArray("GeodesicLength").GetValue(0) == length_to_20
    del held_array, view, copy, markers_copy
    # Refilled or not, the outputs are those of a new filter.
    for end in (20, 300):
        geodesic.SetEndVertex(end)
        geodesic.Update()
        fresh = vtkSurfaceGeodesicPath()
        fresh.SetInputConnection(sphere.GetOutputPort())
        fresh.SetStartVertex(0)
        fresh.SetEndVertex(end)
        fresh.Update()
        assert_same_output(pip_cases.output_arrays(geodesic.GetOutput()),
                           pip_cases.output_arrays(fresh.GetOutput()), "refilled")
        assert pip_cases.extra_outputs(geodesic)["markers"].tolist() == \
            pip_cases.extra_outputs(fresh)["markers"].tolist()


def test_editing_a_waypoint_list_reexecutes():
    sphere, geodesic = sphere_pipeline()
    ids = vtkIdList()
    ids.InsertNextId(0)
    ids.InsertNextId(100)
    geodesic.SetWaypointIds(ids)
    geodesic.Update()
    assert geodesic.GetEndpointSource() == 3
    before = length(geodesic)
    ids.InsertNextId(300)  # through the list the caller holds, as in C++
    ids.Modified()
    geodesic.Update()
    assert length(geodesic) > before
    points = vtkPoints()
    points.InsertNextPoint(0.5, 0, 0)
    points.InsertNextPoint(0, 0, 0.5)
    geodesic.SetWaypoints(points)
    geodesic.Update()
    assert geodesic.GetEndpointSource() == 2
    geodesic.RemoveAllWaypoints()
    geodesic.RemoveAllWaypointIds()
    geodesic.Update()
    assert geodesic.GetEndpointSource() == 6  # nothing set: the far-apart defaults
    assert length(geodesic) == pytest.approx(math.pi / 2, rel=1e-2)  # pole to pole, radius 0.5
    geodesic.SetEndVertex(100)
    geodesic.Update()
    assert geodesic.GetEndpointSource() == 5
    assert geodesic.GetOutput().GetNumberOfPoints() == 0  # StartVertex -1: an error


def test_adding_waypoints_after_an_update_reexecutes():
    """AddWaypointId and AddWaypoint mark the filter modified, as the C++
    class does (vtkIdList and vtkPoints inserts fire no ModifiedEvent)."""
    sphere, geodesic = sphere_pipeline()
    geodesic.AddWaypointId(0)
    geodesic.Update()
    assert geodesic.GetOutput().GetNumberOfPoints() == 0  # one waypoint: an error
    geodesic.AddWaypointId(100)
    geodesic.Update()
    one_leg = length(geodesic)
    assert one_leg > 0
    geodesic.AddWaypointId(300)
    geodesic.Update()
    assert length(geodesic) > one_leg
    geodesic.RemoveAllWaypointIds()
    geodesic.AddWaypoint(0.5, 0, 0)
    geodesic.AddWaypoint(0, 0.5, 0)
    geodesic.Update()
    assert length(geodesic) == pytest.approx(math.pi / 4, rel=1e-2)
    geodesic.AddWaypoint(0, 0, 0.5)
    geodesic.Update()
    assert length(geodesic) == pytest.approx(math.pi / 2, rel=1e-2)


def test_a_failed_conversion_is_retried():
    """An input the converter cannot take is not remembered as converted: a
    second Update reports the same error instead of failing otherwise."""
    geodesic = vtkSurfaceGeodesicPath()
    messages = pip_cases.Messages(geodesic)
    geodesic.SetInputData(pip_cases.BAD_INPUTS["quad_point_out_of_range"][0]())
    geodesic.SetStartVertex(0)
    geodesic.SetEndVertex(4)
    geodesic.Update()
    geodesic.Modified()
    geodesic.Update()
    assert len(messages.errors) == 2 and messages.errors[0] == messages.errors[1]
    assert "100000" in messages.errors[0]
    assert geodesic.GetOutput().GetNumberOfPoints() == 0


def test_waypoints_input_port_takes_precedence():
    sphere, geodesic = sphere_pipeline()
    line = vtkLineSource()
    line.SetPoint1(0.5, 0, 0)
    line.SetPoint2(0, 0.5, 0)
    line.SetResolution(1)
    geodesic.SetWaypointsConnection(line.GetOutputPort())
    geodesic.AddWaypointId(0)
    geodesic.AddWaypointId(5)
    geodesic.Update()
    assert geodesic.GetEndpointSource() == 1
    assert length(geodesic) == pytest.approx(math.pi / 4, rel=1e-2)
    np.testing.assert_allclose(geodesic.GetOutput().GetPoint(0), (0.5, 0, 0), atol=1e-2)
