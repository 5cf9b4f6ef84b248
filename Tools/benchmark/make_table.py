"""Builds the benchmark table from the result JSON files of one run and
prints it; with --write, also writes BENCHMARKS.md (table, machine, date,
command, notes). Needs the standard library only.

Reference lengths, per pair: the `exact` column of the reference CSV (MMP)
for the meshes it covers; else a `reference-<mesh>.json` of the run (MMP on
the unsubdivided mesh: midpoint subdivision leaves the surface, hence every
geodesic distance between original vertices, unchanged); else the shortest
length any surface-path method found, and the table says so.
"""

import argparse
import csv
import glob
import json
import math
import os
import platform
import subprocess

import speed_tables

METHODS = [
    ("ours", "ours (SurfaceGeodesics)"),
    ("ours-1thread", "ours, one thread per path"),
    ("ours-global", "ours, global mode (certified)"),
    ("meshlib", "MeshLib computeGeodesicPath"),
    ("flipout", "potpourri3d FlipOut"),
    ("vtk-dijkstra", "VTK Dijkstra (edges)"),
    ("paraview-fmm", "ParaView GeodesicMeasurement (FMM)"),
    ("mmp", "pygeodesic exact MMP"),
]
# Methods whose result is a path on the surface, so never shorter than the
# exact length: candidates for the "best found" reference.
SURFACE_PATHS = {"ours", "ours-1thread", "ours-global", "meshlib", "flipout", "vtk-dijkstra", "mmp"}
WITHIN = 1e-6
WITHIN_EXACT = 1e-9
METHOD_NOTES = [
    "ours, global mode: `GeodesicSolver::computePath` with `GeodesicOptions::global` (the "
    "default of the VTK filter, the plugin and the CLI): the local geodesic first, then the "
    "exact window propagation bounded by its length; `certified` counts the paths the search "
    "proved shortest. Its time per path includes the local geodesic.",
    "ours: `GeodesicSolver::computePath` with default options (relaxation from both the "
    "edge path and the across-face start path, the shorter kept), vertex to vertex, with "
    "`GeodesicOptions::legThreads = 2`: the two starts are relaxed at the same time on two "
    "threads, as the VTK filter, the pip module and `geodesic-path` do on a machine with two or "
    "more cores (`NumberOfThreads` 0, the default); `ours, one thread per path` is the same on "
    "one thread (the same lengths, to the last bit). Setup is "
    "`TriangleMesh::build` and the search graph (`GeodesicSolver::searchGraph()`). One untimed "
    "warm-up path first (as for MeshLib and FlipOut).",
    "MeshLib: `computeGeodesicPath(mesh, start, end, GeodesicPathApprox.DijkstraAStar)` with "
    "its default of at most 100 reduction iterations; MeshLib stores float32 coordinates.",
    "FlipOut: potpourri3d `EdgeFlipGeodesicSolver(V, F).find_geodesic_path(a, b)` with its "
    "defaults (run to convergence).",
    "VTK Dijkstra: `vtkDijkstraGraphGeodesicPath` with StopWhenEndReached on (same path, "
    "faster); setup is its adjacency build. Length summed in double over the path's vertices.",
    "ParaView FMM: the GeodesicMeasurement plugin's \"Geodesic Measurement\" filter "
    "(vtkGeodesicsBetweenPoints: fast marching from one end, path traced back through the "
    "distance field), its TotalLength; the filter rebuilds its fast-marching mesh on every "
    "run, so its time per path includes that setup.",
    "MMP: pygeodesic `PyGeodesicAlgorithmExact(points, faces).geodesicDistance(a, b)`.",
    "Python peers get the mesh without its unreferenced points (the bunny has 1,113), with the "
    "vertex ids mapped; times are of the library call only, from Python.",
]


def percentile(values, q):
    v = sorted(values)
    if not v:
        return float("nan")
    rank = q / 100.0 * (len(v) - 1)
    lo = int(math.floor(rank))
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (rank - lo) * (v[hi] - v[lo])


