"""ParaView's GeodesicMeasurement plugin (shipped with Debian's ParaView):
its "Geodesic Measurement" filter (vtkGeodesicsBetweenPoints), which snaps
each endpoint to the closest mesh vertex, runs the fast marching method of
its FmmMesh library from one endpoint and traces the path back down the
distance field. Run by pvpython.

The filter rebuilds its fast-marching mesh on every execution, so there is no
separate setup: the time per path includes it (setup_s stays empty). The
length is the filter's own TotalLength field (the length of the traced
polyline). Unreferenced points are dropped first; ids are those of the file.
"""

import os
import time

import bench_common as bc

PLUGIN = os.environ.get(
    "GEODESIC_MEASUREMENT_PLUGIN",
    "/usr/lib/x86_64-linux-gnu/paraview-5.11/plugins/GeodesicMeasurement/GeodesicMeasurement.so")


def main():
    args = bc.parse_args(__doc__)
    from paraview import simple
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkPolyData
    simple.LoadPlugin(PLUGIN, remote=False, ns=globals())
    pairs = bc.read_pairs(args.pairs, args.mesh_name)
    t0 = time.perf_counter()
    points, faces = bc.load_obj(args.mesh, args.cache)
    load_s = time.perf_counter() - t0
    points, faces, old_to_new = bc.compact(points, faces)
    rec = bc.Recorder(args, "paraview-fmm", len(points), len(faces))
    rec.data["load_s"] = load_s

    surface = simple.TrivialProducer()
    surface.GetClientSideObject().SetOutput(bc.vtk_polydata(points, faces))
    endpoints = vtkPolyData()
    endpoint_points = vtkPoints()
    endpoint_points.SetDataTypeToDouble()
    endpoint_points.SetNumberOfPoints(2)
    endpoints.SetPoints(endpoint_points)
    endpoint_source = simple.TrivialProducer()
    endpoint_source.GetClientSideObject().SetOutput(endpoints)
    proxy = globals()["GeodesicMeasurement"](Input=surface, Endpoints=endpoint_source)
    algorithm = proxy.GetClientSideObject()  # the vtkGeodesicsBetweenPoints itself
    rec.save()

    def solve(s, t):
        a, b = int(old_to_new[s]), int(old_to_new[t])
        if a < 0 or b < 0:
            raise ValueError("vertex %d or %d is not used by any triangle" % (s, t))
        endpoint_points.SetPoint(0, points[a])
        endpoint_points.SetPoint(1, points[b])
        endpoint_points.Modified()
        endpoints.Modified()
        t0 = time.perf_counter()
        algorithm.Update()
        ms = (time.perf_counter() - t0) * 1e3
        out = algorithm.GetOutputDataObject(0)
        total = out.GetFieldData().GetArray("TotalLength")
        if total is None or out.GetNumberOfPoints() < 2:
            raise RuntimeError("the filter returned no path")
        return ms, total.GetValue(0), {"polyline_length": bc.vtk_polyline_length(out)}

    rec.run(pairs, solve)
    times = sorted(p["time_ms"] for p in rec.data["pairs"] if p["ok"])
    print("paraview-fmm on %s: %d paths, median %.3f ms%s" % (
        args.mesh_name, len(times), times[len(times) // 2] if times else float("nan"),
        ("; " + rec.data["note"]) if rec.data["note"] else ""))


if __name__ == "__main__":
    main()
