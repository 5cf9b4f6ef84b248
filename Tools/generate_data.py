#!/usr/bin/python3
"""Writes the small test and demo meshes of Data/ (XML PolyData, triangles only).

Regenerate (from the repository root, with the system Python that has VTK):

    /usr/bin/python3 Tools/generate_data.py            # writes Data/*.vtp
    /usr/bin/python3 Tools/generate_data.py --out DIR  # somewhere else

The output is deterministic: fixed seeds (Python's random.Random, whose
random() sequence is stable across Python versions), no timestamps, so a
rerun gives the same bytes and a changed mesh shows up as a reviewed diff.

Meshes (points in double precision, zlib-compressed inline base64):
  sphere.vtp          vtkSphereSource, 48 x 24: curved, closed.
  plane.vtp           flat square, interior vertices jittered: developable.
  cylinder.vtp        open tube (a prism): developable, two boundary loops.
  cone.vtp            open cone (a pyramid): developable except at the apex.
  torus.vtp           vtkParametricTorus: positive and negative curvature.
  saddle.vtp          height field z = x^2 - y^2, a saddle vertex at the origin.
  terrain.vtp         noisy height field (value-noise octaves), 20000 triangles.
  plane_with_hole.vtp flat square with a round hole: paths bend around a boundary.
"""

import argparse
import math
import os
import random
import sys

from vtkmodules.vtkCommonCore import VTK_DOUBLE, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkCommonComputationalGeometry import vtkParametricTorus
from vtkmodules.vtkFiltersCore import vtkCleanPolyData, vtkTriangleFilter
from vtkmodules.vtkFiltersSources import vtkParametricFunctionSource, vtkSphereSource
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

MAX_BYTES = 1_500_000  # keep the repository small: fail loudly if a mesh grows


def make_polydata(points, triangles):
    """vtkPolyData from a list of (x, y, z) and a list of (i, j, k)."""
    vtk_points = vtkPoints()
    vtk_points.SetDataType(VTK_DOUBLE)
    vtk_points.SetNumberOfPoints(len(points))
    for i, p in enumerate(points):
        vtk_points.SetPoint(i, p)
    cells = vtkCellArray()
    for tri in triangles:
        cells.InsertNextCell(3, tri)
    poly = vtkPolyData()
    poly.SetPoints(vtk_points)
    poly.SetPolys(cells)
    return poly


def grid_triangles(nx, ny, index):
    """Triangles of an nx-by-ny vertex grid; index(i, j) is the vertex id.

    The diagonal alternates like a checkerboard ("union jack"), so that
    vertices with i + j even have 8 neighbours and the mesh has no preferred
    diagonal direction.
    """
    tris = []
    for j in range(ny - 1):
        for i in range(nx - 1):
            a, b = index(i, j), index(i + 1, j)
            c, d = index(i + 1, j + 1), index(i, j + 1)
            if (i + j) % 2 == 0:
                tris += [(a, b, c), (a, c, d)]
            else:
                tris += [(a, b, d), (b, c, d)]
    return tris


def height_field(nx, ny, x0, x1, y0, y1, height, jitter=None):
    """Grid over [x0,x1]x[y0,y1] with z = height(x, y); jitter(i, j) -> (dx, dy)."""
    points = []
    for j in range(ny):
        for i in range(nx):
            x = x0 + (x1 - x0) * i / (nx - 1)
            y = y0 + (y1 - y0) * j / (ny - 1)
            if jitter is not None and 0 < i < nx - 1 and 0 < j < ny - 1:
                dx, dy = jitter(i, j)
                x, y = x + dx, y + dy
            points.append((x, y, height(x, y)))
    return make_polydata(points, grid_triangles(nx, ny, lambda i, j: j * nx + i))


def sphere():
    source = vtkSphereSource()
    source.SetRadius(1.0)
    source.SetThetaResolution(48)
    source.SetPhiResolution(24)
    source.SetOutputPointsPrecision(vtkSphereSource.DOUBLE_PRECISION)
    source.Update()
    # Only the geometry: drop the normals the source adds.
    poly = vtkPolyData()
    poly.SetPoints(source.GetOutput().GetPoints())
    poly.SetPolys(source.GetOutput().GetPolys())
    return poly


def plane():
    n = 31
    spacing = 2.0 / (n - 1)
    rng = random.Random(20240611)
    # Up to a quarter of the spacing: every quad stays convex, no flipped face.
    def jitter(i, j):
        return ((rng.random() - 0.5) * 0.5 * spacing, (rng.random() - 0.5) * 0.5 * spacing)
    return height_field(n, n, -1.0, 1.0, -1.0, 1.0, lambda x, y: 0.0, jitter)


def cylinder():
    around, rings = 48, 25
    radius, height = 1.0, 3.0
    points = []
    for j in range(rings):
        z = -0.5 * height + height * j / (rings - 1)
        for i in range(around):
            t = 2.0 * math.pi * i / around
            points.append((radius * math.cos(t), radius * math.sin(t), z))
    # Periodic in i: the seam shares its vertices, so the tube is closed around.
    tris = grid_triangles(around + 1, rings, lambda i, j: j * around + i % around)
    return make_polydata(points, tris)


def cone():
    around, rings = 48, 16
    radius, height = 1.0, 2.0
    points = [(0.0, 0.0, height)]  # the apex, vertex 0
    for j in range(1, rings + 1):
        s = j / rings  # ring j: a scaled copy of the base, so each side stays planar
        for i in range(around):
            t = 2.0 * math.pi * i / around
            points.append((s * radius * math.cos(t), s * radius * math.sin(t), height * (1.0 - s)))
    ring = lambda i, j: 1 + (j - 1) * around + i % around
    tris = [(0, ring(i, 1), ring(i + 1, 1)) for i in range(around)]
    for j in range(1, rings):
        for i in range(around):
            a, b = ring(i, j), ring(i + 1, j)
            c, d = ring(i + 1, j + 1), ring(i, j + 1)
            tris += [(a, d, c), (a, c, b)] if (i + j) % 2 == 0 else [(a, d, b), (b, d, c)]
    return make_polydata(points, tris)


