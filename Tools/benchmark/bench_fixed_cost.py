"""The fixed cost of a filter Update (issue 27): on one mesh and its vertex
pairs, in local mode, the time per path of the numpy API (GeodesicMesh.path,
the core and its Python wrapping only), and the time of a filter Update that
only moves the end points, for the C++ vtkSurfaceGeodesicPath and the pip
package's Python one; each beside the floor of its kind, the Update of a
filter that does nothing, measured in the same process: vtkPassThrough on the
same input for the C++ filter, an empty VTKPythonAlgorithmBase with the
filter's ports (2 inputs, 3 outputs) for the pip one. A filter's fixed cost
is its time minus the numpy API's on the same pairs; the issue asks it to be
at most 0.05 ms above its floor. Every method runs once per round, the rounds
interleaved so that a busy machine slows them alike (each method run twice in
a round, the second run timed), and each pair's time is its best round. The C++ filter runs in Debian's Python with the CMake build,
the numpy API in the pip environment: its fixed cost compares two processes,
so the report takes the quietest of several runs of each side (the
smallest sum of its times; Tools/run-benchmarks.sh alternates them), which a
load that comes and goes affects least.

    /usr/bin/python3 bench_fixed_cost.py --side cxx --mesh M.obj --pairs P.csv --mesh-name spot.obj --out cxx.json
    VENV/bin/python  bench_fixed_cost.py --side pip --mesh M.obj --pairs P.csv --mesh-name spot.obj --out pip.json
    python3          bench_fixed_cost.py --report cxx.json pip.json [pip-oldest.json, more runs ...]

--side cxx needs the CMake build's module on PYTHONPATH (its surfacegeodesics
has the compiled filter), --side pip an environment with the pip package.
"""
import argparse
import json
import sys
import time

TARGET_MS = 0.05  # the bound on a fixed cost above its floor


def _timed_rounds(methods, pairs, rounds):
    """{name: mean over pairs of the best of `rounds` runs}; methods is a
    list of (name, prepare(s, t), run())."""
    totals = {name: 0.0 for name, _, _ in methods}
    for s, t in pairs:
        best = {name: float("inf") for name, _, _ in methods}
        for name, prepare, _ in methods:
            prepare(s, t)
        for _ in range(rounds):
            for name, _, run in methods:
                # Timed warm, as in a loop of its own: the numpy API and the
                # pip filter each have their own copy of the mesh, which the
                # other's run pushes out of the caches.
                run()
                start = time.perf_counter()
                run()
                best[name] = min(best[name], time.perf_counter() - start)
        for name in totals:
            totals[name] += best[name]
    return {name: 1e3 * total / len(pairs) for name, total in totals.items()}


def _local_filter(filter_class, polydata, pairs):
    geodesic = filter_class()
    geodesic.SetInputData(polydata)
    geodesic.SetGlobal(False)
    geodesic.SetStartVertex(pairs[0][0])
    geodesic.SetEndVertex(pairs[0][1])
    geodesic.Update()  # the topology, built once

    def prepare(s, t):
        geodesic.SetStartVertex(s)
        geodesic.SetEndVertex(t)

    def run():
        geodesic.Modified()
        geodesic.Update()
    return geodesic, prepare, run


def _floor(algorithm):
    algorithm.Update()

    def run():
        algorithm.Modified()
        algorithm.Update()
    return lambda s, t: None, run


