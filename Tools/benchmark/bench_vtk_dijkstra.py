"""VTK's vtkDijkstraGraphGeodesicPath (shortest path along mesh edges) from
the VTK that ships with ParaView; run by /usr/bin/python3 or pvpython.

StopWhenEndReached is turned on (VTK's default runs Dijkstra over the whole
mesh for every path; the path is the same either way). The adjacency is built
by the first Update on a mesh and reused afterwards: setup_s is that first
Update (with start = end, so that no search is done). Vertex ids are those of
the OBJ file (unreferenced points are isolated graph vertices).
"""

import time

import bench_common as bc


def main():
    args = bc.parse_args(__doc__)
    from vtkmodules.vtkFiltersModeling import vtkDijkstraGraphGeodesicPath
    pairs = bc.read_pairs(args.pairs, args.mesh_name)
    t0 = time.perf_counter()
    points, faces = bc.load_obj(args.mesh, args.cache)
    load_s = time.perf_counter() - t0
    rec = bc.Recorder(args, "vtk-dijkstra", len(points), len(faces))
    polydata = bc.vtk_polydata(points, faces)
    rec.data["load_s"] = load_s
    dijkstra = vtkDijkstraGraphGeodesicPath()
    dijkstra.SetInputData(polydata)
    dijkstra.StopWhenEndReachedOn()
    t0 = time.perf_counter()
    dijkstra.SetStartVertex(pairs[0][0])
    dijkstra.SetEndVertex(pairs[0][0])
    dijkstra.Update()
    rec.data["setup_s"] = time.perf_counter() - t0
    rec.save()

    def solve(s, t):
        dijkstra.SetStartVertex(s)
        dijkstra.SetEndVertex(t)
        t0 = time.perf_counter()
        dijkstra.Update()
        ms = (time.perf_counter() - t0) * 1e3
        ids = dijkstra.GetIdList()  # the path's vertex ids (output points are float)
        if ids.GetNumberOfIds() < 2:
            raise RuntimeError("no path")
        path = [ids.GetId(i) for i in range(ids.GetNumberOfIds())]
        if {path[0], path[-1]} != {s, t}:
            raise RuntimeError("the path does not join %d and %d" % (s, t))
        return ms, bc.polyline_length(points[path]), {}

    rec.run(pairs, solve)
    times = sorted(p["time_ms"] for p in rec.data["pairs"] if p["ok"])
    print("vtk-dijkstra on %s: %d paths, median %.3f ms, setup %.3f s" % (
        args.mesh_name, len(times), times[len(times) // 2] if times else float("nan"),
        rec.data["setup_s"]))


if __name__ == "__main__":
    main()
