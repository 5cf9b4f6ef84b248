// Test mesh generators (see test_meshes.h).
#include "test_meshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_map>

namespace geodesic {
namespace testing {

void addPoint(MeshArrays& m, double x, double y, double z) {
  m.points.insert(m.points.end(), {x, y, z});
}

void addTriangle(MeshArrays& m, std::int64_t a, std::int64_t b, std::int64_t c) {
  m.triangles.insert(m.triangles.end(), {a, b, c});
}

void addGridCell(MeshArrays& m, std::int64_t v00, std::int64_t v10, std::int64_t v01,
                 std::int64_t v11, bool alongV00V11) {
  if (alongV00V11) {
    addTriangle(m, v00, v10, v11);
    addTriangle(m, v00, v11, v01);
  } else {
    addTriangle(m, v00, v10, v01);
    addTriangle(m, v10, v11, v01);
  }
}

namespace {

constexpr double kPi = 3.14159265358979323846;

// Angle of (x, y) in [0, 2 pi).
double azimuth(const Vec3& p) {
  const double t = std::atan2(p.y, p.x);
  return t < 0 ? t + 2 * kPi : t;
}

// Lateral strip j of a regular nAround-gon ring containing azimuth theta.
int ringSegment(double theta, int nAround) {
  const int j = static_cast<int>(std::floor(theta / (2 * kPi / nAround)));
  return std::clamp(j, 0, nAround - 1);
}

Vec3 ringVertex(double radius, int nAround, int j, double z) {
  const double t = 2 * kPi * j / nAround;
  return {radius * std::cos(t), radius * std::sin(t), z};
}

}  // namespace

Random::Random(unsigned seed) : state_(0x9E3779B97F4A7C15ULL ^ seed) {}

double Random::uniform() {
  // splitmix64: tiny, well mixed, and the same everywhere.
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
}

MeshArrays planeWithRandomInteriorVertices(int n, unsigned seed) {
  MeshArrays m;
  Random rng(seed);
  const double h = 1.0 / n;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      double x = static_cast<double>(i) / n, y = static_cast<double>(j) / n;
      if (i > 0 && i < n && j > 0 && j < n) {
        // 0.2 cell: the worst case leaves every triangle a height of 0.14 cell.
        x += rng.uniform(-0.2, 0.2) * h;
        y += rng.uniform(-0.2, 0.2) * h;
      }
      addPoint(m, x, y, 0);
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const std::int64_t v00 = j * (n + 1) + i, v10 = v00 + 1, v01 = v00 + n + 1, v11 = v01 + 1;
      addGridCell(m, v00, v10, v01, v11, rng.uniform() < 0.5);
    }
  }
  return m;
}

MeshArrays planeStrip(int nx, int ny, unsigned seed) {
  MeshArrays m;
  Random rng(seed);
  const double h = 1.0 / ny;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const bool interior = i > 0 && i < nx && j > 0 && j < ny;
      // Separate statements: the order of evaluating arguments is unspecified.
      const double x = (i + (interior ? rng.uniform(-0.2, 0.2) : 0)) * h;
      const double y = (j + (interior ? rng.uniform(-0.2, 0.2) : 0)) * h;
      addPoint(m, x, y, 0);
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const std::int64_t v00 = j * (nx + 1) + i, v10 = v00 + 1, v01 = v00 + nx + 1, v11 = v01 + 1;
      addGridCell(m, v00, v10, v01, v11, rng.uniform() < 0.5);
    }
  }
  return m;
}

MeshArrays cylinder(double radius, double height, int nAround, int nHeight, bool open) {
  MeshArrays m;
  for (int i = 0; i <= nHeight; ++i) {
    for (int j = 0; j < nAround; ++j) {
      const Vec3 p = ringVertex(radius, nAround, j, height * i / nHeight);
      addPoint(m, p.x, p.y, p.z);
    }
  }
  auto id = [nAround](int i, int j) -> std::int64_t { return i * nAround + j % nAround; };
  for (int i = 0; i < nHeight; ++i) {
    for (int j = 0; j < nAround; ++j) {
      // Counter-clockwise around z then upward: the normal points outward.
      addTriangle(m, id(i, j), id(i, j + 1), id(i + 1, j + 1));
      addTriangle(m, id(i, j), id(i + 1, j + 1), id(i + 1, j));
    }
  }
  if (!open) {
    const std::int64_t bottom = m.numVertices(), top = bottom + 1;
    addPoint(m, 0, 0, 0);
    addPoint(m, 0, 0, height);
    for (int j = 0; j < nAround; ++j) {
      addTriangle(m, bottom, id(0, j + 1), id(0, j));
      addTriangle(m, top, id(nHeight, j), id(nHeight, j + 1));
    }
  }
  return m;
}

