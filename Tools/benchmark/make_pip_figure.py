"""Figure and summary of Tools/run-pip-benchmark.sh: per-path time through
the pip package's Python filter against the C++ filter on the same pairs.

    python make_pip_figure.py OUT.png RESULT.json...

Each pair's time per method is its fastest over the rounds (the machine is
shared, so the minimum is the least disturbed); the summary is the mean of
those per path, their ratio, and the median of the per-pair ratios. Needs matplotlib (a dependency of pyvista).
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def best_times(files):
    """{method: {(source, target): (best ms, length)}}, and the runs' settings."""
    best, settings = {}, {}
    for path in files:
        with open(path) as f:
            run = json.load(f)
        settings[run["method"]] = (run["mesh"], run["triangles"], run.get("global"))
        table = best.setdefault(run["method"], {})
        for p in run["pairs"]:
            if not p["ok"]:
                raise SystemExit("%s: pair %d-%d failed: %s" % (path, p["source"], p["target"], p["error"]))
            key = (p["source"], p["target"])
            old = table.get(key, (float("inf"), p["length"]))
            table[key] = (min(old[0], p["time_ms"]), p["length"])
    return best, settings


def main(out_png, files):
    best, settings = best_times(files)
    cxx, pip = best["cxx-filter"], best["pip-filter"]
    pairs = sorted(cxx)
    t_cxx = np.array([cxx[k][0] for k in pairs])
    t_pip = np.array([pip[k][0] for k in pairs])
    length_difference = max(abs(cxx[k][1] - pip[k][1]) for k in pairs)
    ratio = t_pip.mean() / t_cxx.mean()
    median_ratio = float(np.median(t_pip / t_cxx))  # robust to a pair disturbed in every round
    mesh, triangles, global_mode = settings["cxx-filter"]
    summary = ("%s (%d triangles), %d pairs, global mode %s: C++ filter %.2f ms per path, pip filter "
               "%.2f ms per path, ratio %.3f (median per pair %.3f); largest length difference %.1e"
               % (mesh, triangles, len(pairs), "on" if global_mode else "off", t_cxx.mean(),
                  t_pip.mean(), ratio, median_ratio, length_difference))
    fig, ax = plt.subplots(figsize=(6.4, 4.4), dpi=110)
    low, top = 0.8 * min(t_cxx.min(), t_pip.min()), 1.25 * max(t_cxx.max(), t_pip.max())
    x = np.geomspace(low, top, 50)
    ax.fill_between(x, 0.9 * x, 1.1 * x, color="0.9", label="within 10%")
    ax.plot(x, x, color="0.5", lw=1)
    ax.scatter(t_cxx, t_pip, s=18, color="tab:red", zorder=3, label="one vertex pair")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(low, top)
    ax.set_ylim(low, top)
    ax.set_xlabel("C++ vtkSurfaceGeodesicPath (Debian VTK 9.2), ms per path")
    ax.set_ylabel("pip package's Python filter (vtk wheel), ms per path")
    ax.set_title("%s: mean %.2f ms (C++) vs %.2f ms (pip), ratio %.3f (median per pair %.3f)" % (
        mesh.replace(".obj", ""), t_cxx.mean(), t_pip.mean(), ratio, median_ratio), fontsize=9)
    ax.legend(loc="upper left", fontsize=9)
    fig.tight_layout()
    fig.savefig(out_png)
    print(summary)
    return 0 if length_difference <= 1e-12 * max(cxx[k][1] for k in pairs) else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2:]))
