"""vtkGeodesicPathComparison catches deliberately perturbed results and
explains each failure in its report: which check, by how much, where along
the path.

    /usr/bin/python3 TestComparisonFailure.py     (PYTHONPATH: the build's site-packages)
"""
import math
import sys
import unittest

from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

import baseline_cases as bc
from surfacegeodesics import vtkGeodesicPathComparison

C = vtkGeodesicPathComparison


def fmt(value):
    """The comparison's formatting of a magnitude."""
    return "%.3g" % value


def along(arc, length, whose):
    return "at arc length %.6g of %.6g (%.1f%% along the %s)" % (arc, length, 100 * arc / length,
                                                                   whose)


def polyline_length(data):
    return sum(math.dist(data.GetPoint(i), data.GetPoint(i + 1))
               for i in range(data.GetNumberOfPoints() - 1))


def copy(data):
    out = vtkPolyData()
    out.DeepCopy(data)
    return out


def truncated(data, keep):
    """The first `keep` points of a single-polyline path, arrays and the
    GeodesicLength field cut to match: a consistently shorter path."""
    out = vtkPolyData()
    points = vtkPoints()
    points.SetDataTypeToDouble()
    for i in range(keep):
        points.InsertNextPoint(data.GetPoint(i))
    out.SetPoints(points)
    lines = vtkCellArray()
    lines.InsertNextCell(keep, list(range(keep)))
    out.SetLines(lines)
    pd = data.GetPointData()
    for a in range(pd.GetNumberOfArrays()):
        array = pd.GetArray(a).NewInstance()
        array.DeepCopy(pd.GetArray(a))
        array.SetNumberOfTuples(keep)
        out.GetPointData().AddArray(array)
    out.GetFieldData().DeepCopy(data.GetFieldData())
    out.GetFieldData().GetArray("GeodesicLength").SetValue(
        0, out.GetPointData().GetArray("ArcLength").GetValue(keep - 1))
    return out


class ComparisonFailureTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.defaults, cls.case = bc.find_case("plane_vertices")
        cls.baseline = bc.read_polydata(bc.baseline_file(cls.case))
        cls.result = bc.run_case(cls.case)
        cls.n = cls.result.GetNumberOfPoints()

    def compare(self, result, **tolerances):
        comparison = bc.make_comparison(self.defaults, self.case)
        for name, value in tolerances.items():
            getattr(comparison, "Set" + name)(value)
        passed = comparison.Compare(result, self.baseline)
        print("\n" + comparison.GetReport())
        return passed, comparison

    def test_unperturbed_passes(self):
        passed, c = self.compare(self.result)
        self.assertTrue(passed)
        self.assertEqual(c.GetFailedChecks(), 0)
        self.assertTrue(c.GetReport().startswith("PASS: the result matches the baseline"))
        self.assertIn("point count %d in both" % self.n, c.GetReport())

    def test_point_moved_by_1e_3(self):
        # The plane is z = 0: lifting an interior point by 1e-3 puts it
        # exactly 1e-3 from the baseline, the farthest any sample gets.
        k = self.n // 2
        result = copy(self.result)
        x = result.GetPoint(k)
        result.GetPoints().SetPoint(k, x[0], x[1], x[2] + 1e-3)
        passed, c = self.compare(result)
        report = c.GetReport()
        self.assertFalse(passed)
        self.assertEqual(c.GetFailedChecks(), C.HAUSDORFF | C.LENGTH)
        self.assertAlmostEqual(c.GetHausdorffDistance(), 1e-3, delta=1e-15)
        self.assertFalse(c.GetHausdorffOnBaseline())
        # Where along the (perturbed) result the lifted point is.
        arc = sum(math.dist(result.GetPoint(i), result.GetPoint(i + 1)) for i in range(k))
        self.assertAlmostEqual(c.GetHausdorffArcLength(), arc, delta=1e-12)
        self.assertTrue(report.startswith(
            "FAIL: the result differs from the baseline in 2 of 4 checks (total length, Hausdorff "
            "distance)."), report)
        self.assertIn("Hausdorff distance: the polylines are 0.001 apart, more than the tolerance "
                      "1e-09. The worst deviation is result point %d (" % k, report)
        self.assertIn(along(arc, polyline_length(result), "result") + ", 0.001 from the baseline",
                      report)
        # The lifted point lengthens its two segments: by how much, relative.
        rel = polyline_length(result) / polyline_length(self.baseline) - 1
        self.assertAlmostEqual(c.GetRelativeLengthDifference(), rel, delta=1e-12)
        self.assertIn("differs from the baseline's %.10g by %s relative, more than the tolerance "
                      "1e-09: the result is longer by" % (polyline_length(self.baseline), fmt(rel)),
                      report)
        self.assertIn("Passed: point count %d in both" % self.n, report)
        # The moved point no longer corresponds: the arrays are compared at the others.
        self.assertEqual(c.GetNumberOfCorrespondingPoints(), self.n - 1)
        distance = c.GetOutput().GetPointData().GetArray("BaselineDistance")
        self.assertAlmostEqual(distance.GetValue(k), 1e-3, delta=1e-15)
        self.assertEqual(c.GetOutput().GetFieldData().GetArray("BaselineComparisonPassed")
                         .GetValue(0), 0)
        # Loose enough tolerances accept the same perturbation.
        passed, c = self.compare(result, HausdorffTolerance=2e-3, LengthTolerance=1e-4)
        self.assertTrue(passed, c.GetReport())

    def test_shortened_path(self):
        keep = self.n - 3
        result = truncated(self.result, keep)
        passed, c = self.compare(result)
        report = c.GetReport()
        self.assertFalse(passed)
        self.assertEqual(c.GetFailedChecks(), C.POINT_COUNT | C.LENGTH | C.HAUSDORFF)
        self.assertIn("Point count: the result has %d points, the baseline %d: 3 fewer, more than "
                      "the tolerance of 0." % (keep, self.n), report)
        short = polyline_length(self.baseline) - polyline_length(result)
        self.assertIn("the result is shorter by %s." % fmt(short), report)
        # The farthest sample is the baseline's end, 100% along it, from the
        # result's new end.
        gap = math.dist(self.baseline.GetPoint(self.n - 1), result.GetPoint(keep - 1))
        self.assertAlmostEqual(c.GetHausdorffDistance(), gap, delta=1e-15)
        self.assertTrue(c.GetHausdorffOnBaseline())
        self.assertIn("The worst deviation is baseline point %d (1, 1, 0), %s, %s from the result"
                      % (self.n - 1, along(polyline_length(self.baseline),
                                           polyline_length(self.baseline), "baseline"), fmt(gap)),
                      report)
        # The GeodesicLength fields tell the same story.
        passed, c = self.compare(result, UseLengthField=True)
        self.assertIn("(GeodesicLength field data)", c.GetReport())
        self.assertEqual(c.GetFailedChecks() & C.LENGTH, C.LENGTH)

    def test_element_changed(self):
        k = 7
        result = copy(self.result)
        types = result.GetPointData().GetArray("ElementType")
        self.assertEqual(types.GetValue(k), 1)
        types.SetValue(k, 2)
        passed, c = self.compare(result)
        self.assertFalse(passed)
        self.assertEqual(c.GetFailedChecks(), C.ARRAYS)
        arc = self.result.GetPointData().GetArray("ArcLength").GetValue(k)
        self.assertIn("Arrays: ElementType differs at 1 of %d corresponding points, first at result "
                      "point %d %s: result 2 (face), baseline 1 (edge)"
                      % (self.n, k, along(arc, polyline_length(result), "result")), c.GetReport())

    def test_arc_length_and_missing_array(self):
        result = copy(self.result)
        arc = result.GetPointData().GetArray("ArcLength")
        arc.SetValue(10, arc.GetValue(10) + 5e-6)
        result.GetPointData().RemoveArray("ElementVertices")
        passed, c = self.compare(result)
        self.assertFalse(passed)
        self.assertEqual(c.GetFailedChecks(), C.ARRAYS)
        self.assertAlmostEqual(c.GetMaximumArcLengthDifference(), 5e-6, delta=1e-15)
        self.assertIn("the point array ElementVertices is missing from the result", c.GetReport())
        self.assertIn("ArcLength differs by up to 5e-06 (tolerance 1e-09), at result point 10 ",
                      c.GetReport())
        passed, c = self.compare(result, CheckArrays=False)
        self.assertTrue(passed, c.GetReport())

    def test_empty_result(self):
        passed, c = self.compare(vtkPolyData())
        self.assertFalse(passed)
        self.assertEqual(c.GetFailedChecks(), C.INPUT)
        self.assertIn("the result is empty (0 points) (did the filter report an error?)",
                      c.GetReport())

    def test_closed_loop_ends_correspond(self):
        # First and last point of a loop coincide; each corresponds to its own.
        defaults, case = bc.find_case("torus_closed_loop")
        baseline = bc.read_polydata(bc.baseline_file(case))
        n = baseline.GetNumberOfPoints()
        self.assertEqual(baseline.GetPoint(0), baseline.GetPoint(n - 1))
        comparison = bc.make_comparison(defaults, case)
        self.assertTrue(comparison.Compare(copy(baseline), baseline), comparison.GetReport())
        self.assertEqual(comparison.GetNumberOfCorrespondingPoints(), n)
        self.assertEqual(comparison.GetMaximumArcLengthDifference(), 0.0)


if __name__ == "__main__":
    result = unittest.main(exit=False, verbosity=2).result
    sys.exit(0 if result.wasSuccessful() else 1)
