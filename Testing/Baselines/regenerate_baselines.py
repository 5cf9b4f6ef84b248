"""Regenerates the baseline polylines Testing/Baselines/<case>.vtp from
cases.json. Run it on purpose only, through Tools/regenerate-baselines.sh
(which sets PYTHONPATH to a build); no test runs it.

    Tools/regenerate-baselines.sh                 # rewrite the cases that changed
    Tools/regenerate-baselines.sh --dry-run       # only report what would change
    Tools/regenerate-baselines.sh --all NAME ...  # rewrite these even if unchanged

A case is rewritten only when its baseline is missing or no longer matches
the filter's result within the case's tolerances, so that unchanged cases
stay byte-identical; the report of each changed case says how it changed.
A result that is empty, not locally shortest or misses its through_vertex is
never written. Review the diff and commit it with the reason for the change.
"""
import argparse
import os
import sys

import baseline_cases as bc


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*", metavar="CASE", help="cases (default: all)")
    parser.add_argument("--all", action="store_true",
                        help="rewrite the baselines even when they still match")
    parser.add_argument("--dry-run", action="store_true", help="compare only, write nothing")
    args = parser.parse_args()

    defaults, cases = bc.load_cases()
    known = {c["name"] for c in cases}
    unknown = [n for n in args.names if n not in known]
    if unknown:
        parser.error("unknown case(s) %s; cases: %s" % (", ".join(unknown), " ".join(sorted(known))))
    selected = [c for c in cases if not args.names or c["name"] in args.names]

    changed = refused = 0
    for case in selected:
        path = bc.baseline_file(case)
        result = bc.run_case(case)
        problems = bc.case_problems(case, result)
        if problems:
            refused += 1
            print("%s: NOT written, the result is wrong: %s" % (case["name"], "; ".join(problems)))
            continue
        try:
            baseline = bc.read_polydata(path)
            comparison = bc.make_comparison(defaults, case)
            matches = comparison.Compare(result, baseline)
            status = comparison.GetReport()
        except bc.ReadError as e:
            matches, status = False, "new baseline (%s)" % e
        if matches and not args.all:
            print("%s: unchanged" % case["name"])
            continue
        changed += 1
        if args.dry_run:
            print("%s: would write: %s" % (case["name"], status))
            continue
        bc.write_polydata(result, path)
        print("%s: wrote %s (%d points, %d bytes): %s" % (case["name"], os.path.relpath(path, bc.ROOT),
              result.GetNumberOfPoints(), os.path.getsize(path), status))

    print("%d case(s), %d %s, %d refused" % (len(selected), changed,
          "would change" if args.dry_run else "written", refused))
    if changed and not args.dry_run:
        print("Review with `git diff --stat Testing/Baselines` and commit the changed baselines "
              "with the reason for the change.")
    return 1 if refused else 0


if __name__ == "__main__":
    sys.exit(main())