def load_results(directory):
    runs = {}
    for path in sorted(glob.glob(os.path.join(directory, "*.json"))):
        with open(path) as f:
            data = json.load(f)
        if "pairs" in data:  # the batch results have their own loader
            runs[(data["mesh"], data["method"])] = data
    return runs


def load_reference_csv(path):
    ref = {}
    if path and os.path.exists(path):
        with open(path, newline="") as f:
            for row in csv.DictReader(f):
                ref[(row["mesh"], int(row["source"]), int(row["target"]))] = float(row["exact"])
    return ref


def references(mesh, runs, ref_csv):
    """(source, target) -> (length, kind) with kind 'exact' or 'best'."""
    out = {}
    pairs = set()
    for (m, method), data in runs.items():
        if m == mesh:
            pairs.update((p["source"], p["target"]) for p in data["pairs"])
    coarse = runs.get((mesh, "exact-reference"))
    coarse_len = {(p["source"], p["target"]): p["length"] for p in coarse["pairs"]
                  if p["ok"]} if coarse else {}
    for key in pairs:
        if (mesh,) + key in ref_csv:
            out[key] = (ref_csv[(mesh,) + key], "exact")
        elif key in coarse_len:
            out[key] = (coarse_len[key], "exact")
        else:
            found = [p["length"] for (m, method), d in runs.items()
                     if m == mesh and method in SURFACE_PATHS for p in d["pairs"]
                     if p["ok"] and (p["source"], p["target"]) == key]
            if found:
                out[key] = (min(found), "best")
    return out


def method_stats(data, refs):
    ok = [p for p in data["pairs"] if p["ok"] and p["time_ms"] is not None]
    times = [p["time_ms"] for p in ok]
    excess = [(p["length"] - refs[(p["source"], p["target"])][0]) /
              refs[(p["source"], p["target"])][0]
              for p in ok if (p["source"], p["target"]) in refs]
    return {
        "done": len(ok), "total": len(data["pairs"]) + data.get("skipped", 0),
        "failed": len(data["pairs"]) - len(ok),
        "median": percentile(times, 50), "p90": percentile(times, 90),
        "setup": data.get("setup_s"),
        "excess_median": percentile(excess, 50) if excess else float("nan"),
        "excess_worst": max(excess) if excess else float("nan"),
        "excess_mean": sum(excess) / len(excess) if excess else float("nan"),
        "within": (sum(abs(e) <= WITHIN for e in excess) / len(excess)) if excess else float("nan"),
        "within_exact": (sum(abs(e) <= WITHIN_EXACT for e in excess) / len(excess))
        if excess else float("nan"),
        "certified": sum(bool(p.get("certified")) for p in ok),
        "note": data.get("note", ""),
    }


def fmt(x, spec):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return "-"
    return format(x, spec)


def percent(x):
    return "-" if x is None or math.isnan(x) else "%.0f%%" % (100 * x)


def fmt_excess(x):
    if x is None or math.isnan(x):
        return "-"
    if abs(x) < 1e-12:
        return "0"
    return "%.2e" % x


