"""Surface Geodesic Path in pvbatch under MPI: the surface split across the
ranks gives the same path as the serial filter.

Run as: mpiexec -n 2 pvbatch TestPluginParallel.py MESH.vtp (the plugin
library in SURFACEGEODESICS_PLUGIN, the surfacegeodesics package on
PYTHONPATH). MESH is read with the XML reader (all of it lands on rank 0),
redistributed with D3 and turned back into polygons with Extract Surface, so
that every rank holds a part of the surface; the test checks that it does,
then that the path on the split surface has the length the Python wrapping of
the filter computes serially on the whole mesh (within 1e-9 relative), for
coordinates, vertex ids and the Waypoints input, on pieces with global point
ids (D3's) and on pieces without any ids (merged by coordinates), that the
path is on rank 0 only, and that moving an endpoint does not rebuild the
gathered topology.
"""
import math
import os
import sys
import textwrap
from collections import Counter

from paraview import servermanager
from paraview import simple as pvs

# Everything runs inside main(): the Programmable Filter's script runs in this
# interpreter (rank 0) and star-imports numpy and numpy_interface.algorithms
# into the main module, replacing globals such as abs, all, max, min, sum or
# split; hence local variables, math.fsum and math.fabs.

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAIL:", message)


def field_value(data, name):
    array = data.GetFieldData().GetArray(name)
    return array.GetValue(0) if array is not None and array.GetNumberOfTuples() else None


def polyline_length(data):
    """Length of the polylines of `data`, from their points."""
    total = 0.0
    for c in range(data.GetNumberOfCells()):
        ids = data.GetCell(c).GetPointIds()
        for k in range(ids.GetNumberOfIds() - 1):
            a, b = data.GetPoint(ids.GetId(k)), data.GetPoint(ids.GetId(k + 1))
            total += math.sqrt(math.fsum((x - y) ** 2 for x, y in zip(a, b)))
    return total