def measure(side, polydata, points, faces, pairs, rounds):
    import surfacegeodesics
    from surfacegeodesics import vtkSurfaceGeodesicPath
    expected = {"cxx": "compiled", "pip": "python"}[side]
    if surfacegeodesics.IMPLEMENTATION != expected:
        raise SystemExit("--side %s needs the %s filter; this Python has the %s one"
                         % (side, expected, surfacegeodesics.IMPLEMENTATION))
    geodesic, prepare, run = _local_filter(vtkSurfaceGeodesicPath, polydata, pairs)
    methods = [(side + "-filter", prepare, run)]
    if side == "cxx":
        from vtkmodules.vtkFiltersCore import vtkPassThrough
        floor = vtkPassThrough()
        floor.SetInputData(polydata)
        methods.append(("cxx-floor",) + _floor(floor))
    else:
        from vtkmodules.util.vtkAlgorithm import VTKPythonAlgorithmBase
        from vtkmodules.vtkCommonDataModel import vtkDataObject
        from vtkmodules.vtkCommonExecutionModel import vtkAlgorithm

        class Empty(VTKPythonAlgorithmBase):
            """The pip filter's ports and types, and nothing to do."""

            def __init__(self):
                VTKPythonAlgorithmBase.__init__(self, nInputPorts=2, nOutputPorts=3,
                                                outputType="vtkPolyData")

            def FillInputPortInformation(self, port, info):
                info.Set(vtkAlgorithm.INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet" if port else "vtkDataSet")
                if port:
                    info.Set(vtkAlgorithm.INPUT_IS_OPTIONAL(), 1)
                return 1

            def FillOutputPortInformation(self, port, info):
                info.Set(vtkDataObject.DATA_TYPE_NAME(), "vtkTable" if port == 1 else "vtkPolyData")
                return 1

            def RequestData(self, request, in_info, out_info):
                return 1

        floor = Empty()
        floor.SetInputDataObject(0, polydata)
        methods.append(("pip-floor",) + _floor(floor))
        mesh = surfacegeodesics.GeodesicMesh(points, faces)
        pair = {}
        methods.insert(0, ("numpy", lambda s, t: pair.update(s=s, t=t),
                           lambda: mesh.path(pair["s"], pair["t"], global_=False)))
    times = _timed_rounds(methods, pairs, rounds)
    if geodesic.GetTopologyBuildCount() != 1:
        raise SystemExit("the topology was built %d times" % geodesic.GetTopologyBuildCount())
    from vtkmodules.vtkCommonCore import vtkVersion
    return {"side": side, "vtk": vtkVersion.GetVTKVersion(), "pairs": len(pairs), "rounds": rounds,
            "python": "%d.%d.%d" % sys.version_info[:3], "times_ms": times}


def _best(results):
    """Of the runs of one side and VTK version, the quietest (the smallest
    sum of its times), so that the times compared come from one run."""
    best = {}
    for r in results:
        key = (r["side"], r["vtk"])
        total = sum(r["times_ms"].values())
        runs = best[key][1] + 1 if key in best else 1
        if key not in best or total < sum(best[key][0]["times_ms"].values()):
            best[key] = (r, runs)
        else:
            best[key] = (best[key][0], runs)
    return [dict(r, runs=runs) for r, runs in best.values()]


def report(results):
    """The fixed-cost line(s), one per pip VTK: the three times side by side,
    the floors, and each filter's fixed cost above its floor against the
    target."""
    results = _best(results)
    cxx = next((r for r in results if r["side"] == "cxx"), None)
    lines = []
    for pip in (r for r in results if r["side"] == "pip"):
        t = pip["times_ms"]
        numpy_ms = t["numpy"]
        parts = ["numpy API %.3f ms" % numpy_ms]
        margins = []
        if cxx:
            c = cxx["times_ms"]
            fixed = c["cxx-filter"] - numpy_ms
            margins.append(fixed - c["cxx-floor"])
            parts.append("C++ filter %.3f ms (VTK %s; fixed %.3f, floor vtkPassThrough %.3f: %+.3f)"
                         % (c["cxx-filter"], cxx["vtk"], fixed, c["cxx-floor"], margins[-1]))
        fixed = t["pip-filter"] - numpy_ms
        margins.append(fixed - t["pip-floor"])
        parts.append("pip filter %.3f ms (vtk %s; fixed %.3f, floor empty VTKPythonAlgorithmBase %.3f: %+.3f)"
                     % (t["pip-filter"], pip["vtk"], fixed, t["pip-floor"], margins[-1]))
        verdict = ("meets" if all(m <= TARGET_MS for m in margins) else
                   "misses by %.3f ms" % (max(margins) - TARGET_MS))
        lines.append("Fixed cost per Update on %s, %d pairs, local mode, best of %d interleaved rounds, "
                     "quietest of %d runs: %s; %s the target of %.2f ms above the floor" % (
                         pip["mesh"], pip["pairs"], pip["rounds"], pip["runs"], " | ".join(parts),
                         verdict, TARGET_MS))
    return lines


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--side", choices=("cxx", "pip"))
    p.add_argument("--mesh")
    p.add_argument("--mesh-name")
    p.add_argument("--pairs")
    p.add_argument("--cache")
    p.add_argument("--rounds", type=int, default=20)
    p.add_argument("--out")
    p.add_argument("--report", nargs="+", metavar="RESULT_JSON")
    args = p.parse_args()
    if args.report:
        results = []
        for path in args.report:
            with open(path) as f:
                results.append(json.load(f))
        print("\n".join(report(results)))
        return
    import bench_common as bc
    pairs = bc.read_pairs(args.pairs, args.mesh_name)
    points, faces = bc.load_obj(args.mesh, args.cache)
    result = measure(args.side, bc.vtk_polydata(points, faces), points, faces, pairs, args.rounds)
    result["mesh"] = args.mesh_name
    print("%s side (vtk %s): %s" % (args.side, result["vtk"], ", ".join(
        "%s %.4f ms" % item for item in result["times_ms"].items())))
    if args.out:
        with open(args.out, "w") as f:
            json.dump(result, f, indent=1)


if __name__ == "__main__":
    main()
