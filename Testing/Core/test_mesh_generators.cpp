// Sanity tests of the test mesh generators: counts, welding, orientation,
// shape, and the exact-distance helpers of the cylinder and the cone checked
// against independent hinge unfoldings.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "geodesic/triangle_mesh.h"
#include "test_meshes.h"

namespace geodesic {
namespace {

using testing::MeshArrays;
constexpr double kPi = 3.14159265358979323846;

std::array<Vec3, 3> corners(const MeshArrays& m, int f) {
  return {{m.point(static_cast<int>(m.triangles[3 * f])),
           m.point(static_cast<int>(m.triangles[3 * f + 1])),
           m.point(static_cast<int>(m.triangles[3 * f + 2]))}};
}

Vec3 faceNormal(const MeshArrays& m, int f) {
  const auto c = corners(m, f);
  const Vec3 n = cross(c[1] - c[0], c[2] - c[0]);
  return n / norm(n);
}

double area(const MeshArrays& m) {
  double sum = 0;
  for (int f = 0; f < m.numFaces(); ++f) {
    const auto c = corners(m, f);
    sum += 0.5 * norm(cross(c[1] - c[0], c[2] - c[0]));
  }
  return sum;
}

// Divergence theorem: positive for a closed surface oriented outward.
double signedVolume(const MeshArrays& m) {
  double sum = 0;
  for (int f = 0; f < m.numFaces(); ++f) {
    const auto c = corners(m, f);
    sum += dot(c[0], cross(c[1], c[2])) / 6;
  }
  return sum;
}

// Every edge in exactly two faces, once in each direction (consistent
// orientation). Checked on the arrays, independently of TriangleMesh.
void expectClosedAndOriented(const MeshArrays& m) {
  std::map<std::pair<std::int64_t, std::int64_t>, int> directed;
  for (int f = 0; f < m.numFaces(); ++f)
    for (int k = 0; k < 3; ++k) {
      ++directed[{m.triangles[3 * f + k], m.triangles[3 * f + (k + 1) % 3]}];
    }
  for (const auto& [edge, count] : directed) {
    ASSERT_EQ(count, 1) << edge.first << "-" << edge.second;
    ASSERT_EQ(directed.count({edge.second, edge.first}), 1u) << edge.first << "-" << edge.second;
  }
}

void expectBuilds(const MeshArrays& m, int boundaryEdges) {
  TriangleMesh mesh;
  const Status status = TriangleMesh::build(m.points, m.triangles, mesh);
  ASSERT_TRUE(status.ok()) << status.message;
  EXPECT_EQ(mesh.numVertices(), m.numVertices());
  EXPECT_EQ(mesh.numFaces(), m.numFaces());
  EXPECT_EQ(mesh.droppedFaces(), 0);
  EXPECT_EQ(mesh.nonManifoldEdges(), 0);
  EXPECT_EQ(mesh.boundaryEdges(), boundaryEdges);
  EXPECT_EQ(mesh.numComponents(), 1);
}

// Distance from a (on one face) to b (on a face sharing the line p0-p1),
// unfolding b's face about that line into a's plane. Valid when the straight
// unfolded segment crosses the shared edge, which the callers ensure.
double hingeDistance(const Vec3& a, const Vec3& b, const Vec3& p0, const Vec3& p1) {
  const Vec3 u = (p1 - p0) / norm(p1 - p0);
  const Vec3 ra = (a - p0) - u * dot(u, a - p0), rb = (b - p0) - u * dot(u, b - p0);
  const Vec3 unfolded = p0 + u * dot(u, b - p0) - ra * (norm(rb) / norm(ra));
  return distance(a, unfolded);
}

Vec3 lerp(const Vec3& a, const Vec3& b, double t) { return a * (1 - t) + b * t; }

TEST(TestMeshes, PlaneWithRandomInteriorVertices) {
  const int n = 12;
  const MeshArrays m = testing::planeWithRandomInteriorVertices(n, 4);
  ASSERT_EQ(m.numVertices(), (n + 1) * (n + 1));
  ASSERT_EQ(m.numFaces(), 2 * n * n);
  for (int v = 0; v < m.numVertices(); ++v) {
    const Vec3 p = m.point(v);
    EXPECT_EQ(p.z, 0.0);
    const int i = v % (n + 1), j = v / (n + 1);
    if (i == 0 || j == 0 || i == n || j == n) {  // the boundary stays a square
      EXPECT_EQ(p.x, static_cast<double>(i) / n);
      EXPECT_EQ(p.y, static_cast<double>(j) / n);
    }
  }
  const double h = 1.0 / n;
  for (int f = 0; f < m.numFaces(); ++f) {
    const auto c = corners(m, f);
    const double twiceArea = cross(c[1] - c[0], c[2] - c[0]).z;  // > 0: faces +z
    const double longest =
        std::max({distance(c[0], c[1]), distance(c[1], c[2]), distance(c[2], c[0])});
    EXPECT_GT(twiceArea / longest, 0.1 * h) << "face " << f;
  }
  EXPECT_NEAR(area(m), 1.0, 1e-13);  // no overlaps, no gaps
  expectBuilds(m, 4 * n);
  EXPECT_EQ(testing::planeWithRandomInteriorVertices(n, 4).points, m.points);
  EXPECT_NE(testing::planeWithRandomInteriorVertices(n, 5).points, m.points);
}

TEST(TestMeshes, CylinderShapeAndDistances) {
  const double r = 0.7, height = 2;
  const int nA = 24, nH = 5;
  const MeshArrays m = testing::cylinder(r, height, nA, nH);
  ASSERT_EQ(m.numVertices(), nA * (nH + 1));
  ASSERT_EQ(m.numFaces(), 2 * nA * nH);
  for (int v = 0; v < m.numVertices(); ++v) {
    EXPECT_NEAR(std::hypot(m.point(v).x, m.point(v).y), r, 1e-15);
  }
  for (int f = 0; f < m.numFaces(); ++f) {
    const auto c = corners(m, f);
    const Vec3 centre = (c[0] + c[1] + c[2]) / 3;
    EXPECT_GT(dot(faceNormal(m, f), Vec3{centre.x, centre.y, 0}), 0) << "face " << f;
  }
  const double chord = 2 * r * std::sin(kPi / nA);
  EXPECT_NEAR(area(m), nA * chord * height, 1e-12);
  expectBuilds(m, 2 * nA);

  // Vertices: half way round (both ways equal), and adjacent on a ring.
  EXPECT_NEAR(testing::cylinderDistance(r, nA, m.point(0), m.point(nA / 2)), nA / 2 * chord, 1e-14);
  EXPECT_NEAR(testing::cylinderDistance(r, nA, m.point(1), m.point(nA + 2)),
              std::hypot(chord, height / nH), 1e-14);
  // Across the seam (strips nA-1 and 0 meet on the line of vertex 0).
  const Vec3 v0 = m.point(0), vLast = m.point(nA - 1), v1 = m.point(1);
  const Vec3 a = lerp(v0, v1, 0.3) + Vec3{0, 0, 0.4}, b = lerp(vLast, v0, 0.8) + Vec3{0, 0, 1.5};
  EXPECT_NEAR(testing::cylinderDistance(r, nA, a, b), hingeDistance(a, b, v0, v0 + Vec3{0, 0, 1}),
              1e-14);
  // Same strip: the Euclidean distance.
  const Vec3 c = lerp(v0, v1, 0.9) + Vec3{0, 0, 1.9};
  EXPECT_NEAR(testing::cylinderDistance(r, nA, a, c), distance(a, c), 1e-14);
  // Fine prisms approach the smooth cylinder from below.
  const Vec3 p{r, 0, 0}, q{0, r, 1};
  const double smooth = testing::cylinderDistance(r, 0, p, q);
  EXPECT_NEAR(smooth, std::hypot(r * kPi / 2, 1), 1e-15);
  EXPECT_LT(testing::cylinderDistance(r, 2000, p, q), smooth);
  EXPECT_NEAR(testing::cylinderDistance(r, 2000, p, q), smooth, 1e-6);

  const MeshArrays closed = testing::cylinder(r, height, nA, nH, false);
  EXPECT_EQ(closed.numVertices(), m.numVertices() + 2);
  expectClosedAndOriented(closed);
  EXPECT_NEAR(signedVolume(closed), 0.5 * nA * r * r * std::sin(2 * kPi / nA) * height, 1e-12);
  expectBuilds(closed, 0);
}

TEST(TestMeshes, ConeIsAPyramidWithExactDistances) {
  const double r = 1, height = 1.5;
  const int nA = 16, nH = 4;
  const MeshArrays m = testing::cone(r, height, nA, nH);
  ASSERT_EQ(m.numVertices(), nA * nH + 1);
  ASSERT_EQ(m.numFaces(), 2 * nA * nH - nA);
  const Vec3 apex = m.point(nA * nH);
  EXPECT_EQ(apex.x, 0.0);
  EXPECT_EQ(apex.z, height);
  // Every face lies in the plane of its lateral pyramid face (apex, V_j, V_j+1).
  for (int f = 0; f < m.numFaces(); ++f) {
    const auto c = corners(m, f);
    const Vec3 centre = (c[0] + c[1] + c[2]) / 3;
    const double turns = std::atan2(centre.y, centre.x) / (2 * kPi);
    const int j = static_cast<int>(std::floor(turns * nA + nA)) % nA;
    const Vec3 n = cross(m.point(j) - apex, m.point((j + 1) % nA) - apex);
    for (const Vec3& p : c) EXPECT_NEAR(dot(n / norm(n), p - apex), 0, 1e-15) << "face " << f;
    EXPECT_GT(dot(faceNormal(m, f), n), 0) << "face " << f;  // outward
  }
  expectBuilds(m, nA);

  using testing::coneDistance;
  const Vec3 v0 = m.point(0), v1 = m.point(1), vLast = m.point(nA - 1);
  // Along a generator, and along a base edge.
  const Vec3 up2 = m.point(2 * nA + 1);  // two rings above v1
  EXPECT_NEAR(coneDistance(r, height, nA, v1, up2), distance(v1, up2), 1e-15);
  EXPECT_NEAR(coneDistance(r, height, nA, v0, v1), distance(v0, v1), 1e-15);
  // Same face, and across the generator of vertex 0 (the seam).
  const Vec3 a = lerp(lerp(v0, v1, 0.25), apex, 0.3), b = lerp(lerp(v0, v1, 0.8), apex, 0.7);
  EXPECT_NEAR(coneDistance(r, height, nA, a, b), distance(a, b), 1e-15);
  const Vec3 c = lerp(lerp(vLast, v0, 0.7), apex, 0.5);
  EXPECT_NEAR(coneDistance(r, height, nA, a, c), hingeDistance(a, c, apex, v0), 1e-15);
  EXPECT_NEAR(coneDistance(r, height, nA, a, apex), distance(a, apex), 1e-15);
  // Fine pyramids approach the smooth cone (sector angle 2 pi r / slant).
  const Vec3 p{r, 0, 0}, q = lerp(Vec3{-r, 0, 0}, apex, 0.5);
  const double slant = std::hypot(r, height), angle = kPi * r / slant;
  const double smooth = coneDistance(r, height, 0, p, q);
  EXPECT_NEAR(smooth, std::sqrt(slant * slant * 1.25 - slant * slant * std::cos(angle)), 1e-14);
  EXPECT_NEAR(coneDistance(r, height, 4000, p, q), smooth, 1e-6);
}

TEST(TestMeshes, UnitCubeIsClosedWeldedAndOutward) {
  const int n = 4;
  const MeshArrays m = testing::unitCube(n);
  ASSERT_EQ(m.numVertices(), 6 * n * n + 2);
  ASSERT_EQ(m.numFaces(), 12 * n * n);
  for (int v = 0; v < m.numVertices(); ++v) {
    const Vec3 p = m.point(v);
    int onSide = 0;
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(p[k], 0.0);
      EXPECT_LE(p[k], 1.0);
      onSide += p[k] == 0 || p[k] == 1;
    }
    EXPECT_GE(onSide, 1);
  }
  expectClosedAndOriented(m);
  EXPECT_NEAR(area(m), 6, 1e-13);
  EXPECT_NEAR(signedVolume(m), 1, 1e-14);
  expectBuilds(m, 0);
}

TEST(TestMeshes, IcosphereOnTheUnitSphere) {
  double previousError = 1e9;
  for (int s = 0; s <= 4; ++s) {
    const MeshArrays m = testing::icosphere(s);
    const int p = 1 << (2 * s);
    ASSERT_EQ(m.numVertices(), 10 * p + 2);
    ASSERT_EQ(m.numFaces(), 20 * p);
    for (int v = 0; v < m.numVertices(); ++v) ASSERT_NEAR(norm(m.point(v)), 1, 1e-15);
    expectClosedAndOriented(m);
    const double error = 4 * kPi / 3 - signedVolume(m);  // inscribed: from below
    EXPECT_GT(error, 0);
    EXPECT_LT(error, previousError / 3);  // O(h^2): the ratio tends to 4
    previousError = error;
  }
  expectBuilds(testing::icosphere(3), 0);
}

TEST(TestMeshes, SaddleHasASaddleVertex) {
  const MeshArrays m = testing::saddle(7);  // rounded up to 8
  ASSERT_EQ(m.numVertices(), 81);
  ASSERT_EQ(m.numFaces(), 128);
  const int centre = testing::saddleCentre(7);
  EXPECT_EQ(norm(m.point(centre)), 0.0);
  double angle = 0;
  for (int f = 0; f < m.numFaces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      if (m.triangles[3 * f + k] != centre) continue;
      const auto c = corners(m, f);
      const Vec3 e1 = c[(k + 1) % 3] - c[k], e2 = c[(k + 2) % 3] - c[k];
      angle += std::atan2(norm(cross(e1, e2)), dot(e1, e2));
    }
  }
  EXPECT_GT(angle, 2 * kPi + 0.01);  // negative discrete curvature
  for (int v = 0; v < m.numVertices(); ++v) {
    const Vec3 p = m.point(v);
    EXPECT_NEAR(p.z, p.x * p.x - p.y * p.y, 1e-15);
  }
  expectBuilds(m, 32);
}

TEST(TestMeshes, PerturbedMovesWithinAmount) {
  const MeshArrays base = testing::unitCube(2);
  const MeshArrays m = testing::perturbed(base, 0.01, 3);
  EXPECT_EQ(m.triangles, base.triangles);
  double largest = 0;
  for (std::size_t i = 0; i < m.points.size(); ++i) {
    largest = std::max(largest, std::fabs(m.points[i] - base.points[i]));
  }
  EXPECT_LE(largest, 0.01);
  EXPECT_GT(largest, 0.005);
  EXPECT_EQ(testing::perturbed(base, 0.01, 3).points, m.points);
  EXPECT_NE(testing::perturbed(base, 0.01, 4).points, m.points);
}

}  // namespace
}  // namespace geodesic
