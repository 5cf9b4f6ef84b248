#include "degenerate_meshes.h"

#include <cmath>
#include <limits>

namespace geodesic {
namespace testing {
namespace {

constexpr double kUlp = std::numeric_limits<double>::epsilon();

// x moved by up to `ulps` units in the last place of `unit`.
double nudge(double x, double unit, double ulps, Random& random) {
  return x + random.uniform(-ulps, ulps) * kUlp * unit;
}

}  // namespace

MeshArrays uvSphereWithCopiedPoles(int nLon, int nLat, double ulps, bool seamColumn,
                                   unsigned seed) {
  Random random(seed);
  MeshArrays m;
  const int columns = seamColumn ? nLon + 1 : nLon;
  for (int i = 0; i <= nLat; ++i) {
    const double theta = M_PI * i / nLat;
    for (int j = 0; j < columns; ++j) {
      const double phi = 2 * M_PI * j / nLon;
      double x = std::sin(theta) * std::cos(phi), y = std::sin(theta) * std::sin(phi),
             z = std::cos(theta);
      if (i == 0 || i == nLat) {
        x = nudge(x, 1, ulps, random);
        y = nudge(y, 1, ulps, random);
        z = nudge(z, 1, ulps, random);
      }
      addPoint(m, x, y, z);
    }
  }
  auto id = [&](int i, int j) { return static_cast<std::int64_t>(i * columns + (j % columns)); };
  for (int i = 0; i < nLat; ++i) {
    for (int j = 0; j < nLon; ++j) {
      const int next = seamColumn ? j + 1 : (j + 1) % nLon;
      // Both triangles of every quad, the pole rows' included: one of them
      // joins two copies of the pole.
      addTriangle(m, id(i, j), id(i + 1, j), id(i + 1, next));
      addTriangle(m, id(i, j), id(i + 1, next), id(i, next));
    }
  }
  return m;
}

MeshArrays cappedCylinderWithSplitFans(int nAround, int nHeight, double ulps, unsigned seed) {
  Random random(seed);
  MeshArrays m;
  for (int i = 0; i <= nHeight; ++i) {
    for (int j = 0; j < nAround; ++j) {
      const double phi = 2 * M_PI * j / nAround;
      addPoint(m, std::cos(phi), std::sin(phi), 2.0 * i / nHeight);
    }
  }
  auto ring = [&](int i, int j) { return static_cast<std::int64_t>(i * nAround + (j % nAround)); };
  for (int i = 0; i < nHeight; ++i) {
    for (int j = 0; j < nAround; ++j) {
      addTriangle(m, ring(i, j), ring(i, j + 1), ring(i + 1, j + 1));
      addTriangle(m, ring(i, j), ring(i + 1, j + 1), ring(i + 1, j));
    }
  }
  for (int cap = 0; cap < 2; ++cap) {
    const int i = cap == 0 ? 0 : nHeight;
    for (int j = 0; j < nAround; ++j) {
      const std::int64_t centre = m.numVertices();
      addPoint(m, nudge(0, 1, ulps, random), nudge(0, 1, ulps, random),
               nudge(2.0 * i / nHeight, 1, ulps, random));
      addTriangle(m, centre, ring(i, j + 1), ring(i, j));
    }
  }
  return m;
}

MeshArrays planeWithDefects(int n, int defects, unsigned seed) {
  Random random(seed);
  MeshArrays m;
  for (int y = 0; y <= n; ++y) {
    for (int x = 0; x <= n; ++x) addPoint(m, double(x) / n, double(y) / n, 0);
  }
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const std::int64_t v = y * (n + 1) + x;
      addGridCell(m, v, v + 1, v + n + 1, v + n + 2, random.uniform() < 0.5);
    }
  }
  auto corner = [&](int f, int k) -> std::int64_t& { return m.triangles[3 * f + k]; };
  const int gridFaces = m.numFaces();
  for (int d = 0; d < defects; ++d) {
    const int f = static_cast<int>(random.uniform() * gridFaces);
    const int k = static_cast<int>(random.uniform() * 3);
    const std::int64_t a = corner(f, k), b = corner(f, (k + 1) % 3), c = corner(f, (k + 2) % 3);
    if (a == b || b == c || c == a) continue;  // a face an earlier defect collapsed
    const Vec3 pa = m.point(a), pb = m.point(b);
    switch (static_cast<int>(random.uniform() * 5)) {
      case 0: {  // a T-junction filled by a flat triangle
        const std::int64_t mid = m.numVertices();
        const Vec3 p = pa * 0.5 + pb * 0.5;
        addPoint(m, p.x, p.y, p.z);
        corner(f, (k + 1) % 3) = mid;        // (a, mid, c)
        addTriangle(m, mid, b, c);          // (mid, b, c)
        addTriangle(m, a, b, mid);          // flat, over the edge ab
        break;
      }
      case 1:    // a cap: c moved onto the edge ab, to 1e-14
      case 2: {  // a sliver: to 1e-9
        const double t = random.uniform(0.2, 0.8);
        const Vec3 foot = pa + (pb - pa) * t, pc = m.point(c);
        const double off = random.uniform() < 0.5 ? 1e-14 : 1e-9;
        const Vec3 q = foot + (pc - foot) * off;
        // Only interior points move (the boundary stays the square's).
        if (pc.x > 0 && pc.x < 1 && pc.y > 0 && pc.y < 1) {
          m.points[3 * c] = q.x;
          m.points[3 * c + 1] = q.y;
        }
        break;
      }
      case 3: {  // a zero-length edge: a copied, and the copy joined by a triangle
        const std::int64_t copy = m.numVertices();
        addPoint(m, pa.x, pa.y, pa.z);
        corner(f, k) = copy;
        addTriangle(m, a, copy, b);
        break;
      }
      default:  // the face listed twice
        addTriangle(m, a, c, b);
        break;
    }
  }
  return m;
}

void transform(MeshArrays& m, double scale, double offset) {
  for (double& x : m.points) x = offset + scale * x;
}

}  // namespace testing
}  // namespace geodesic
