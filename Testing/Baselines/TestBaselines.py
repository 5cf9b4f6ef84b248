"""One baseline case through vtkSurfaceGeodesicPath, compared with its
committed baseline Testing/Baselines/<case>.vtp by vtkGeodesicPathComparison
with the tolerances of cases.json.

    /usr/bin/python3 TestBaselines.py CASE     (PYTHONPATH: the build's site-packages)

Prints the case and the comparison's report; exits 1 on a mismatch. A
mismatch means the filter's output changed: if the change is intended,
regenerate the baseline with Tools/regenerate-baselines.sh and commit it.
"""
import os
import sys

import baseline_cases as bc
from geodesic_compare_checks import Checks


def main(name):
    defaults, case = bc.find_case(name)
    check = Checks(name)
    print("case %s: %s, %s" % (name, case["mesh"], case["description"]))

    baseline = bc.read_polydata(bc.baseline_file(case))
    # The committed baseline itself must be a good path (a bad one would
    # make a broken filter look fine).
    for problem in bc.case_problems(case, baseline):
        check.fail("baseline: " + problem)

    result = bc.run_case(case)
    for problem in bc.case_problems(case, result):
        check.fail("result: " + problem)

    comparison = bc.make_comparison(defaults, case)
    passed = comparison.Compare(result, baseline)
    print(comparison.GetReport())
    check.true(passed, "the result matches the baseline (report above)")
    check.true(comparison.GetFailedChecks() == 0, "no failed check: %d" % comparison.GetFailedChecks())
    tol = bc.tolerances(defaults, case)
    check.true(comparison.GetHausdorffDistance() <= tol["hausdorff"], "Hausdorff within tolerance")
    check.true(comparison.GetNumberOfCorrespondingPoints() == result.GetNumberOfPoints(),
               "every result point corresponds to a baseline point: %d of %d"
               % (comparison.GetNumberOfCorrespondingPoints(), result.GetNumberOfPoints()))
    # The comparison's output: the result with each point's distance to the baseline.
    distance = comparison.GetOutput().GetPointData().GetArray("BaselineDistance")
    check.true(distance is not None and distance.GetNumberOfTuples() == result.GetNumberOfPoints(),
               "BaselineDistance has one value per result point")
    if distance is not None:
        check.true(distance.GetRange()[1] <= tol["hausdorff"],
                   "BaselineDistance at most the tolerance: %g" % distance.GetRange()[1])
    passed_field = comparison.GetOutput().GetFieldData().GetArray("BaselineComparisonPassed")
    check.true(passed_field is not None and passed_field.GetValue(0) == 1,
               "BaselineComparisonPassed field is 1")

    # The result survives the same file round trip as a baseline.
    copy = os.path.join(output_dir(), name + ".vtp")
    bc.write_polydata(result, copy)
    check.true(comparison.Compare(bc.read_polydata(copy), baseline),
               "the result written and read back still matches: " + comparison.GetReport())
    return check.finish()


def output_dir():
    out = os.environ.get("SURFACEGEODESICS_TEST_OUTPUT_DIR", ".")
    os.makedirs(out, exist_ok=True)
    return out


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: TestBaselines.py CASE")
    sys.exit(main(sys.argv[1]))
