"""Writes the long-path benchmark mesh of issue 13: a bumpy grid terrain
z = 0.3 sin(1.7x) cos(1.3y) + 0.2 sin(0.9x + 2.1y) on [0, 10]^2 with N x N
vertices and two triangles per grid cell, as OBJ, and its one vertex pair,
corner to corner (vertex 0 to vertex N*N - 1), as a pairs CSV.

The geodesic between the corners crosses about 2.5 N edges, so the path gets
longer as the mesh gets finer: N = 200, 400, 800 give 80k, 320k and 1.28M
triangles. Standard library only.

    python make_terrain_grid.py N OUT.obj PAIRS.csv
"""

import math
import sys


def main():
    if len(sys.argv) != 4:
        raise SystemExit(__doc__)
    n = int(sys.argv[1])
    if n < 2:
        raise SystemExit("N must be at least 2")
    with open(sys.argv[2], "w") as f:
        f.write("# terrain grid %d x %d (Tools/benchmark/make_terrain_grid.py)\n" % (n, n))
        for j in range(n):
            y = 10.0 * j / (n - 1)
            for i in range(n):
                x = 10.0 * i / (n - 1)
                z = 0.3 * math.sin(1.7 * x) * math.cos(1.3 * y) + 0.2 * math.sin(0.9 * x + 2.1 * y)
                f.write("v %.17g %.17g %.17g\n" % (x, y, z))
        for j in range(n - 1):
            for i in range(n - 1):
                a = j * n + i + 1  # OBJ ids are 1-based
                b, c = a + 1, a + n
                f.write("f %d %d %d\nf %d %d %d\n" % (a, b, c + 1, a, c + 1, c))
    with open(sys.argv[3], "w") as f:
        f.write("source,target\n0,%d\n" % (n * n - 1))


if __name__ == "__main__":
    main()
