"""Shared helpers of the benchmark's Python peers (run by /usr/bin/python3,
pvpython and the benchmark's virtual environment alike; needs numpy only).

Meshes are read from OBJ (v and f records, polygons fan-triangulated) and
cached as .npz so that the several peers of one mesh do not each parse a file
of millions of triangles. Results go to one JSON file per (method, mesh) in
the format of bench_geodesic.cpp's --json, rewritten after every path so that
a run stopped by its time limit still leaves the paths it finished.
"""

import argparse
import csv
import json
import os
import time

import numpy as np


def parse_args(description, methods=None, extra=None):
    p = argparse.ArgumentParser(description=description,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--mesh", required=True, help="OBJ file")
    p.add_argument("--pairs", required=True, help="CSV with source,target (and mesh) columns")
    p.add_argument("--mesh-name", help="mesh label; rows of --pairs with another mesh are skipped"
                   " (default: the file name of --mesh)")
    p.add_argument("--out", required=True, help="result JSON file")
    p.add_argument("--budget", type=float, default=600.0,
                   help="seconds for setup and paths; pairs left when it is spent are skipped")
    p.add_argument("--cache", help="directory for .npz copies of parsed meshes")
    if methods:
        p.add_argument("--method", required=True, choices=methods)
    if extra:
        extra(p)
    args = p.parse_args()
    if not args.mesh_name:
        args.mesh_name = os.path.basename(args.mesh)
    return args


def _parse_obj(path):
    vertex_lines, face_lines = [], []
    with open(path, "rb") as f:
        for line in f:
            if line.startswith(b"v "):
                vertex_lines.append(line[2:])
            elif line.startswith(b"f "):
                face_lines.append(line[2:])
    points = np.array(b" ".join(vertex_lines).split(), dtype=np.float64)
    if points.size != 3 * len(vertex_lines):  # "v x y z w" or colours: per-line parse
        points = np.array([[float(t) for t in l.split()[:3]] for l in vertex_lines])
    points = points.reshape(-1, 3)
    simple = all(b"/" not in l for l in face_lines[:1000])
    if simple:
        faces = np.array(b" ".join(face_lines).split(), dtype=np.int64)
        simple = faces.size == 3 * len(face_lines)
    if not simple:
        tris = []
        for l in face_lines:
            idx = [int(t.split(b"/")[0]) for t in l.split()]
            idx = [i - 1 if i > 0 else len(points) + i for i in idx]
            tris.extend([idx[0], idx[k], idx[k + 1]] for k in range(1, len(idx) - 1))
        faces = np.array(tris, dtype=np.int64)
    else:
        faces = faces - 1
        faces[faces < 0] += len(points) + 1  # negative (relative) indices
    return points, faces.reshape(-1, 3)


def load_obj(path, cache_dir=None):
    """Points (n x 3 float64, file order) and triangles (m x 3 int64, 0-based)."""
    cached = None
    if cache_dir:
        st = os.stat(path)
        cached = os.path.join(cache_dir, "%s-%d-%d.npz" % (
            os.path.basename(path), st.st_size, int(st.st_mtime)))
        if os.path.exists(cached):
            with np.load(cached) as data:
                return data["points"], data["faces"]
    points, faces = _parse_obj(path)
    if cached:
        os.makedirs(cache_dir, exist_ok=True)
        tmp = cached + ".tmp.npz"
        np.savez(tmp, points=points, faces=faces)
        os.replace(tmp, cached)
    return points, faces


def compact(points, faces):
    """Drops unreferenced points. Returns (points, faces, old_to_new) where
    old_to_new[i] is the new id of file vertex i, or -1 if it was dropped."""
    used = np.zeros(len(points), dtype=bool)
    used[faces.ravel()] = True
    old_to_new = np.full(len(points), -1, dtype=np.int64)
    old_to_new[used] = np.arange(int(used.sum()))
    return points[used], old_to_new[faces], old_to_new


def read_pairs(path, mesh_name):
    pairs = []
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            if "mesh" in row and row["mesh"] != mesh_name:
                continue
            pairs.append((int(row["source"]), int(row["target"])))
    if not pairs:
        raise SystemExit("%s has no vertex pair for mesh '%s'" % (path, mesh_name))
    return pairs


def polyline_length(points):
    p = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    return float(np.linalg.norm(np.diff(p, axis=0), axis=1).sum()) if len(p) > 1 else 0.0


class Recorder:
    """Collects per-path records and keeps the JSON file up to date."""

    def __init__(self, args, method, vertices, triangles):
        self.path = args.out
        self.budget = args.budget
        self.start = time.perf_counter()
        self.data = {"method": method, "mesh": args.mesh_name, "vertices": int(vertices),
                     "triangles": int(triangles), "load_s": None, "setup_s": None,
                     "memory_bytes": -1, "peak_rss_bytes": -1, "skipped": 0, "note": "",
                     "complete": False, "pairs": []}

    def over_budget(self):
        return time.perf_counter() - self.start > self.budget

    def add(self, source, target, time_ms, length, ok=True, error="", **extra):
        finite = lambda x: float(x) if x is not None and np.isfinite(x) else None
        rec = {"source": int(source), "target": int(target), "time_ms": finite(time_ms),
               "length": finite(length) if ok else None, "ok": bool(ok), "error": error}
        rec.update(extra)
        self.data["pairs"].append(rec)
        self.save()

    def run(self, pairs, solve):
        """solve(source, target) -> (time_ms, length, extra dict); exceptions
        are recorded as failed paths."""
        for i, (s, t) in enumerate(pairs):
            if self.over_budget():
                self.data["skipped"] = len(pairs) - i
                self.data["note"] = ("time budget of %.0f s spent: %d of %d pairs skipped"
                                     % (self.budget, len(pairs) - i, len(pairs)))
                break
            try:
                ms, length, extra = solve(s, t)
                self.add(s, t, ms, length, **extra)
            except Exception as e:  # a peer failing on one pair must not stop the run
                self.add(s, t, float("nan"), float("nan"), ok=False, error=repr(e)[:200])
        self.finish()

    def finish(self):
        self.data["peak_rss_bytes"] = peak_rss_bytes()
        self.data["complete"] = True
        self.save()

    def save(self):
        tmp = self.path + ".tmp"
        with open(tmp, "w") as f:
            json.dump(self.data, f, indent=None, allow_nan=False, default=str)
        os.replace(tmp, self.path)


def peak_rss_bytes():
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return -1


def vtk_polydata(points, faces):
    """A vtkPolyData of triangles sharing the given points (vtkOBJReader would
    split vertices at texture seams, which disconnects the surface)."""
    from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray
    from vtkmodules.vtkCommonCore import vtkPoints
    from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
    vtk_points = vtkPoints()
    vtk_points.SetData(numpy_to_vtk(np.ascontiguousarray(points, dtype=np.float64), deep=True))
    offsets = np.arange(0, 3 * len(faces) + 1, 3, dtype=np.int64)
    cells = vtkCellArray()
    cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=True),
                  numpy_to_vtkIdTypeArray(np.ascontiguousarray(faces, dtype=np.int64).ravel(),
                                          deep=True))
    polydata = vtkPolyData()
    polydata.SetPoints(vtk_points)
    polydata.SetPolys(cells)
    return polydata


def vtk_polyline_length(polydata):
    from vtkmodules.util.numpy_support import vtk_to_numpy
    # A failed update leaves empty points (None before the filters followed
    # vtkDijkstraGraphGeodesicPath): no length.
    if polydata.GetPoints() is None or polydata.GetNumberOfPoints() == 0:
        return float("nan")
    return polyline_length(vtk_to_numpy(polydata.GetPoints().GetData()))
