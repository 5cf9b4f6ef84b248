"""Python peers of the benchmark, run in the benchmark's virtual environment:

  flipout  potpourri3d's EdgeFlipGeodesicSolver.find_geodesic_path (FlipOut:
           edge flips from the Dijkstra path to a locally shortest path);
  meshlib  MeshLib's computeGeodesicPath with the A* Dijkstra start path
           (then path reduction, at most 100 iterations: MeshLib's default);
  mmp      pygeodesic's exact MMP distance (Kirsanov's implementation).

Unreferenced points are dropped first (potpourri3d and pygeodesic reject or
mishandle them); vertex ids in the pairs file and in the output are those of
the OBJ file. Times are of the library call alone (Python conversion of the
returned path excluded); setup_s is the solver/mesh construction.
"""

import importlib
import time

import numpy as np

import bench_common as bc


def setup_flipout(points, faces):
    import potpourri3d as pp3d
    solver = pp3d.EdgeFlipGeodesicSolver(points, faces)

    def solve(a, b):
        t0 = time.perf_counter()
        path = solver.find_geodesic_path(a, b)
        ms = (time.perf_counter() - t0) * 1e3
        return ms, bc.polyline_length(path), {}
    return solve


def setup_meshlib(points, faces):
    import meshlib.mrmeshnumpy as mn
    import meshlib.mrmeshpy as mr
    mesh = mn.meshFromFacesVerts(faces.astype(np.int32), points.astype(np.float32))
    if mesh.topology.numValidVerts() != len(points):
        raise SystemExit("MeshLib changed the vertex count (%d -> %d): ids would not match"
                         % (len(points), mesh.topology.numValidVerts()))
    approx = mr.GeodesicPathApprox.DijkstraAStar

    def solve(a, b):
        t0 = time.perf_counter()
        start = mr.MeshTriPoint(mesh.topology, mr.VertId(int(a)))
        end = mr.MeshTriPoint(mesh.topology, mr.VertId(int(b)))
        path = mr.computeGeodesicPath(mesh, start, end, approx)
        ms = (time.perf_counter() - t0) * 1e3
        # MeshLib stores float32 points; the length is summed in double over
        # the exact file positions of the end vertices and MeshLib's edge points.
        inner = [mesh.edgePoint(e) for e in path]
        poly = [points[a]] + [(p.x, p.y, p.z) for p in inner] + [points[b]]
        return ms, bc.polyline_length(poly), {"path_points": len(poly)}
    return solve


def setup_mmp(points, faces):
    import pygeodesic.geodesic as geodesic
    algorithm = geodesic.PyGeodesicAlgorithmExact(points, faces)

    def solve(a, b):
        t0 = time.perf_counter()
        distance, _ = algorithm.geodesicDistance(int(a), int(b))
        ms = (time.perf_counter() - t0) * 1e3
        return ms, float(distance), {}
    return solve


SETUPS = {"flipout": setup_flipout, "meshlib": setup_meshlib, "mmp": setup_mmp}
MODULES = {"flipout": ["potpourri3d"], "meshlib": ["meshlib.mrmeshpy", "meshlib.mrmeshnumpy"],
           "mmp": ["pygeodesic.geodesic"]}
WARMUP = {"flipout": True, "meshlib": True, "mmp": False}


def extra_arguments(p):
    p.add_argument("--as-reference", action="store_true",
                   help="record the run as the exact reference of --mesh-name (method "
                   "'exact-reference'), e.g. MMP on the mesh a subdivided one was made from")
    p.add_argument("--skip", metavar="REASON",
                   help="do not run: record every pair as skipped, with this reason")


def main():
    args = bc.parse_args(__doc__, methods=sorted(SETUPS), extra=extra_arguments)
    pairs = bc.read_pairs(args.pairs, args.mesh_name)
    method = "exact-reference" if args.as_reference else args.method
    if args.skip:
        rec = bc.Recorder(args, method, 0, 0)
        rec.data["skipped"] = len(pairs)
        rec.data["note"] = args.skip
        rec.finish()
        print("%s on %s: skipped: %s" % (method, args.mesh_name, args.skip))
        return
    t0 = time.perf_counter()
    points, faces = bc.load_obj(args.mesh, args.cache)
    load_s = time.perf_counter() - t0
    points, faces, old_to_new = bc.compact(points, faces)
    rec = bc.Recorder(args, method, len(points), len(faces))
    rec.data["load_s"] = load_s
    for module in MODULES[args.method]:  # import time is not setup time
        importlib.import_module(module)
    t0 = time.perf_counter()
    solve_new = SETUPS[args.method](points, faces)
    rec.data["setup_s"] = time.perf_counter() - t0
    rec.save()

    def solve(s, t):
        a, b = int(old_to_new[s]), int(old_to_new[t])
        if a < 0 or b < 0:
            raise ValueError("vertex %d or %d is not used by any triangle" % (s, t))
        return solve_new(a, b)

    if WARMUP[args.method]:  # first-call costs (lazy caches) are not per-path costs
        t0 = time.perf_counter()
        try:
            solve(*pairs[0])
        except Exception:
            pass  # recorded as a failed path by the timed run
        rec.data["first_path_ms"] = (time.perf_counter() - t0) * 1e3
    rec.run(pairs, solve)
    done = [p for p in rec.data["pairs"] if p["ok"]]
    times = [p["time_ms"] for p in done]
    print("%s on %s: %d paths, median %.3f ms, setup %.3f s%s" % (
        method, args.mesh_name, len(done), np.median(times) if times else float("nan"),
        rec.data["setup_s"], ("; " + rec.data["note"]) if rec.data["note"] else ""))


if __name__ == "__main__":
    main()
