"""Tests of `geodesic-path MESH --pairs FILE.csv`: usage: test_pairs.py GEODESIC_PATH_BINARY.

One path per CSV line as one batch: the rows match vtkSurfaceGeodesicPath run
on each pair alone (lengths to the last bit, counts), on 1 and 2 threads the
output is the same byte for byte, a failing pair gets its own error row while
the others get their paths, and malformed files exit 2 naming the line,
never crash. Environment (set by ctest): SURFACEGEODESICS_DATA_DIR,
SURFACEGEODESICS_TEST_OUTPUT_DIR, PYTHONPATH with the surfacegeodesics package.
"""

import csv
import io
import os
import subprocess
import sys
import unittest

from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

from surfacegeodesics import vtkSurfaceGeodesicPath

TOOL = sys.argv.pop(1) if len(sys.argv) > 1 else "geodesic-path"
DATA = os.environ.get("SURFACEGEODESICS_DATA_DIR",
                      os.path.join(os.path.dirname(__file__), "..", "..", "Data"))
OUT = os.environ.get("SURFACEGEODESICS_TEST_OUTPUT_DIR", "test-output")
TERRAIN = os.path.join(DATA, "terrain.vtp")
HEADER = ["line", "length", "initial_length", "iterations", "locally_shortest",
          "globally_shortest", "points", "status", "message"]


def pairs_file(name, text):
    os.makedirs(OUT, exist_ok=True)
    path = os.path.join(OUT, name)
    with open(path, "w") as f:
        f.write(text)
    return path


def tool(*args):
    result = subprocess.run([TOOL, *[str(a) for a in args]], capture_output=True, text=True,
                            timeout=300)
    return result.returncode, result.stdout, result.stderr


def rows(stdout):
    table = list(csv.reader(io.StringIO(stdout)))
    assert table and table[0] == HEADER, stdout
    return [dict(zip(HEADER, row)) for row in table[1:]]


def filter_alone(mesh, source, target, local=False, coordinates=False):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(mesh)
    geodesic = vtkSurfaceGeodesicPath()
    geodesic.SetInputConnection(reader.GetOutputPort())
    if coordinates:
        geodesic.UseCoordinatesOn()
        geodesic.SetStartPoint(*source)
        geodesic.SetEndPoint(*target)
    else:
        geodesic.SetStartVertex(source)
        geodesic.SetEndVertex(target)
    geodesic.SetGlobal(not local)
    geodesic.Update()
    return geodesic.GetOutput()


def field(data, name):
    return data.GetFieldData().GetArray(name).GetTuple1(0)


