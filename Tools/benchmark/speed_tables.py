"""The sections of BENCHMARKS.md for issue 13 (speed of the local mode), built
from the result files of one run by make_table.py: the local mode against
MeshLib and FlipOut on every mesh, the long-path case (terrain grids, corner
to corner), the re-query case through the C++ VTK filter and the batch of
pairs on threads, each with its target and a met/MISSED verdict. Standard
library only.
"""

import math
import statistics

# Fractions of pairs within 1e-6 of the exact length that the local mode had
# before issue 13 (BENCHMARKS.md of issue 7): speed must not cost accuracy.
ACCURACY_FLOOR = {"spot.obj": 0.80, "stanford-bunny.obj": 0.50, "nefertiti.obj": 0.20,
                  "bunny-1M": 0.20, "bunny-4M": 0.35}
REQUERY_TARGET_MS = 50.0
BATCH_TARGET = 1.7


def _median(values):
    return statistics.median(values) if values else float("nan")


def _ok_pairs(data):
    return [p for p in data["pairs"] if p["ok"] and p["time_ms"] is not None] if data else []


def _median_ms(data):
    return _median([p["time_ms"] for p in _ok_pairs(data)])


def _fmt(x, spec="%.3g"):
    return "-" if x is None or (isinstance(x, float) and math.isnan(x)) else spec % x


def _verdict(ok):
    return "met" if ok else "MISSED"


def local_speed_table(summary, mesh_order):
    lines = ["| mesh | ours ms | ours, 1 thread ms | MeshLib ms | ours / MeshLib | FlipOut ms | "
             "FlipOut / ours | within 1e-6 (before) |", "|---|---|---|---|---|---|---|---|"]
    for mesh in mesh_order:
        o, o1, m, f = (summary.get((mesh, k)) for k in ("ours", "ours-1thread", "meshlib", "flipout"))
        if not o:
            continue
        floor = ACCURACY_FLOOR.get(mesh)
        lines.append("| %s | %s | %s | %s | %s | %s | %s | %.0f%% (%s) |" % (
            mesh, _fmt(o["median"]), _fmt(o1 and o1["median"]), _fmt(m and m["median"]),
            _fmt(m and o["median"] / m["median"], "%.2f"), _fmt(f and f["median"]),
            _fmt(f and f["median"] / o["median"], "%.2f"), 100 * o["within"],
            "-" if floor is None else "%.0f%%" % (100 * floor)))
    return lines


def bytes_per_triangle(d):
    """Topology + solver scratch per triangle after the paths, or None."""
    if d.get("memory_bytes", -1) < 0 or d.get("solver_memory_bytes", -1) < 0:
        return None
    return (d["memory_bytes"] + d["solver_memory_bytes"]) / d["triangles"]


