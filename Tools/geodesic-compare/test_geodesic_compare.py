"""Tests of the geodesic-compare tool: exit codes, the report on stdout, the
tolerance options, .vtk legacy input and unreadable files, on a committed
baseline and perturbed copies of it.

    /usr/bin/python3 test_geodesic_compare.py path/to/geodesic-compare
"""
import os
import subprocess
import sys
import unittest

from vtkmodules.vtkCommonDataModel import vtkPolyData
from vtkmodules.vtkIOLegacy import vtkPolyDataWriter
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader, vtkXMLPolyDataWriter

TOOL = None
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BASELINE = os.path.join(ROOT, "Testing", "Baselines", "plane_vertices.vtp")
OUT = os.environ.get("SURFACEGEODESICS_TEST_OUTPUT_DIR", ".")


def run(*args):
    done = subprocess.run([TOOL] + list(args), capture_output=True, text=True, timeout=60)
    print("$ geodesic-compare %s -> %d\n%s%s" % (" ".join(args), done.returncode, done.stdout,
                                                 done.stderr))
    return done


def read(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    data = vtkPolyData()
    data.DeepCopy(reader.GetOutput())
    return data


def write(data, name, legacy=False):
    path = os.path.join(OUT, name)
    writer = vtkPolyDataWriter() if legacy else vtkXMLPolyDataWriter()
    writer.SetInputData(data)
    writer.SetFileName(path)
    if legacy:
        writer.SetFileTypeToBinary()
    else:
        writer.SetDataModeToBinary()
    assert writer.Write() == 1
    return path


class GeodesicCompareTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        os.makedirs(OUT, exist_ok=True)
        data = read(BASELINE)
        cls.n = data.GetNumberOfPoints()
        cls.k = cls.n // 2
        x = data.GetPoint(cls.k)
        # 1e-3 off the plane z = 0: exactly 1e-3 from the baseline.
        data.GetPoints().SetPoint(cls.k, x[0], x[1], x[2] + 1e-3)
        cls.moved = write(data, "compare_moved.vtp")

    def test_same_file_passes(self):
        done = run(BASELINE, BASELINE)
        self.assertEqual(done.returncode, 0)
        self.assertTrue(done.stdout.startswith("PASS: the result matches the baseline: point count "
                                               "%d in both" % self.n))

    def test_quiet(self):
        done = run("-q", BASELINE, BASELINE)
        self.assertEqual(done.returncode, 0)
        self.assertEqual(done.stdout, "")

    def test_moved_point_fails_with_report(self):
        done = run(self.moved, BASELINE)
        self.assertEqual(done.returncode, 1)
        self.assertTrue(done.stdout.startswith("FAIL: the result differs from the baseline"))
        self.assertIn("Hausdorff distance: the polylines are 0.001 apart, more than the tolerance "
                      "1e-06. The worst deviation is result point %d " % self.k, done.stdout)
        # -q does not hide a failure.
        self.assertIn("FAIL:", run("-q", self.moved, BASELINE).stdout)

    def test_tolerances(self):
        self.assertEqual(run(self.moved, BASELINE, "--hausdorff-tol", "0.0011").returncode, 1)
        done = run(self.moved, BASELINE, "--hausdorff-tol", "0.0011", "--length-tol", "1e-3")
        self.assertEqual(done.returncode, 0)
        self.assertIn("(tolerance 0.0011)", done.stdout)

    def test_point_count_and_arrays_options(self):
        data = read(BASELINE)
        data.GetPointData().RemoveArray("ElementId")
        stripped = write(data, "compare_no_element_id.vtp")
        done = run(stripped, BASELINE)
        self.assertEqual(done.returncode, 1)
        self.assertIn("the point array ElementId is missing from the result", done.stdout)
        self.assertEqual(run(stripped, BASELINE, "--no-arrays").returncode, 0)
        self.assertIn("(GeodesicLength field data)",
                      run(BASELINE, BASELINE, "--length-field").stdout)
        self.assertEqual(run(BASELINE, BASELINE, "--point-count-tol", "2").returncode, 0)

    def test_legacy_vtk_input(self):
        legacy = write(read(BASELINE), "compare_legacy.vtk", legacy=True)
        done = run(legacy, BASELINE)
        self.assertEqual(done.returncode, 0, done.stdout)

    def test_appended_mode(self):
        # VTK's default appended mode: Debian 12's VTK 9.2 cannot read it back
        # (expat 2.5 with reparse deferral); the tool must say so and why.
        data = read(BASELINE)
        path = os.path.join(OUT, "compare_appended.vtp")
        writer = vtkXMLPolyDataWriter()
        writer.SetInputData(data)
        writer.SetFileName(path)
        self.assertEqual(writer.Write(), 1)
        done = run(path, BASELINE)
        if done.returncode == 0:  # a VTK that reads it: then it matches
            self.assertIn("PASS:", done.stdout)
        else:
            self.assertEqual(done.returncode, 3)
            self.assertIn(path + ": cannot be read", done.stderr)
            self.assertIn("cannot read .vtp files written in appended mode; write them with "
                          "vtkXMLPolyDataWriter::SetDataModeToBinary()", done.stderr)

    def test_usage_errors(self):
        for args, text in (((), "needs two files"),
                           ((BASELINE,), "needs two files"),
                           ((BASELINE, BASELINE, "--length-tol"), "--length-tol needs a number"),
                           ((BASELINE, BASELINE, "--hausdorff-tol", "-1"), "needs a number >= 0"),
                           ((BASELINE, BASELINE, "--point-count-tol", "1.5"), "needs an integer"),
                           ((BASELINE, BASELINE, "--bogus"), "unknown option '--bogus'")):
            done = run(*args)
            self.assertEqual(done.returncode, 2, args)
            self.assertIn(text, done.stderr)
        done = run("--help")
        self.assertEqual(done.returncode, 0)
        self.assertIn("usage: geodesic-compare RESULT BASELINE", done.stdout)

    def test_unreadable_files(self):
        done = run(os.path.join(OUT, "no_such_file.vtp"), BASELINE)
        self.assertEqual(done.returncode, 3)
        self.assertIn("not a readable VTK XML PolyData file", done.stderr)
        garbage = os.path.join(OUT, "compare_garbage.vtp")
        with open(garbage, "w") as f:
            f.write('<?xml version="1.0"?>\n<VTKFile type="PolyData" version="0.1">\n<PolyData>'
                    '<Piece NumberOfPoints="2"><Points><DataArray type="Float64" '
                    'NumberOfComponents="3" format="ascii">0 0\n')
        done = run(BASELINE, garbage)
        self.assertEqual(done.returncode, 3)
        self.assertIn(garbage + ": cannot be read", done.stderr)
        self.assertIn("SetDataModeToBinary()", done.stderr)
        done = run(BASELINE, os.path.join(OUT, "path.txt"))
        self.assertEqual(done.returncode, 3)
        self.assertIn("unknown extension", done.stderr)


if __name__ == "__main__":
    TOOL = sys.argv.pop(1)
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() else 1)