class Pairs(unittest.TestCase):
    def check_row(self, row, expected):
        self.assertEqual(row["status"], "ok", row)
        self.assertEqual(float(row["length"]), field(expected, "GeodesicLength"))
        self.assertEqual(float(row["initial_length"]), field(expected, "InitialPathLength"))
        self.assertEqual(int(row["iterations"]), int(field(expected, "Iterations")))
        self.assertEqual(int(row["points"]), expected.GetNumberOfPoints())
        self.assertEqual(row["locally_shortest"] == "yes", field(expected, "LocallyShortest") == 1)
        self.assertEqual(row["globally_shortest"] == "yes", field(expected, "GloballyShortest") == 1)

    def test_ids_match_the_filter_on_each_pair_alone(self):
        pairs = [(8085, 3630), (5450, 8205), (0, 10200), (4000, 4100), (77, 9000)]
        # Extra columns are ignored, and they may come first.
        name = pairs_file("pairs_ids.csv", "note,source,target\n" +
                          "".join("p%d,%d,%d\n" % (i, s, t) for i, (s, t) in enumerate(pairs)))
        for mode in ("--global", "--local"):
            with self.subTest(mode=mode):
                code, stdout, stderr = tool(TERRAIN, "--pairs", name, mode)
                self.assertEqual(code, 0, stderr)
                table = rows(stdout)
                self.assertEqual([int(r["line"]) for r in table], [2, 3, 4, 5, 6])
                for row, (s, t) in zip(table, pairs):
                    self.check_row(row, filter_alone(TERRAIN, s, t, local=mode == "--local"))

    def test_coordinates_match_the_filter(self):
        pairs = [((-0.8, -0.6, 0.0), (0.8, 0.6, 0.0)), ((-0.9, 0.9, 0.1), (0.5, -0.7, -0.1))]
        lines = ["%g,%g,%g,%g,%g,%g" % (s + t) for s, t in pairs]
        plane = os.path.join(DATA, "plane.vtp")
        name = pairs_file("pairs_points.csv", "source_x,source_y,source_z,target_x,target_y,target_z\n"
                          + "\n".join(lines) + "\n")
        code, stdout, stderr = tool(plane, "--pairs", name)
        self.assertEqual(code, 0, stderr)
        for row, (s, t) in zip(rows(stdout), pairs):
            self.check_row(row, filter_alone(plane, s, t, coordinates=True))
        # The diagonal of the plane, 2 to rounding.
        self.assertAlmostEqual(float(rows(stdout)[0]["length"]), 2.0, delta=1e-12)

    def test_one_and_two_threads_write_the_same_bytes(self):
        pairs = "".join("%d,%d\n" % (i * 97 % 10201, (i * 4513 + 50) % 10201) for i in range(24))
        name = pairs_file("pairs_many.csv", "source,target\n" + pairs)
        outputs = []
        for threads in (1, 2, 0):
            code, stdout, stderr = tool(TERRAIN, "--pairs", name, "--threads", threads, "--local")
            self.assertEqual(code, 0, stderr)
            outputs.append(stdout)
        self.assertEqual(outputs[0], outputs[1])
        self.assertEqual(outputs[0], outputs[2])
        self.assertEqual(len(rows(outputs[0])), 24)

    def test_a_failing_pair_gets_its_own_error_row(self):
        name = pairs_file("pairs_bad_pair.csv",
                          "source,target\n8085,3630\n0,5000000\n\n7,7\n5450,8205\n")
        output = os.path.join(OUT, "pairs_bad_pair_out.csv")
        code, stdout, stderr = tool(TERRAIN, "--pairs", name, "-o", output, "--threads", 2)
        self.assertEqual(code, 1, stderr)
        self.assertEqual(stdout, "")
        with open(output) as f:
            table = rows(f.read())
        self.assertEqual([r["status"] for r in table], ["ok", "error", "ok", "ok"])
        self.assertEqual([int(r["line"]) for r in table], [2, 3, 5, 6])
        self.assertIn("5000000 is not a point id", table[1]["message"])
        self.assertEqual(table[1]["length"], "")
        self.check_row(table[0], filter_alone(TERRAIN, 8085, 3630))
        # A vertex to itself is that one point, of length 0, certified.
        self.check_row(table[2], filter_alone(TERRAIN, 7, 7))
        self.assertEqual((float(table[2]["length"]), int(table[2]["points"])), (0.0, 1))
        self.check_row(table[3], filter_alone(TERRAIN, 5450, 8205))

    def test_malformed_files_exit_2_with_the_line(self):
        cases = [
            ("", "is empty"),
            ("\n\n", "is empty"),
            ("a,b\n1,2\n", "line 1: the first line must be a header"),
            ("source,target,source_x\n1,2,3\n", "line 1: the first line must be a header"),
            ("source\n1\n", "line 1: the header has no column 'target'"),
            ("source,target,source\n1,2,3\n", "names column 'source' twice"),
            ("source,target\n1,2\n3\n", "line 3: 1 fields, but the header has 2"),
            ("source,target\n1,2,4\n", "line 2: 3 fields, but the header has 2"),
            ("source,target\n1,x\n", "line 2: 'x' in column target is not a point id"),
            ("source,target\n-1,2\n", "line 2: '-1' in column source is not a point id"),
            ("source,target\n1.5,2\n", "line 2: '1.5' in column source is not a point id"),
            ("source,target\n1,99999999999999999999\n", "is not a point id"),
            ("source_x,source_y,source_z,target_x,target_y,target_z\n0,0,0,1,nan,0\n",
             "line 2: 'nan' in column target_y is not a finite number"),
            ("source_x,source_y,source_z,target_x,target_y\n0,0,0,1,1\n",
             "the header has no column 'target_z'"),
            ("source,target\n\"1\",2\n", "'\"1\"' in column source is not a point id"),
        ]
        for i, (text, message) in enumerate(cases):
            with self.subTest(text=text):
                name = pairs_file("malformed_%d.csv" % i, text)
                code, stdout, stderr = tool(TERRAIN, "--pairs", name)
                self.assertEqual(code, 2, stderr)
                self.assertIn(message, stderr)
                self.assertIn("malformed_%d.csv" % i, stderr)
                self.assertEqual(stdout, "")

    def test_threads_for_the_legs_of_one_path(self):
        # Without --pairs, --threads is the filter's NumberOfThreads: the legs
        # of a path through waypoints in parallel, the same file either way.
        written = []
        for threads in (1, 2):
            path = os.path.join(OUT, "loop_threads_%d.vtp" % threads)
            code, stdout, stderr = tool(TERRAIN, "--ids", 8085, 3630, 5450, 8205, "--loop",
                                        "--split-legs", "--threads", threads, "-o", path)
            self.assertEqual(code, 0, stderr)
            with open(path, "rb") as f:
                written.append((stdout, f.read()))
        self.assertEqual(written[0], written[1])

    def test_a_header_alone_is_an_empty_table(self):
        name = pairs_file("pairs_none.csv", "source,target\n")
        code, stdout, stderr = tool(TERRAIN, "--pairs", name)
        self.assertEqual(code, 0, stderr)
        self.assertEqual(rows(stdout), [])

    def test_command_line_errors(self):
        name = pairs_file("pairs_usage.csv", "source,target\n1,2\n")
        cases = [
            ((TERRAIN, "--pairs"), "--pairs needs a CSV file name"),
            ((TERRAIN, "--pairs", name, "--ids", 1, 2), "no --ids, --points, --loop"),
            ((TERRAIN, "--pairs", name, "--loop"), "no --ids, --points, --loop"),
            ((TERRAIN, "--pairs", name, "-o", os.path.join(OUT, "x.vtp")), "output is a .csv file"),
            ((TERRAIN, "--pairs", name, "--threads", -1), "--threads needs a whole number"),
            ((TERRAIN, "--pairs", name, "--threads", "two"), "--threads needs a whole number"),
            ((TERRAIN, "--pairs", os.path.join(OUT, "no-such.csv")), "cannot open the pairs file"),
        ]
        for args, message in cases:
            with self.subTest(args=args):
                code, stdout, stderr = tool(*args)
                self.assertEqual(code, 2, stderr)
                self.assertIn(message, stderr)
                self.assertEqual(stdout, "")
        code, _, stderr = tool(TERRAIN, "--pairs", name, "-o", os.path.join(OUT, "no-dir", "x.csv"))
        self.assertEqual(code, 4, stderr)
        self.assertIn("cannot write", stderr)
        code, _, stderr = tool(os.path.join(OUT, "no-such-mesh.vtp"), "--pairs", name)
        self.assertEqual(code, 3, stderr)


if __name__ == "__main__":
    unittest.main()