double cylinderDistance(double radius, int nAround, const Vec3& a, const Vec3& b) {
  auto arc = [&](const Vec3& p) {
    const double theta = azimuth(p);
    if (nAround <= 0) return radius * theta;
    // Position along the inscribed polygon: strip j plus the fraction of its
    // chord, measured by projection onto the chord.
    const int j = ringSegment(theta, nAround);
    const Vec3 v0 = ringVertex(radius, nAround, j, 0), v1 = ringVertex(radius, nAround, j + 1, 0);
    const Vec3 chord = v1 - v0, q{p.x, p.y, 0};
    const double t = std::clamp(dot(q - v0, chord) / norm2(chord), 0.0, 1.0);
    return (j + t) * norm(chord);
  };
  const double perimeter =
      nAround <= 0 ? 2 * kPi * radius : nAround * 2 * radius * std::sin(kPi / nAround);
  double ds = std::fabs(arc(a) - arc(b));
  ds = std::min(ds, perimeter - ds);
  const double dz = a.z - b.z;
  return std::sqrt(ds * ds + dz * dz);
}

MeshArrays cone(double radius, double height, int nAround, int nHeight) {
  MeshArrays m;
  for (int i = 0; i < nHeight; ++i) {
    const double s = 1.0 - static_cast<double>(i) / nHeight;
    for (int j = 0; j < nAround; ++j) {
      const Vec3 p = ringVertex(radius * s, nAround, j, height * i / nHeight);
      addPoint(m, p.x, p.y, p.z);
    }
  }
  const std::int64_t apex = m.numVertices();
  addPoint(m, 0, 0, height);
  auto id = [nAround](int i, int j) -> std::int64_t { return i * nAround + j % nAround; };
  for (int i = 0; i + 1 < nHeight; ++i) {
    for (int j = 0; j < nAround; ++j) {
      addTriangle(m, id(i, j), id(i, j + 1), id(i + 1, j + 1));
      addTriangle(m, id(i, j), id(i + 1, j + 1), id(i + 1, j));
    }
  }
  for (int j = 0; j < nAround; ++j) {
    addTriangle(m, id(nHeight - 1, j), id(nHeight - 1, j + 1), apex);
  }
  return m;
}

double coneDistance(double radius, double height, int nAround, const Vec3& a, const Vec3& b) {
  const Vec3 apex{0, 0, height};
  const double slant = std::sqrt(radius * radius + height * height);
  // Apex angle of one lateral face, and the total angle of the unrolled sector.
  const double alpha = nAround > 0 ? 2 * std::asin(radius * std::sin(kPi / nAround) / slant) : 0;
  const double total = nAround > 0 ? nAround * alpha : 2 * kPi * radius / slant;
  auto unrolledAngle = [&](const Vec3& p) {
    const double theta = azimuth(p);
    if (nAround <= 0) return theta * radius / slant;
    const int j = ringSegment(theta, nAround);
    const Vec3 u = ringVertex(radius, nAround, j, 0) - apex, w = p - apex;
    return j * alpha + std::atan2(norm(cross(u, w)), dot(u, w));
  };
  const double ra = distance(a, apex), rb = distance(b, apex);
  double dphi = std::fabs(unrolledAngle(a) - unrolledAngle(b));
  dphi = std::min(dphi, total - dphi);
  if (dphi >= kPi) return ra + rb;
  return std::sqrt(std::max(0.0, ra * ra + rb * rb - 2 * ra * rb * std::cos(dphi)));
}