def build_tables(runs, ref_csv, mesh_order):
    lines = []
    notes = []
    summary = {}
    header = ("| mesh | method | paths | median ms | p90 ms | median / ours | setup s "
              "| excess median | excess worst | within 1e-6 | within 1e-9 |")
    lines += [header, "|" + "---|" * 11]
    for mesh in mesh_order:
        refs = references(mesh, runs, ref_csv)
        if not refs and not any(m == mesh for m, _ in runs):
            continue
        kinds = {k for _, k in refs.values()}
        n_best = sum(k == "best" for _, k in refs.values())
        ours = runs.get((mesh, "ours"))
        ours_median = method_stats(ours, refs)["median"] if ours else float("nan")
        tris = max((d["triangles"] for (m, _), d in runs.items() if m == mesh), default=0)
        label = "%s (%s tri)" % (mesh.replace(".obj", ""), "{:,}".format(tris))
        if n_best:
            label += " [%d of %d pairs vs best found]" % (n_best, len(refs))
            notes.append("%s: %d of %d pairs have no exact length; their excess is relative to "
                         "the shortest path found by any surface-path method." %
                         (mesh, n_best, len(refs)))
        for method, name in METHODS:
            data = runs.get((mesh, method))
            if data is None:
                continue
            s = method_stats(data, refs)
            summary[(mesh, method)] = s
            if s["done"] == 0:
                lines.append("| %s | %s | 0/%d | skipped | | | | | | | |" % (label, name, s["total"]))
                if s["note"]:
                    notes.append("%s, %s: %s" % (mesh, name, s["note"]))
                continue
            paths = "%d/%d" % (s["done"], s["total"])
            if s["failed"]:
                paths += " (%d failed)" % s["failed"]
            ratio = s["median"] / ours_median if ours_median and not math.isnan(ours_median) else None
            lines.append("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                label, name, paths, fmt(s["median"], ".3g"), fmt(s["p90"], ".3g"),
                fmt(ratio, ".3g"), fmt(s["setup"], ".3g"), fmt_excess(s["excess_median"]),
                fmt_excess(s["excess_worst"]), percent(s["within"]), percent(s["within_exact"])))
            if s["note"]:
                notes.append("%s, %s: %s" % (mesh, name, s["note"]))
        if kinds == {"exact"} and mesh not in {m for m, _, _ in ref_csv} and \
                (mesh, "exact-reference") in runs:
            notes.append("%s: exact lengths from MMP (pygeodesic) on the unsubdivided mesh; "
                         "midpoint subdivision keeps the surface, so the geodesic distance "
                         "between original vertices is the same (MMP there took a median %.0f ms "
                         "per path on the coarse mesh)." % (
                             mesh, method_stats(runs[(mesh, "exact-reference")], refs)["median"]))
    return lines, notes, summary


def ours_table(runs, mesh_order):
    lines = ["| mesh | triangles | setup s (topology + search graph) | s per 1M triangles | first path ms "
             "| topology B/tri | solver B/tri | total B/tri | peak RSS MB |",
             "|---|---|---|---|---|---|---|---|---|"]
    for mesh in mesh_order:
        d = runs.get((mesh, "ours"))
        if not d:
            continue
        tris = d["triangles"]
        solver = d.get("solver_memory_bytes", -1)
        total = speed_tables.bytes_per_triangle(d)
        lines.append("| %s | {:,} | %.3f | %.3f | %s | %.0f | %s | %s | %.0f |".format(tris) % (
            mesh.replace(".obj", ""), d["setup_s"], d["setup_s"] * 1e6 / tris,
            fmt(d.get("first_path_ms"), ".3g"), d["memory_bytes"] / tris,
            "%.0f" % (solver / tris) if solver >= 0 else "-",
            "%.0f" % total if total is not None else "-",
            d["peak_rss_bytes"] / 1e6))
    return lines


def global_table(summary, runs, mesh_order):
    """The global mode beside MMP and our local mode, with its memory."""
    lines = ["| mesh | certified | median ms | p90 ms | MMP / global | global / local "
             "| within 1e-9 | solver peak B/tri | peak RSS MB |",
             "|---|---|---|---|---|---|---|---|---|"]
    for mesh in mesh_order:
        g, d = summary.get((mesh, "ours-global")), runs.get((mesh, "ours-global"))
        if not g or not d:
            continue
        mmp, local = summary.get((mesh, "mmp")), summary.get((mesh, "ours"))

        def ratio(a, b):
            if not a or not b or a["done"] == 0 or b["done"] == 0:
                return "-"
            return "%.3g" % (a["median"] / b["median"])
        solver = d.get("solver_memory_bytes", -1)
        lines.append("| %s | %d/%d | %s | %s | %s | %s | %s | %s | %.0f |" % (
            mesh.replace(".obj", ""), g["certified"], g["total"], fmt(g["median"], ".3g"),
            fmt(g["p90"], ".3g"), ratio(mmp, g), ratio(g, local), percent(g["within_exact"]),
            "%.0f" % (solver / d["triangles"]) if solver >= 0 else "-",
            d["peak_rss_bytes"] / 1e6))
    return lines