def long_path_table(runs, grids):
    lines = ["| grid | triangles | ours ms | passes | ours B/tri | MeshLib ms | FlipOut ms | "
             "ours / MeshLib | FlipOut / ours | excess: ours, MeshLib, FlipOut |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for grid in grids:
        o, m, f = (runs.get((grid, k)) for k in ("ours", "meshlib", "flipout"))
        if not o or not _ok_pairs(o):
            continue
        lengths = [_ok_pairs(d)[0]["length"] if _ok_pairs(d) else None for d in (o, m, f)]
        shortest = min(x for x in lengths if x is not None)
        excess = ", ".join("-" if x is None else "%.1e" % ((x - shortest) / shortest)
                           for x in lengths)
        om, mm, fm = _median_ms(o), _median_ms(m), _median_ms(f)
        lines.append("| %s | %d | %s | %d | %s | %s | %s | %s | %s | %s |" % (
            grid, o["triangles"], _fmt(om, "%.4g"), _ok_pairs(o)[0].get("iterations", -1),
            _fmt(bytes_per_triangle(o), "%.0f"), _fmt(mm, "%.4g"), _fmt(fm, "%.4g"),
            _fmt(mm and om / mm, "%.2f"), _fmt(fm and fm / om, "%.2f"), excess))
    return lines


def requery_lines(runs):
    out = []
    for name, mode in (("requery-local", "local"), ("requery-global", "global")):
        d = runs.get(("bunny-1M", name))
        if not d or not _ok_pairs(d):
            continue
        out.append("- %s mode: %d far pairs on bunny-1M, median %.1f ms per Update, fastest "
                   "of 3 (setup, the first Update with the topology build: %.2f s)." % (
                       mode, len(_ok_pairs(d)), _median_ms(d), d.get("setup_s") or float("nan")))
    return out


def batch_table(batch_runs):
    """batch_runs: mesh -> {threads: data} with data['pairs_per_s']."""
    lines = ["| mesh | pairs | 1 thread pairs/s | 2 threads pairs/s | speed-up | same lengths |",
             "|---|---|---|---|---|---|"]
    for mesh, by_threads in batch_runs.items():
        one, two = by_threads.get(1), by_threads.get(2)
        if not one or not two:
            continue
        lines.append("| %s | %d | %.2f | %.2f | %.2f | %s |" % (
            mesh, one["paths"], one["pairs_per_s"], two["pairs_per_s"],
            two["pairs_per_s"] / one["pairs_per_s"],
            "yes" if two.get("identical") else "NO"))
    return lines


def targets(summary, runs, mesh_order, grids, batch_runs):
    out = []
    for mesh in mesh_order:
        o, m, f = (summary.get((mesh, k)) for k in ("ours", "meshlib", "flipout"))
        if not o:
            continue
        if m:
            r = o["median"] / m["median"]
            out.append("- At most MeshLib's time on %s: ours/MeshLib = %.2f: %s (goal beyond: "
                       "half, %s)." % (mesh, r, _verdict(r <= 1), _verdict(r <= 0.5)))
        if f:
            r = f["median"] / o["median"]
            out.append("- At least 5x faster than FlipOut on %s: FlipOut/ours = %.2f: %s." % (
                mesh, r, _verdict(r >= 5)))
        floor = ACCURACY_FLOOR.get(mesh)
        if floor is not None:
            out.append("- Accuracy kept on %s: within 1e-6 %.0f%% (before %.0f%%): %s." % (
                mesh, 100 * o["within"], 100 * floor, _verdict(o["within"] >= floor - 1e-9)))
    req = runs.get(("bunny-1M", "requery-local"))
    if req and _ok_pairs(req):
        ms = _median_ms(req)
        out.append("- Re-query through the VTK filter on bunny-1M at most %.0f ms: median "
                   "%.1f ms: %s." % (REQUERY_TARGET_MS, ms, _verdict(ms <= REQUERY_TARGET_MS)))
    last = grids[-1] if grids else None
    o, m, f = (runs.get((last, k)) for k in ("ours", "meshlib", "flipout"))
    if o and _ok_pairs(o):
        om = _median_ms(o)
        if f and _ok_pairs(f):
            r = _median_ms(f) / om
            out.append("- Long path on %s at least 2x faster than FlipOut: FlipOut/ours = %.2f: "
                       "%s." % (last, r, _verdict(r >= 2)))
        if m and _ok_pairs(m):
            r = om / _median_ms(m)
            out.append("- Long path on %s within 2x of MeshLib: ours/MeshLib = %.2f: %s." % (
                last, r, _verdict(r <= 2)))
    done = [g for g in grids if runs.get((g, "ours")) and _ok_pairs(runs[(g, "ours")])]
    for a, b in zip(done, done[1:]):
        da, db = runs[(a, "ours")], runs[(b, "ours")]
        tri = db["triangles"] / da["triangles"]
        t = _median_ms(db) / _median_ms(da)
        out.append("- Time per path growing no faster than the mesh, %s to %s: time x%.2f for "
                   "triangles x%.2f: %s." % (a, b, t, tri, _verdict(t <= tri * 1.05)))
    memory = [(b, g) for g in done
              if (b := bytes_per_triangle(runs[(g, "ours")])) is not None]
    if memory:
        worst = max(memory)
        out.append("- Memory under 300 bytes per triangle on the long paths (topology + solver "
                   "scratch): worst %.0f (%s): %s." % (worst[0], worst[1], _verdict(worst[0] < 300)))
    for mesh, by_threads in batch_runs.items():
        one, two = by_threads.get(1), by_threads.get(2)
        if one and two:
            r = two["pairs_per_s"] / one["pairs_per_s"]
            out.append("- Batch on 2 threads at least %.1fx one thread on %s: %.2f, lengths %s: "
                       "%s." % (BATCH_TARGET, mesh, r,
                                "identical" if two.get("identical") else "DIFFERENT",
                                _verdict(r >= BATCH_TARGET and two.get("identical"))))
    return out
