"""cases.json and the committed baselines agree, and the table covers the
spread of cases the project promises (issue 6): each mesh kind of Data/,
vertex ids, picked coordinates, waypoints, a closed loop, split legs, the
initial edge path and a path through a saddle vertex.

    /usr/bin/python3 TestBaselineTable.py     (PYTHONPATH: the build's site-packages)
"""
import glob
import os
import sys

import baseline_cases as bc
from surfacegeodesics import vtkSurfaceGeodesicPath
from geodesic_compare_checks import Checks


def main():
    check = Checks("baselines.table")
    defaults, cases = bc.load_cases()
    names = [c["name"] for c in cases]
    print("%d cases: %s" % (len(cases), " ".join(names)))

    files = {os.path.splitext(os.path.basename(p))[0]
             for p in glob.glob(os.path.join(bc.BASELINE_DIR, "*.vtp"))}
    for name in sorted(set(names) - files):
        check.fail("case %s has no baseline %s.vtp (run Tools/regenerate-baselines.sh %s)"
                   % (name, name, name))
    for name in sorted(files - set(names)):
        check.fail("%s.vtp is not a case of cases.json (remove it or add the case)" % name)

    for case in cases:
        check.true(os.path.isfile(bc.mesh_file(case)), "%s: mesh %s exists" % (case["name"],
                                                                               case["mesh"]))
        try:
            bc.configure_filter(vtkSurfaceGeodesicPath(), case)  # one way of giving endpoints
        except ValueError as e:
            check.fail(str(e))
        if case["name"] in files:
            size = os.path.getsize(bc.baseline_file(case))
            check.true(size < 100_000, "%s.vtp is small: %d bytes" % (case["name"], size))

    def some(predicate, what):
        hits = [c["name"] for c in cases if predicate(c)]
        check.true(bool(hits), "a case with " + what)
        print("  %-34s %s" % (what + ":", " ".join(hits)))

    for mesh in ("plane", "cylinder", "cone", "sphere", "torus", "plane_with_hole", "terrain",
                 "saddle"):
        some(lambda c, m=mesh: c["mesh"] == m + ".vtp", "mesh " + mesh)
    some(lambda c: "start_vertex" in c or "waypoint_ids" in c, "vertex ids")
    some(lambda c: "start_point" in c, "picked coordinates")
    some(lambda c: len(c.get("waypoint_ids", c.get("waypoints", []))) > 2, "waypoints")
    some(lambda c: c.get("global", True) is False, "the local mode")
    some(lambda c: c.get("closed_loop"), "a closed loop")
    some(lambda c: c.get("split_legs"), "split legs")
    some(lambda c: c.get("output_initial_path"), "the initial edge path")
    some(lambda c: c["mesh"] == "saddle.vtp" and c.get("through_vertex") == 840,
         "the saddle vertex 840")
    saddle = bc.read_polydata(os.path.join(bc.DATA_DIR, "saddle.vtp"))
    check.true(saddle.GetPoint(840) == (0.0, 0.0, 0.0),
               "saddle.vtp vertex 840 is the saddle point at the origin: %s" % (saddle.GetPoint(840),))
    check.true(defaults["point_count"] == 0 and max(defaults["length"], defaults["hausdorff"],
                                                    defaults["arc_length"]) <= 1e-6,
               "default tolerances are tight: %s" % defaults)
    return check.finish()


if __name__ == "__main__":
    sys.exit(main())