def main():
    mesh = sys.argv[1]
    ranks = servermanager.ActiveConnection.GetNumberOfDataPartitions()
    print("ranks:", ranks)
    check(ranks == 2, "runs on 2 MPI ranks (mpiexec -n 2), got %d" % ranks)

    # pvbatch loads the plugin on every rank.
    pvs.LoadPlugin(os.environ["SURFACEGEODESICS_PLUGIN"], remote=True)
    check(hasattr(pvs, "SurfaceGeodesicPath"), "LoadPlugin defines SurfaceGeodesicPath")

    reader = pvs.XMLPolyDataReader(FileName=[mesh])
    reader.UpdatePipeline()
    whole_cells = reader.GetDataInformation().GetNumberOfCells()
    whole_points = reader.GetDataInformation().GetNumberOfPoints()
    print("whole mesh: %d cells, %d points" % (whole_cells, whole_points))

    # Split the surface: D3 spreads the cells over the ranks (and numbers the
    # points with global ids), Extract Surface makes polygons of them again.
    pieces = pvs.ExtractSurface(Input=pvs.D3(Input=reader))

    # Process Id Scalars marks every point of a piece with its rank; a cell's
    # rank is that of its first point (the fetched pieces share no point).
    owners = servermanager.Fetch(pvs.ProcessIdScalars(Input=pieces))
    point_rank = owners.GetPointData().GetArray("ProcessId")
    ghosts = owners.GetCellData().GetArray("vtkGhostType")
    cells_per_rank = Counter(int(point_rank.GetValue(owners.GetCell(c).GetPointId(0)))
                             for c in range(owners.GetNumberOfCells()))
    owned = len([c for c in range(owners.GetNumberOfCells())
                 if ghosts is None or not ghosts.GetValue(c) & 1])
    print("cells per rank (ghost cells included):", dict(cells_per_rank),
          "owned cells:", owned)
    check(sorted(cells_per_rank) == list(range(ranks)), "every rank holds a piece")
    check([n for n in cells_per_rank.values() if not 0 < n < whole_cells] == [],
          "each rank's piece has fewer cells than the whole mesh: %s of %d"
          % (dict(cells_per_rank), whole_cells))
    check(owned == whole_cells, "the pieces cover the mesh once: %d owned cells" % owned)

    # The same pieces without any point ids (Pass Arrays would keep the
    # global ids), for the coordinate-merge case.
    bare = pvs.ProgrammableFilter(Input=pieces)
    bare.OutputDataSetType = "vtkPolyData"
    bare.Script = textwrap.dedent("""
        piece = self.GetPolyDataInput()
        out = self.GetPolyDataOutput()
        out.SetPoints(piece.GetPoints())
        out.SetPolys(piece.GetPolys())
        ghosts = piece.GetCellData().GetArray("vtkGhostType")
        if ghosts is not None:
            out.GetCellData().AddArray(ghosts)
        """)
    bare_data = servermanager.Fetch(bare)
    check(bare_data.GetPointData().GetNumberOfArrays() == 0, "the bare pieces have no point ids")
    check(bare_data.GetNumberOfCells() == owners.GetNumberOfCells(),
          "the bare pieces have the split's cells")

    # Serial references: the Python wrapping of the same filter on the whole
    # mesh, on rank 0 alone (Update() asks for one piece: no communication).
    from surfacegeodesics import vtkSurfaceGeodesicPath
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

    serial_reader = vtkXMLPolyDataReader()
    serial_reader.SetFileName(mesh)
    serial_reader.Update()
    bounds = serial_reader.GetOutput().GetBounds()
    start, end = [bounds[0], bounds[2], bounds[4]], [bounds[1], bounds[3], bounds[5]]

    def serial(configure):
        direct = vtkSurfaceGeodesicPath()
        direct.SetInputConnection(serial_reader.GetOutputPort())
        configure(direct)
        direct.Update()
        out = direct.GetOutput()
        return field_value(out, "GeodesicLength"), out.GetNumberOfPoints()

    def with_coordinates(f, end_point=end):
        f.UseCoordinatesOn()
        f.SetStartPoint(start)
        f.SetEndPoint(end_point)

    def compare(label, path, reference):
        path.UpdatePipeline()
        data = servermanager.Fetch(path)
        length = polyline_length(data)
        n = data.GetNumberOfPoints()
        print("%-32s parallel %.12f (%d points), serial %.12f (%d points)"
              % (label, length, n, reference[0] or 0, reference[1]))
        check(reference[0] is not None and reference[0] > 0, label + ": serial path exists")
        check(n > 1 and reference[0] is not None and
              math.fabs(length - reference[0]) <= 1e-9 * reference[0],
              "%s: parallel length %r equals serial %r" % (label, length, reference[0]))
        owner = pvs.ProcessIdScalars(Input=path)
        ids = servermanager.Fetch(owner).GetPointData().GetArray("ProcessId")
        on_rank = Counter(int(ids.GetValue(i)) for i in range(ids.GetNumberOfTuples())) \
            if ids is not None else Counter()
        pvs.Delete(owner)
        check(set(on_rank) == {0}, "%s: the path is on rank 0 only: %s" % (label, dict(on_rank)))
        return data

    by_coordinates = serial(with_coordinates)

    # 1. Coordinates on D3's pieces: merged by ids. The defaults come from
    # rank 0's piece (its largest part): points of the whole surface.
    path = pvs.SurfaceGeodesicPath(Input=pieces)
    whole = serial_reader.GetOutput()
    for name in ("StartPoint", "EndPoint"):
        x = list(path.GetPropertyValue(name))
        nearest = whole.GetPoint(whole.FindPoint(x))
        check(list(x) == list(nearest),
              "the default %s %s is a point of the surface" % (name, x))
    path.StartPoint = start
    path.EndPoint = end
    data = compare("coordinates, global ids", path, by_coordinates)
    length = polyline_length(data)
    check(math.fabs(field_value(data, "GeodesicLength") - length) < 1e-9 * length,
          "GeodesicLength is the polyline's length")

    # Only an endpoint changes: rank 0 reuses the gathered surface's topology.
    builds = path.GetClientSideObject().GetTopologyBuildCount()
    middle = [(a + b) / 2 for a, b in zip(start, end)]
    path.EndPoint = middle
    compare("coordinates, new end point", path,
            serial(lambda f: with_coordinates(f, middle)))
    check(path.GetClientSideObject().GetTopologyBuildCount() == builds,
          "moving an endpoint does not rebuild the topology")
    path.EndPoint = end

    # 2. Vertex ids: D3's global ids number the points as the file does, so
    # the ids mean the same vertices as in serial.
    first, last = 0, whole_points - 1
    path.UseCoordinates = 0
    path.StartVertex = first
    path.EndVertex = last
    compare("vertex ids %d, %d" % (first, last), path,
            serial(lambda f: (f.SetStartVertex(first), f.SetEndVertex(last))))

    # 3. The Waypoints input: the 4 points of a Line across the surface.
    p0 = [bounds[0], (bounds[2] + bounds[3]) / 2, bounds[5]]
    p1 = [bounds[1], (bounds[2] + bounds[3]) / 2, bounds[5]]
    line = pvs.Line(Point1=p0, Point2=p1, Resolution=3)
    path.Waypoints = line
    line_points = servermanager.Fetch(line)
    compare("Waypoints input (%d points)" % line_points.GetNumberOfPoints(), path,
            serial(lambda f: [f.AddWaypoint(*line_points.GetPoint(i))
                              for i in range(line_points.GetNumberOfPoints())]))
    pvs.Delete(path)

    # 4. Pieces without ids: merged by coordinates.
    path = pvs.SurfaceGeodesicPath(Input=bare, StartPoint=start, EndPoint=end)
    compare("coordinates, merged by position", path, by_coordinates)
    pvs.Delete(path)

    # 5. The reader's own output: all of it on rank 0, nothing on rank 1.
    path = pvs.SurfaceGeodesicPath(Input=reader, StartPoint=start, EndPoint=end)
    compare("undistributed input", path, by_coordinates)


main()
# No sys.exit(): under MPI it would leave rank 1 waiting in MPI_Finalize; an
# exception makes pvbatch exit non-zero after finalizing every rank.
if failures:
    raise RuntimeError("%d check(s) failed" % len(failures))
print("all checks passed")