def global_targets(summary, mesh_order):
    out = []

    def verdict(ok):
        return "met" if ok else "MISSED"
    for mesh in mesh_order:
        g = summary.get((mesh, "ours-global"))
        if not g:
            continue
        exact = g["within_exact"]
        out.append("- 100%% of pairs within 1e-9 of exact and certified on %s: %s within, "
                   "%d of %d certified: %s." % (
                       mesh, percent(exact), g["certified"], g["total"],
                       verdict(exact == 1 and g["certified"] == g["total"])))
    for mesh in mesh_order:
        g, mmp = summary.get((mesh, "ours-global")), summary.get((mesh, "mmp"))
        if not g or not mmp or mmp["done"] == 0 or mesh.startswith("spot"):
            continue
        out.append("- Median per path at most 1/20 of MMP's on %s: %.3g ms vs MMP %.3g ms "
                   "(MMP/global = %.1f): %s." % (mesh, g["median"], mmp["median"],
                                                  mmp["median"] / g["median"],
                                                  verdict(20 * g["median"] <= mmp["median"])))
    for mesh in mesh_order:
        g, local = summary.get((mesh, "ours-global")), summary.get((mesh, "ours"))
        if not g or not local:
            continue
        out.append("- Stretch: at most 5 times our local mode on %s: global/local = %.2f: %s." % (
            mesh, g["median"] / local["median"], verdict(g["median"] <= 5 * local["median"])))
    return out


def targets(summary, runs, big_mesh, mesh_order):
    out = []
    ours = summary.get((big_mesh, "ours"))
    ml = summary.get((big_mesh, "meshlib"))
    fo = summary.get((big_mesh, "flipout"))

    def verdict(ok):
        return "met" if ok else "MISSED"
    if ours and ml:
        out.append("- At least as fast as MeshLib on %s: ours %.3g ms vs MeshLib %.3g ms median "
                   "per path: %s (ours/MeshLib = %.2f)." % (
                       big_mesh, ours["median"], ml["median"],
                       verdict(ours["median"] <= ml["median"]), ours["median"] / ml["median"]))
    if ours and fo:
        out.append("- At least 5x faster than FlipOut on %s: FlipOut/ours = %.2f: %s." % (
            big_mesh, fo["median"] / ours["median"], verdict(fo["median"] >= 5 * ours["median"])))
    big = [(m, d) for (m, meth), d in runs.items() if meth == "ours" and d["triangles"] >= 100000]
    if big:
        per_m = max((d["setup_s"] * 1e6 / d["triangles"], m) for m, d in big)
        with_first = max(((d["setup_s"] + max(0, d.get("first_path_ms") or 0) / 1e3) * 1e6 /
                          d["triangles"], m) for m, d in big)
        out.append("- Setup (topology + search graph) under 1 s per 1M triangles: worst %.3f s per 1M (%s); "
                   "build + first path (lazy search setup) worst %.3f s per 1M (%s): %s." % (
                       per_m[0], per_m[1], with_first[0], with_first[1], verdict(per_m[0] < 1)))
    worst_mem = max((((d["memory_bytes"] + max(0, d.get("solver_memory_bytes", -1))) /
                      d["triangles"], m) for (m, meth), d in runs.items() if meth == "ours"),
                    default=None)
    if worst_mem:
        out.append("- Memory under 300 bytes per triangle (topology + solver scratch): worst %.0f "
                   "(%s): %s." % (worst_mem[0], worst_mem[1], verdict(worst_mem[0] < 300)))
    for mesh in mesh_order:
        o, f = summary.get((mesh, "ours")), summary.get((mesh, "flipout"))
        if not o or not f or f["done"] == 0:
            continue
        ok = o["within"] >= f["within"] and o["excess_mean"] <= f["excess_mean"] + 1e-12
        ours_len = {(p["source"], p["target"]): p["length"] for p in runs[(mesh, "ours")]["pairs"]
                    if p["ok"]}
        flip_len = {(p["source"], p["target"]): p["length"]
                    for p in runs[(mesh, "flipout")]["pairs"] if p["ok"]}
        common = [k for k in ours_len if k in flip_len]
        shorter = sum((flip_len[k] - ours_len[k]) > WITHIN * flip_len[k] for k in common)
        longer = sum((ours_len[k] - flip_len[k]) > WITHIN * flip_len[k] for k in common)
        out.append("- Accuracy at least FlipOut's on %s: within 1e-6 %.0f%% vs %.0f%%, mean "
                   "excess %s vs %s; per pair ours is shorter on %d, longer on %d of %d: %s." % (
                       mesh, 100 * o["within"], 100 * f["within"], fmt_excess(o["excess_mean"]),
                       fmt_excess(f["excess_mean"]), shorter, longer, len(common), verdict(ok)))
    return out


