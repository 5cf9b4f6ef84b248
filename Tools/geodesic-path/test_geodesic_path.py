"""Tests of the geodesic-path command-line tool: usage: test_geodesic_path.py GEODESIC_PATH_BINARY.

Runs the tool as a user would (mesh file in, polyline file out) and checks
its exit codes and messages, its summary line and output file against
vtkSurfaceGeodesicPath run directly on the same mesh, every reader it
supports, and the vertex ids of .obj files with texture coordinates.
Environment (set by ctest): SURFACEGEODESICS_DATA_DIR (Data/),
SURFACEGEODESICS_TEST_OUTPUT_DIR, SURFACEGEODESICS_SHARED_DATA_DIR (optional
real meshes), PYTHONPATH with the surfacegeodesics package.
"""

import csv
import math
import os
import re
import subprocess
import sys
import unittest

from vtkmodules.vtkCommonDataModel import VTK_POLY_LINE
from vtkmodules.vtkIOGeometry import vtkOBJReader, vtkOBJWriter, vtkSTLWriter
from vtkmodules.vtkIOLegacy import vtkPolyDataWriter
from vtkmodules.vtkIOPLY import vtkPLYWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from surfacegeodesics import vtkSurfaceGeodesicPath

TOOL = sys.argv.pop(1) if len(sys.argv) > 1 else "geodesic-path"
DATA = os.environ.get("SURFACEGEODESICS_DATA_DIR",
                      os.path.join(os.path.dirname(__file__), "..", "..", "Data"))
OUT = os.environ.get("SURFACEGEODESICS_TEST_OUTPUT_DIR", "test-output")
SHARED = os.environ.get("SURFACEGEODESICS_SHARED_DATA_DIR", "")
SUMMARY = re.compile(r"^length=(\S+) initial_length=(\S+) iterations=(\d+) "
                     r"locally_shortest=(yes|no) globally_shortest=(yes|no) points=(\d+)$")


def run(*args):
    result = subprocess.run([TOOL, *[str(a) for a in args]], capture_output=True, text=True,
                            timeout=120)
    return result.returncode, result.stdout, result.stderr


def summary(stdout):
    match = SUMMARY.match(stdout.strip())
    assert match, "no summary line in %r" % stdout
    length, initial, iterations, shortest, globally, points = match.groups()
    return (float(length), float(initial), int(iterations), shortest == "yes", int(points),
            globally == "yes")


