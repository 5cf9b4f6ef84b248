"""Per-path time through vtkSurfaceGeodesicPath: the C++ filter (the CMake
build's compiled module, in /usr/bin/python3) or the pip package's
pure-Python filter (in a virtual environment with pip vtk), on the same mesh
and vertex pairs. The mesh is converted once (the first Update, setup_s);
each path then only changes StartVertex/EndVertex, as a pipeline that moves
its endpoints does. Each pair runs --repeat times; its time is the fastest.

    python bench_filter.py --method cxx-filter|pip-filter --mesh M.obj --pairs P.csv --out R.json
                           [--repeat N] [--global on|off] [--record-as NAME]

This is also the re-query case of Tools/run-benchmarks.sh (issue 13): every
timed Update after the first changes only the end points, and the run fails
if the filter rebuilt the topology. --record-as names the method in R.json
(default: --method), so that runs in both modes can sit side by side.
"""

import time

import bench_common as bc

IMPLEMENTATIONS = {"cxx-filter": "compiled", "pip-filter": "python"}


def main():
    def extra(p):
        p.add_argument("--repeat", type=int, default=3)
        p.add_argument("--global", dest="global_mode", choices=("on", "off"),
                       help="SetGlobal (default: the filter's default)")
        p.add_argument("--record-as", help="method name written to the result file")
    args = bc.parse_args(__doc__, methods=sorted(IMPLEMENTATIONS), extra=extra)
    import surfacegeodesics
    from surfacegeodesics import vtkSurfaceGeodesicPath
    if surfacegeodesics.IMPLEMENTATION != IMPLEMENTATIONS[args.method]:
        raise SystemExit("%s needs the %s filter; this Python has the %s one" % (
            args.method, IMPLEMENTATIONS[args.method], surfacegeodesics.IMPLEMENTATION))
    pairs = bc.read_pairs(args.pairs, args.mesh_name)
    t0 = time.perf_counter()
    points, faces = bc.load_obj(args.mesh, args.cache)
    polydata = bc.vtk_polydata(points, faces)
    rec = bc.Recorder(args, args.record_as or args.method, len(points), len(faces))
    rec.data["load_s"] = time.perf_counter() - t0
    geodesic = vtkSurfaceGeodesicPath()
    geodesic.SetInputData(polydata)
    if args.global_mode and hasattr(geodesic, "SetGlobal"):
        geodesic.SetGlobal(args.global_mode == "on")
    elif args.global_mode == "on":  # a build older than the global mode
        raise SystemExit("this vtkSurfaceGeodesicPath has no global mode")
    rec.data["global"] = bool(geodesic.GetGlobal()) if hasattr(geodesic, "GetGlobal") else False
    t0 = time.perf_counter()
    geodesic.SetStartVertex(pairs[0][0])
    geodesic.SetEndVertex(pairs[0][1])
    geodesic.Update()
    rec.data["setup_s"] = time.perf_counter() - t0  # topology + the first path
    rec.save()

    def solve(s, t):
        geodesic.SetStartVertex(s)
        geodesic.SetEndVertex(t)
        best = float("inf")
        for _ in range(args.repeat):
            geodesic.Modified()  # re-run the query, not the topology build
            t0 = time.perf_counter()
            geodesic.Update()
            best = min(best, (time.perf_counter() - t0) * 1e3)
        output = geodesic.GetOutput()
        if output.GetNumberOfPoints() < 2:
            raise RuntimeError("no path")
        length = output.GetFieldData().GetArray("GeodesicLength").GetValue(0)
        return best, length, {"points": output.GetNumberOfPoints()}

    rec.run(pairs, solve)
    if geodesic.GetTopologyBuildCount() != 1:
        raise SystemExit("the topology was built %d times" % geodesic.GetTopologyBuildCount())
    times = sorted(p["time_ms"] for p in rec.data["pairs"] if p["ok"])
    print("%s on %s: %d paths, mean %.3f ms, median %.3f ms, setup %.3f s" % (
        args.method, args.mesh_name, len(times), sum(times) / len(times), times[len(times) // 2],
        rec.data["setup_s"]))


if __name__ == "__main__":
    main()