def load_batch_results(directory):
    """mesh -> {threads: data} from the batch-<threads>.json files of the run."""
    out = {}
    for path in sorted(glob.glob(os.path.join(directory, "*--batch-*.json"))):
        with open(path) as f:
            data = json.load(f)
        out.setdefault(data["mesh"], {})[int(data["threads"])] = data
    return out


def machine():
    def sh(cmd):
        try:
            return subprocess.run(cmd, shell=True, capture_output=True, text=True).stdout.strip()
        except OSError:
            return ""
    model = sh("lscpu | sed -n 's/^Model name: *//p'") or platform.processor()
    cores = os.cpu_count()
    mem = sh("awk '/MemTotal/ {printf \"%.1f GiB\", $2/1048576}' /proc/meminfo")
    osname = sh(". /etc/os-release && echo $PRETTY_NAME")
    return "%s, %s cores, %s RAM, %s" % (model, cores, mem, osname)


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--results", required=True)
    p.add_argument("--reference-csv")
    p.add_argument("--meshes", required=True, help="comma-separated mesh labels, table order")
    p.add_argument("--big-mesh", default="bunny-1M", help="mesh of the speed targets")
    p.add_argument("--write", help="BENCHMARKS.md to write")
    p.add_argument("--command", default="")
    p.add_argument("--date", default="")
    p.add_argument("--extra-note", action="append", default=[])
    p.add_argument("--analysis", help="hand-written Markdown appended to BENCHMARKS.md "
                   "(profile findings), with its own date and commit")
    p.add_argument("--long-path-meshes", default="",
                   help="comma-separated labels of the long-path grids, smallest first")
    args = p.parse_args()
    order = args.meshes.split(",")
    grids = [g for g in args.long_path_meshes.split(",") if g]
    all_runs = load_results(args.results)
    runs = {k: v for k, v in all_runs.items() if k[0] in order}
    ref_csv = load_reference_csv(args.reference_csv)
    table, notes, summary = build_tables(runs, ref_csv, order)
    ours = ours_table(runs, order)
    goals = targets(summary, runs, args.big_mesh, order)
    global_lines = global_table(summary, runs, order)
    global_goals = global_targets(summary, order)
    batch_runs = load_batch_results(args.results)
    speed = speed_tables.local_speed_table(summary, order)
    long_paths = speed_tables.long_path_table(all_runs, grids)
    requery = speed_tables.requery_lines(all_runs)
    batch = speed_tables.batch_table(batch_runs)
    speed_goals = speed_tables.targets(summary, all_runs, order, grids, batch_runs)
    text = "\n".join(table) + "\n"
    print(text)
    print("\n".join(ours))
    print("\nTargets (issue 7):\n" + "\n".join(goals))
    print("\n" + "\n".join(global_lines))
    print("\nTargets (issue 11):\n" + "\n".join(global_goals))
    print("\n" + "\n".join(speed + [""] + long_paths + [""] + requery + [""] + batch))
    print("\nTargets (issue 13):\n" + "\n".join(speed_goals))
    for n in notes:
        print("note: " + n)
    if args.write:
        md = ["# Benchmarks", "",
              "Geodesic paths between the same vertex pairs on the same meshes, all methods "
              "measured in one run of `Tools/run-benchmarks.sh`.", "",
              "- Machine: %s." % machine(),
              "- Date: %s." % args.date,
              "- Command: `%s`" % args.command, ""]
        md += ["## Per path (after setup)", "",
               "Times are per path in milliseconds (median and 90th percentile over the pairs); "
               "`median / ours` is the method's median over ours (above 1: ours is faster). "
               "`setup s` is the one-off cost before the first path (our topology build, "
               "MeshLib's mesh, FlipOut's solver, MMP's mesh, VTK's adjacency). Excess is "
               "(length - exact) / exact; `within 1e-6` is the fraction of pairs whose "
               "|excess| <= 1e-6 (`within 1e-9` likewise).", ""]
        md += table + [""]
        md += ["## Our setup and memory", "",
               "Setup is `TriangleMesh::build` and the search graph (`GeodesicSolver::searchGraph()`: "
               "vertex order, edge and across-face arcs, landmark distances on meshes of 1,000 vertices or more); the first path (an untimed warm-up, "
               "not in the table above) touches the scratch memory, so build + first path bounds "
               "the real setup. Memory: "
               "`TriangleMesh::memoryBytes()` and `GeodesicSolver::memoryBytes()` after the "
               "paths; peak RSS is the whole process, input arrays included.", ""] + ours + [""]
        md += ["## Global mode (certified shortest paths)", "",
               "`certified`: paths the exact search proved globally shortest; `MMP / global`: "
               "pygeodesic's exact MMP median over ours in the same run (above 1: ours is faster; "
               "on the subdivided meshes MMP is skipped); `global / local`: the global mode's "
               "median over the local mode's; `solver peak B/tri`: "
               "`GeodesicSolver::memoryBytes()` after the paths (the exact search keeps its "
               "largest buffers for the next query) per triangle.", ""] + global_lines + [""]
        md += ["## Speed of the local mode (issue 13)", "",
               "The local mode's median per path beside MeshLib's and FlipOut's, from the "
               "table above, and its accuracy beside the fraction it had before issue 13.",
               ""] + speed + [""]
        md += ["### Long paths", "",
               "Corner to corner on the bumpy terrain grid of issue 13 (`make_terrain_grid.py`: "
               "N x N vertices on [0, 10]^2, two triangles per cell); `passes`: our relaxation "
               "passes (summed over the two starts); `ours B/tri`: topology + solver scratch "
               "after the path, per triangle; excess is against the shortest of the "
               "three lengths (no exact reference).", ""] + long_paths + [""]
        md += ["### Re-query through the VTK filter", "",
               "`vtkSurfaceGeodesicPath` (the C++ filter, from Python) on bunny-1M: the topology "
               "is built by the first Update; each timed Update changes only the end points "
               "(`bench_filter.py`; the run fails if the topology is rebuilt).", ""] + requery + [""]
        md += ["### Many paths on threads", "",
               "`geodesic::computePaths` on the pairs of each mesh, one and two threads, "
               "local mode; `same lengths`: every path's length equal to the last bit to "
               "the one-thread run.", ""] + batch + [""]
        md += ["## Targets of issue 13", ""] + speed_goals + [""]
        md += ["## Targets of issue 7", ""] + goals + [""]
        md += ["## Targets of issue 11", ""] + global_goals + [""]
        md += ["## Notes", ""] + ["- " + n for n in notes + METHOD_NOTES + args.extra_note] + [""]
        if args.analysis and os.path.exists(args.analysis):
            with open(args.analysis) as f:
                md += [f.read().rstrip(), ""]
        with open(args.write, "w") as f:
            f.write("\n".join(md))
        print("wrote " + args.write)


if __name__ == "__main__":
    main()