def torus():
    surface = vtkParametricTorus()
    surface.SetRingRadius(1.0)
    surface.SetCrossSectionRadius(0.4)
    source = vtkParametricFunctionSource()
    source.SetParametricFunction(surface)
    source.SetUResolution(64)
    source.SetVResolution(32)
    source.SetOutputPointsPrecision(vtkParametricFunctionSource.DOUBLE_PRECISION)
    source.GenerateNormalsOff()
    source.SetScalarModeToNone()
    triangles = vtkTriangleFilter()
    triangles.SetInputConnection(source.GetOutputPort())
    # The source repeats the seam points; merge them so the torus is closed.
    clean = vtkCleanPolyData()
    clean.SetInputConnection(triangles.GetOutputPort())
    clean.SetTolerance(1e-9)
    clean.SetOutputPointsPrecision(vtkCleanPolyData.DOUBLE_PRECISION)
    clean.Update()
    poly = vtkPolyData()
    poly.SetPoints(clean.GetOutput().GetPoints())
    poly.SetPolys(clean.GetOutput().GetPolys())
    return poly


def saddle():
    # 41 x 41: the origin is vertex (20, 20), with 8 neighbours.
    return height_field(41, 41, -1.0, 1.0, -1.0, 1.0, lambda x, y: x * x - y * y)


def terrain():
    rng = random.Random(7)
    octaves = []
    for cells, amplitude in ((4, 1.0), (8, 0.5), (16, 0.25), (32, 0.12)):
        lattice = [[rng.random() - 0.5 for _ in range(cells + 1)] for _ in range(cells + 1)]
        octaves.append((cells, amplitude, lattice))

    def value_noise(u, v, cells, lattice):
        # Smoothstep-interpolated lattice values on [0, 1]^2.
        x, y = u * cells, v * cells
        i, j = min(int(x), cells - 1), min(int(y), cells - 1)
        fx, fy = x - i, y - j
        sx, sy = fx * fx * (3 - 2 * fx), fy * fy * (3 - 2 * fy)
        bottom = lattice[j][i] + sx * (lattice[j][i + 1] - lattice[j][i])
        top = lattice[j + 1][i] + sx * (lattice[j + 1][i + 1] - lattice[j + 1][i])
        return bottom + sy * (top - bottom)

    size = 10.0
    height = lambda x, y: 2.0 * sum(
        a * value_noise(x / size, y / size, c, lat) for c, a, lat in octaves)
    # 101 x 101 vertices: 100 * 100 * 2 = 20000 triangles.
    return height_field(101, 101, 0.0, size, 0.0, size, height)


def plane_with_hole():
    around, rings = 64, 16
    hole = 0.35
    points = []
    for j in range(rings + 1):
        s = j / rings
        for i in range(around):
            t = 2.0 * math.pi * i / around
            c, sn = math.cos(t), math.sin(t)
            # From the hole's circle (s = 0) to the square's boundary (s = 1);
            # 64 angles put a vertex on each corner of the square.
            k = 1.0 / max(abs(c), abs(sn))
            r = (1.0 - s) * hole + s * k
            points.append((r * c, r * sn, 0.0))
    tris = grid_triangles(around + 1, rings + 1, lambda i, j: j * around + i % around)
    # (angle, radius) runs clockwise seen from +z: flip to face +z like plane.vtp.
    return make_polydata(points, [(a, c, b) for a, b, c in tris])


MESHES = {
    "sphere": sphere,
    "plane": plane,
    "cylinder": cylinder,
    "cone": cone,
    "torus": torus,
    "saddle": saddle,
    "terrain": terrain,
    "plane_with_hole": plane_with_hole,
}


def write(poly, path):
    for c in range(poly.GetNumberOfCells()):
        if poly.GetCellType(c) != 5:  # VTK_TRIANGLE
            raise RuntimeError(f"{path}: cell {c} is not a triangle")
    writer = vtkXMLPolyDataWriter()
    writer.SetFileName(path)
    writer.SetInputData(poly)
    # Inline base64 ("binary"), not appended: Debian 12's expat (2.5.0 with the
    # reparse-deferral backport) makes VTK 9.2's reader reject appended data
    # beyond a few kilobytes (VTK issue 19258); inline data is plain XML.
    writer.SetDataModeToBinary()
    writer.SetCompressorTypeToZLib()
    if not writer.Write():
        raise RuntimeError(f"could not write {path}")
    size = os.path.getsize(path)
    if size > MAX_BYTES:
        raise RuntimeError(f"{path} is {size} bytes, more than {MAX_BYTES}")
    return size


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=os.path.join(root, "Data"), help="output directory")
    parser.add_argument("names", nargs="*", metavar="NAME",
                        help="meshes to write (default: all): " + " ".join(MESHES))
    args = parser.parse_args()
    unknown = [n for n in args.names if n not in MESHES]
    if unknown:
        parser.error("unknown mesh " + ", ".join(unknown) + "; choose from " + " ".join(MESHES))
    os.makedirs(args.out, exist_ok=True)
    for name in args.names or MESHES:
        poly = MESHES[name]()
        path = os.path.join(args.out, name + ".vtp")
        size = write(poly, path)
        print(f"{path}: {poly.GetNumberOfPoints()} points, {poly.GetNumberOfPolys()} triangles, "
              f"{size} bytes")
    return 0


if __name__ == "__main__":
    sys.exit(main())