def read_vtp(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def field(data, name):
    return data.GetFieldData().GetArray(name).GetTuple1(0)


def out(name):
    os.makedirs(OUT, exist_ok=True)
    return os.path.join(OUT, name)


def filter_path(mesh_file, ids=None, points=None, **options):
    """The same path from vtkSurfaceGeodesicPath, without the tool."""
    geodesic = vtkSurfaceGeodesicPath()
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(mesh_file)
    geodesic.SetInputConnection(reader.GetOutputPort())
    for i in ids or []:
        geodesic.AddWaypointId(i)
    for p in points or []:
        geodesic.AddWaypoint(*p)
    geodesic.SetClosedLoop(options.get("loop", False))
    geodesic.SetOutputInitialPath(options.get("initial", False))
    geodesic.SetGlobal(not options.get("local", False))
    geodesic.Update()
    return geodesic.GetOutput()


class Usage(unittest.TestCase):
    def test_help(self):
        code, stdout, _ = run("--help")
        self.assertEqual(code, 0)
        self.assertIn("usage: geodesic-path MESH", stdout)

    def test_bad_command_lines(self):
        sphere = os.path.join(DATA, "sphere.vtp")
        cases = [
            ((), "no mesh file given"),
            ((sphere,), "either --ids or --points"),
            ((sphere, "--ids", 3), "at least two waypoints, got 1"),
            ((sphere, "--ids", 1, 2, "--points", "0,0,1", "0,0,-1"), "either --ids or --points"),
            ((sphere, "--points", "0,0,1", "1,2"), "'1,2' is not of the form X,Y,Z"),
            ((sphere, "--ids", 1, -2), "'-2' is negative"),
            ((sphere, "--ids", 1, 2, "--tolerance", 2), "0 <= T <= 1"),
            ((sphere, "--ids", 1, 2, "--max-iterations", "many"), "whole number"),
            ((sphere, "--ids", 1, 2, "-o", out("path.txt")), "written as .vtp or .vtk"),
            ((sphere, "--ids", 1, 2, "--frobnicate"), "unknown option '--frobnicate'"),
            ((sphere, sphere, "--ids", 1, 2), "one mesh file only"),
        ]
        for args, message in cases:
            with self.subTest(args=args):
                code, stdout, stderr = run(*args)
                self.assertEqual(code, 2, stderr)
                self.assertIn(message, stderr)
                self.assertEqual(stdout, "")


class Failures(unittest.TestCase):
    def test_missing_file(self):
        code, _, stderr = run(out("no-such-mesh.vtp"), "--ids", 0, 1)
        self.assertEqual(code, 3)
        self.assertIn("cannot open", stderr)
        self.assertIn("No such file", stderr)

    def test_unknown_extension(self):
        name = out("mesh.xyz")
        with open(name, "w") as f:
            f.write("0 0 0\n")
        code, _, stderr = run(name, "--ids", 0, 1)
        self.assertEqual(code, 3)
        self.assertIn("unknown extension '.xyz'", stderr)

    def test_corrupt_vtp(self):
        name = out("corrupt.vtp")
        with open(name, "w") as f:
            f.write("<VTKFile type='PolyData'><PolyData><Piece NumberOfPoints='3'")
        code, _, stderr = run(name, "--ids", 0, 1)
        self.assertEqual(code, 3)
        self.assertIn("cannot read a surface from", stderr)
        self.assertEqual(len(stderr.strip().splitlines()), 1, stderr)  # one clean line

    def test_unwritable_output(self):
        sphere = os.path.join(DATA, "sphere.vtp")
        for name in ("path.vtp", "path.vtk"):
            with self.subTest(name=name):
                code, stdout, stderr = run(sphere, "--ids", 0, 5, "-o", out("no-such-dir/" + name))
                self.assertEqual(code, 4)
                self.assertIn("cannot write", stderr)
                self.assertEqual(stdout, "")

    def test_legacy_file_without_polydata(self):
        name = out("grid.vtk")
        with open(name, "w") as f:
            f.write("# vtk DataFile Version 3.0\ngrid\nASCII\nDATASET STRUCTURED_POINTS\n"
                    "DIMENSIONS 2 2 1\nORIGIN 0 0 0\nSPACING 1 1 1\n")
        code, _, stderr = run(name, "--ids", 0, 1)
        self.assertEqual(code, 3)
        self.assertIn("not a legacy VTK file holding POLYDATA", stderr)

    def test_mesh_without_faces(self):
        # A path file is a valid .vtp, but it has no faces to walk on.
        path_file = out("just_a_polyline.vtp")
        code, _, stderr = run(os.path.join(DATA, "sphere.vtp"), "--ids", 0, 5, "-o", path_file)
        self.assertEqual(code, 0, stderr)
        code, _, stderr = run(path_file, "--ids", 0, 2)
        self.assertEqual(code, 1)
        self.assertIn("polygons", stderr)

    def test_id_out_of_range_writes_empty_output(self):
        sphere = os.path.join(DATA, "sphere.vtp")
        count = read_vtp(sphere).GetNumberOfPoints()
        path = out("out_of_range.vtp")
        code, stdout, stderr = run(sphere, "--ids", 0, count + 5, "-o", path)
        self.assertEqual(code, 1)
        self.assertEqual(stdout, "")
        self.assertIn("geodesic-path: error: vtkSurfaceGeodesicPath:", stderr)
        self.assertIn(str(count + 5), stderr)
        self.assertNotIn("0x", stderr)  # no VTK object addresses or log records
        self.assertEqual(read_vtp(path).GetNumberOfPoints(), 0)


class Paths(unittest.TestCase):
    def check_against_filter(self, mesh, tool_args, **filter_args):
        path_file = out("path_" + os.path.basename(mesh))
        code, stdout, stderr = run(mesh, *tool_args, "-o", path_file)
        self.assertEqual(code, 0, stderr)
        length, initial, iterations, shortest, points, globally = summary(stdout)
        expected = filter_path(mesh, **filter_args)
        self.assertEqual(globally, field(expected, "GloballyShortest") == 1)
        self.assertAlmostEqual(length, field(expected, "GeodesicLength"), delta=1e-10 * length)
        self.assertAlmostEqual(initial, field(expected, "InitialPathLength"), delta=1e-10 * initial)
        self.assertEqual(iterations, int(field(expected, "Iterations")))
        self.assertEqual(points, expected.GetNumberOfPoints())
        written = read_vtp(path_file)
        self.assertEqual(written.GetNumberOfPoints(), points)
        self.assertEqual(written.GetNumberOfCells(), 1)
        self.assertEqual(written.GetCellType(0), VTK_POLY_LINE)
        self.assertEqual(field(written, "GeodesicLength"), field(expected, "GeodesicLength"))
        for i in (0, points // 2, points - 1):
            self.assertEqual(written.GetPoint(i), expected.GetPoint(i))
        arc = written.GetPointData().GetArray("ArcLength")
        self.assertAlmostEqual(arc.GetValue(points - 1), length, delta=1e-9 * length)
        return length, initial, shortest, written

    def test_vertex_ids_on_the_sphere(self):
        sphere = os.path.join(DATA, "sphere.vtp")
        length, initial, shortest, _ = self.check_against_filter(
            sphere, ["--ids", 10, 700], ids=[10, 700])
        self.assertTrue(shortest)
        self.assertLessEqual(length, initial)

    def test_points_on_the_flat_plane_give_the_straight_segment(self):
        plane = os.path.join(DATA, "plane.vtp")
        # Off the plane z = 0: projected to (-0.8, -0.6, 0) and (0.8, 0.6, 0).
        length, initial, _, written = self.check_against_filter(
            plane, ["--points", "-0.8,-0.6,0.3", "0.8,0.6,-0.2"],
            points=[(-0.8, -0.6, 0.3), (0.8, 0.6, -0.2)])
        self.assertAlmostEqual(length, 2.0, delta=1e-9)
        self.assertGreater(initial, 2.0 + 1e-3)  # the edge path zigzags
        self.assertEqual(written.GetPoint(0), (-0.8, -0.6, 0.0))

    def test_initial_edge_path(self):
        terrain = os.path.join(DATA, "terrain.vtp")
        code, stdout, stderr = run(terrain, "--ids", 510, 9690)
        self.assertEqual(code, 0, stderr)
        geodesic = summary(stdout)
        code, stdout, stderr = run(terrain, "--ids", 510, 9690, "--initial")
        self.assertEqual(code, 0, stderr)
        edge = summary(stdout)
        self.assertAlmostEqual(edge[0], geodesic[1], delta=1e-10 * edge[0])
        self.assertLess(geodesic[0], edge[0])

    def test_local_and_global_modes(self):
        # Between these two picks on the terrain (the baseline case
        # terrain_picked) the local geodesic, the one nearest to the shortest
        # edge path, is 0.4% longer than the shortest path.
        terrain = os.path.join(DATA, "terrain.vtp")
        ends = ["1.2,1.5,2", "8.7,8.1,2"]
        code, stdout, stderr = run(terrain, "--points", *ends, "--local")
        self.assertEqual(code, 0, stderr)
        local = summary(stdout)
        code, stdout, stderr = run(terrain, "--points", *ends)
        self.assertEqual(code, 0, stderr)
        default = summary(stdout)
        code, stdout, stderr = run(terrain, "--points", *ends, "--global")
        self.assertEqual(code, 0, stderr)
        self.assertEqual(summary(stdout), default)
        self.assertTrue(local[3])
        self.assertFalse(local[5])
        self.assertTrue(default[3])
        self.assertTrue(default[5])
        self.assertLess(default[0], local[0] * (1 - 1e-3))
        expected = filter_path(terrain, points=[(1.2, 1.5, 2), (8.7, 8.1, 2)], local=True)
        self.assertAlmostEqual(local[0], field(expected, "GeodesicLength"), delta=1e-10 * local[0])

    def test_closed_loop_through_waypoints(self):
        torus = os.path.join(DATA, "torus.vtp")
        path_file = out("loop_torus.vtp")
        code, stdout, stderr = run(torus, "--ids", 0, 600, 1200, "--loop", "-o", path_file)
        self.assertEqual(code, 0, stderr)
        length = summary(stdout)[0]
        written = read_vtp(path_file)
        self.assertEqual(written.GetPoint(0), written.GetPoint(written.GetNumberOfPoints() - 1))
        expected = filter_path(torus, ids=[0, 600, 1200], loop=True)
        self.assertAlmostEqual(length, field(expected, "GeodesicLength"), delta=1e-10 * length)

    def test_every_reader_gives_the_same_path(self):
        source = read_vtp(os.path.join(DATA, "sphere.vtp"))
        ends = ["0.3,-0.5,0.81", "-0.7,0.6,-0.39"]
        code, stdout, stderr = run(os.path.join(DATA, "sphere.vtp"), "--points", *ends)
        self.assertEqual(code, 0, stderr)
        reference = summary(stdout)[0]
        for extension, writer in ((".vtk", vtkPolyDataWriter), (".stl", vtkSTLWriter),
                                  (".ply", vtkPLYWriter), (".obj", vtkOBJWriter)):
            with self.subTest(extension=extension):
                name = out("sphere" + extension)
                w = writer()
                w.SetFileName(name)
                w.SetInputData(source)
                self.assertEqual(w.Write(), 1)
                code, stdout, stderr = run(name, "--points", *ends)
                self.assertEqual(code, 0, stderr)
                # .stl, .ply and .obj store single-precision coordinates.
                self.assertAlmostEqual(summary(stdout)[0], reference, delta=1e-5 * reference)


class ReadmeExamples(unittest.TestCase):
    """The README's `$ build/bin/geodesic-path ...` lines print what the README says (the
    `$ printf ... > FILE` lines before them write the files they read)."""

    def test_readme_command_lines(self):
        root = os.path.dirname(os.path.abspath(DATA))
        with open(os.path.join(root, "README.md"), encoding="utf-8") as f:
            lines = f.read().splitlines()
        examples = [i for i, line in enumerate(lines)
                    if line.startswith("$ build/bin/geodesic-path ") or line.startswith("$ printf ")]
        self.assertGreaterEqual(len(examples), 2)
        for i in examples:
            if lines[i].startswith("$ printf "):
                subprocess.run(lines[i][2:], shell=True, cwd=out(""), check=True)
                continue
            command = lines[i][2:].split()
            with self.subTest(command=" ".join(command)):
                args = [os.path.join(root, a) if a.startswith("Data/") else a for a in command[1:]]
                result = subprocess.run([TOOL, *args], cwd=out(""), capture_output=True, text=True,
                                        timeout=120)
                shown = lines[i + 1]
                if SUMMARY.match(shown):
                    self.assertEqual(result.returncode, 0, result.stderr)
                    got, want = summary(result.stdout), summary(shown)
                    for a, b in zip(got[:2], want[:2]):
                        self.assertAlmostEqual(a, b, delta=1e-9 * b)
                    self.assertEqual(got[2:], want[2:])
                elif shown.startswith("line,length,"):  # --pairs: the CSV up to the next command
                    end = i + 1
                    while not lines[end].startswith(("$ ", "```")):
                        end += 1
                    self.assertIn(result.returncode, (0, 1), result.stderr)
                    self.assertEqual(result.stdout.splitlines(), lines[i + 1:end])
                else:
                    self.assertNotEqual(result.returncode, 0)
                    self.assertEqual(result.stderr.strip(), shown)


class ObjVertexIds(unittest.TestCase):
    """--ids of an .obj are its `v` lines, even when VTK's reader splits corners."""

    def test_split_corners_are_merged(self):
        n = 11  # flat 11 x 11 grid on [0, 1]^2, its own texture coordinate on every corner
        name = out("grid_with_texture.obj")
        with open(name, "w") as f:
            for j in range(n):
                for i in range(n):
                    f.write("v %g %g 0\n" % (i / (n - 1), j / (n - 1)))
            corner = 0
            # Faces from the last row down: merged points (numbered by first
            # use) are then not in the order of the `v` lines.
            for j in reversed(range(n - 1)):
                for i in reversed(range(n - 1)):
                    a, b = j * n + i + 1, j * n + i + 2  # 1-based `v` indices
                    c, d = b + n, a + n
                    for face in ((a, b, c), (a, c, d)):
                        f.write("vt 0.5 0.5\nvt 0.5 0.5\nvt 0.5 0.5\n")
                        f.write("f" + "".join(" %d/%d" % (v, corner + k + 1)
                                              for k, v in enumerate(face)) + "\n")
                        corner += 3
        reader = vtkOBJReader()
        reader.SetFileName(name)
        reader.Update()
        self.assertGreater(reader.GetOutput().GetNumberOfPoints(), n * n)  # VTK splits them
        path_file = out("path_grid_with_texture.vtp")
        last = n * n - 1
        code, stdout, stderr = run(name, "--ids", 0, last, "-o", path_file)
        self.assertEqual(code, 0, stderr)
        self.assertAlmostEqual(summary(stdout)[0], math.sqrt(2.0), delta=1e-6)
        written = read_vtp(path_file)
        vertices = written.GetPointData().GetArray("ElementVertices")
        element = written.GetPointData().GetArray("ElementId")
        self.assertEqual(vertices.GetTuple(0)[0], 0)
        self.assertEqual(vertices.GetTuple(written.GetNumberOfPoints() - 1)[0], last)
        self.assertEqual(element.GetTuple1(written.GetNumberOfPoints() - 1), last)
        code, _, stderr = run(name, "--ids", 0, n * n)
        self.assertEqual(code, 1)
        self.assertIn("WaypointIds[1] = %d is not a point id of the input (valid ids: 0 to %d)"
                      % (n * n, n * n - 1), stderr)

    @unittest.skipUnless(os.path.isfile(os.path.join(SHARED, "meshes", "spot.obj")),
                         "shared real meshes are absent")
    def test_spot_reference_pairs(self):
        mesh = os.path.join(SHARED, "meshes", "spot.obj")
        vertices = []
        with open(mesh) as f:
            for line in f:
                if line.startswith("v "):
                    vertices.append(tuple(float(v) for v in line.split()[1:4]))
        with open(os.path.join(SHARED, "reference", "exact-vertex-pairs.csv")) as f:
            pairs = [r for r in csv.DictReader(f) if r["mesh"] == "spot.obj"][:5]
        self.assertTrue(pairs)
        for row in pairs:
            with self.subTest(pair=(row["source"], row["target"])):
                source, target, exact = int(row["source"]), int(row["target"]), float(row["exact"])
                path_file = out("path_spot_%d_%d.vtp" % (source, target))
                code, stdout, stderr = run(mesh, "--ids", source, target, "-o", path_file)
                self.assertEqual(code, 0, stderr)
                length, initial, _, shortest, _, globally = summary(stdout)
                # The exact shortest path, to the file's float32 rounding in
                # VTK's OBJ reader.
                self.assertAlmostEqual(length, exact, delta=1e-6 * exact)
                self.assertLessEqual(length, initial * (1 + 1e-12))
                self.assertTrue(shortest)
                self.assertTrue(globally)
                written = read_vtp(path_file)
                first = written.GetPoint(0)
                for a, b in zip(first, vertices[source]):
                    self.assertAlmostEqual(a, b, delta=1e-6)
                self.assertEqual(
                    written.GetPointData().GetArray("ElementVertices").GetTuple(0)[0], source)

    @unittest.skipUnless(os.path.isfile(os.path.join(SHARED, "meshes", "spot.obj")),
                         "shared real meshes are absent")
    def test_spot_in_double_precision(self):
        # The file's coordinates as doubles: the exact length on them, where
        # VTK's OBJ reader (32-bit floats) was 8e-9 relative off. The local
        # geodesic here is also the certified global one.
        for mode in ("--local", "--global"):
            with self.subTest(mode=mode):
                path_file = out("path_spot_2492_1866%s.vtp" % mode.replace("-", "_"))
                code, stdout, stderr = run(os.path.join(SHARED, "meshes", "spot.obj"),
                                           "--ids", 2492, 1866, mode, "-o", path_file)
                self.assertEqual(code, 0, stderr)
                written = read_vtp(path_file)
                self.assertAlmostEqual(field(written, "GeodesicLength"), 0.7015008350379591,
                                       delta=1e-12)
                self.assertEqual(field(written, "GloballyShortest"), mode == "--global")


if __name__ == "__main__":
    unittest.main()