MeshArrays unitCube(int n) {
  MeshArrays m;
  // Lattice points of the cube surface get one id each: that welds the faces.
  const int side = n + 1;
  std::vector<std::int64_t> lattice(static_cast<std::size_t>(side) * side * side, -1);
  auto vertex = [&](const std::array<int, 3>& c) {
    std::int64_t& id = lattice[(static_cast<std::size_t>(c[0]) * side + c[1]) * side + c[2]];
    if (id < 0) {
      id = m.numVertices();
      addPoint(m, static_cast<double>(c[0]) / n, static_cast<double>(c[1]) / n,
               static_cast<double>(c[2]) / n);
    }
    return id;
  };
  for (int d = 0; d < 3; ++d) {
    const int u = (d + 1) % 3, w = (d + 2) % 3;  // e_u x e_w = e_d
    for (int s = 0; s < 2; ++s) {
      for (int a = 0; a < n; ++a) {
        for (int b = 0; b < n; ++b) {
          std::array<std::int64_t, 4> q;
          const int du[4] = {0, 1, 1, 0}, dw[4] = {0, 0, 1, 1};
          for (int k = 0; k < 4; ++k) {
            std::array<int, 3> c;
            c[d] = s * n;
            c[u] = a + du[k];
            c[w] = b + dw[k];
            q[k] = vertex(c);
          }
          // Counter-clockwise in (u, w) faces +e_d: reversed on the s = 0 side.
          if (s == 1) {
            addTriangle(m, q[0], q[1], q[2]);
            addTriangle(m, q[0], q[2], q[3]);
          } else {
            addTriangle(m, q[0], q[2], q[1]);
            addTriangle(m, q[0], q[3], q[2]);
          }
        }
      }
    }
  }
  return m;
}

MeshArrays icosphere(int subdivisions) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  const double base[12][3] = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                              {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                              {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  MeshArrays m;
  // Five faces per row, counter-clockwise seen from outside.
  m.triangles = {0, 11, 5, 0, 5,  1, 0,  1,  7,  0,  7, 10, 0, 10, 11,  //
                 1, 5,  9, 5, 11, 4, 11, 10, 2,  10, 7, 6,  7, 1,  8,   //
                 3, 9,  4, 3, 4,  2, 3,  2,  6,  3,  6, 8,  3, 8,  9,   //
                 4, 9,  5, 2, 4,  11, 6, 2,  10, 8,  6, 7,  9, 8,  1};
  for (const auto& p : base) {
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    addPoint(m, p[0] / r, p[1] / r, p[2] / r);
  }
  for (int level = 0; level < subdivisions; ++level) {
    std::unordered_map<std::uint64_t, std::int64_t> midpoints;
    midpoints.reserve(m.triangles.size());
    auto midpoint = [&](std::int64_t a, std::int64_t b) {
      const std::uint64_t key = static_cast<std::uint64_t>(std::min(a, b)) << 32 |
                                static_cast<std::uint64_t>(std::max(a, b));
      auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      const Vec3 p = m.point(static_cast<int>(a)) + m.point(static_cast<int>(b));
      const Vec3 q = p / norm(p);
      const std::int64_t id = m.numVertices();
      addPoint(m, q.x, q.y, q.z);
      midpoints.emplace(key, id);
      return id;
    };
    std::vector<std::int64_t> next;
    next.reserve(4 * m.triangles.size());
    for (std::size_t f = 0; f < m.triangles.size(); f += 3) {
      const std::int64_t a = m.triangles[f], b = m.triangles[f + 1], c = m.triangles[f + 2];
      const std::int64_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      next.insert(next.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    m.triangles.swap(next);
  }
  return m;
}

int saddleCentre(int n) {
  n += n % 2;
  return (n / 2) * (n + 1) + n / 2;
}

MeshArrays saddle(int n) {
  n += n % 2;
  MeshArrays m;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const double x = -1 + 2.0 * i / n, y = -1 + 2.0 * j / n;
      addPoint(m, x, y, x * x - y * y);
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const std::int64_t v00 = j * (n + 1) + i, v10 = v00 + 1, v01 = v00 + n + 1, v11 = v01 + 1;
      addGridCell(m, v00, v10, v01, v11, true);
    }
  }
  return m;
}

MeshArrays perturbed(const MeshArrays& mesh, double amount, unsigned seed) {
  MeshArrays m = mesh;
  Random rng(seed);
  for (double& x : m.points) x += rng.uniform(-amount, amount);
  return m;
}

SurfacePoint randomFacePoint(const TriangleMesh& mesh, Random& random) {
  const int f = std::min(mesh.numFaces() - 1, int(random.uniform() * mesh.numFaces()));
  double u = random.uniform(0.05, 0.9), v = random.uniform(0.05, 0.9);
  if (u + v > 0.95) {
    u = 0.95 - u * 0.5;
    v = 0.95 - u - 0.02;
  }
  return SurfacePoint::inFace(f, 1 - u - v, u, v);
}

BuiltMesh::BuiltMesh(const MeshArrays& arrays) {
  const Status built = TriangleMesh::build(arrays.points, arrays.triangles, mesh);
  if (!built.ok()) ADD_FAILURE() << "the test mesh does not build: " << built.message;
}

}  // namespace testing
}  // namespace geodesic
