// Tests of the closest-point queries: the point-triangle routine against dense
// sampling and the convexity optimality condition, and the AABB-tree locator
// against a brute-force scan of every face.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "geodesic/closest_point.h"
#include "geodesic/triangle_mesh.h"
#include "test_meshes.h"

namespace geodesic {
namespace {

using testing::MeshArrays;
using testing::Random;

Vec3 pointOf(const std::array<double, 3>& w, const Vec3& a, const Vec3& b, const Vec3& c) {
  return a * w[0] + b * w[1] + c * w[2];
}

Vec3 randomPoint(Random& rng, double lo, double hi) {
  return {rng.uniform(lo, hi), rng.uniform(lo, hi), rng.uniform(lo, hi)};
}

// Distance from p to the closest of the points a + (i b + j c - (i + j) a) / n.
double sampledDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c, int n) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= n; ++i)
    for (int j = 0; i + j <= n; ++j) {
      const double u = static_cast<double>(i) / n, v = static_cast<double>(j) / n;
      best = std::min(best, distance(p, a * (1 - u - v) + b * u + c * v));
    }
  return best;
}

// Checks weights and closeness: q is the closest point of the (convex)
// triangle iff (p - q) . (v - q) <= 0 for its three vertices v.
void expectClosest(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                   const std::array<double, 3>& w) {
  double sum = 0;
  for (double x : w) {
    ASSERT_TRUE(std::isfinite(x));
    EXPECT_GE(x, 0.0);
    EXPECT_LE(x, 1.0);
    sum += x;
  }
  EXPECT_NEAR(sum, 1.0, 1e-14);
  const Vec3 q = pointOf(w, a, b, c);
  const double scale = std::max({norm2(b - a), norm2(c - a), norm2(p - a)});
  for (const Vec3& v : {a, b, c}) EXPECT_LE(dot(p - q, v - q), 1e-12 * scale);
}

TEST(ClosestPointOnTriangle, KnownRegions) {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};
  auto w = closestPointOnTriangle({0.25, 0.25, 5}, a, b, c);  // face
  EXPECT_NEAR(w[0], 0.5, 1e-15);
  EXPECT_NEAR(w[1], 0.25, 1e-15);
  EXPECT_NEAR(w[2], 0.25, 1e-15);
  w = closestPointOnTriangle({-1, -2, 0.5}, a, b, c);  // vertex a
  EXPECT_EQ(w, (std::array<double, 3>{{1, 0, 0}}));
  w = closestPointOnTriangle({3, -1, 0}, a, b, c);  // vertex b
  EXPECT_EQ(w, (std::array<double, 3>{{0, 1, 0}}));
  w = closestPointOnTriangle({1, 1, -1}, a, b, c);  // edge bc midpoint
  EXPECT_NEAR(w[1], 0.5, 1e-15);
  EXPECT_NEAR(w[2], 0.5, 1e-15);
  w = closestPointOnTriangle({0.3, -4, 2}, a, b, c);  // edge ab
  EXPECT_NEAR(w[0], 0.7, 1e-15);
  EXPECT_NEAR(w[1], 0.3, 1e-15);
}

TEST(ClosestPointOnTriangle, MatchesDenseSampling) {
  Random rng(7);
  const int kSamples = 300;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 a = randomPoint(rng, -1, 1), b = randomPoint(rng, -1, 1);
    Vec3 c = randomPoint(rng, -1, 1);
    const Vec3 side = cross(b - a, c - a);
    const Vec3 up = side / norm(side);
    const Vec3 off = cross(up, b - a);  // in-plane, perpendicular to ab
    // Generic, obtuse at c, and slivers (where plain region tests break down).
    const double along = rng.uniform(-0.5, 1.5);
    if (trial % 4 == 1) c = a + (b - a) * rng.uniform(0.3, 0.7) + off * 0.05;
    if (trial % 4 == 2) c = a + (b - a) * along + off * 1e-9;
    if (trial % 4 == 3) c = a + (b - a) * along + off * 1e-14;
    const double longest = std::max({distance(a, b), distance(b, c), distance(c, a)});
    for (int q = 0; q < 4; ++q) {
      const Vec3 p = (a + b + c) / 3 + randomPoint(rng, -1.5, 1.5) + up * rng.uniform(-1, 1);
      const auto w = closestPointOnTriangle(p, a, b, c);
      expectClosest(p, a, b, c, w);
      const double d = distance(p, pointOf(w, a, b, c));
      const double sampled = sampledDistance(p, a, b, c, kSamples);
      // Every point of the triangle is within longest / kSamples of a sample.
      EXPECT_LE(d, sampled + 1e-12);
      EXPECT_GE(d, sampled - longest / kSamples);
    }
  }
}

TEST(ClosestPointOnTriangle, SliversSatisfyOptimality) {
  // Heights down to 1e-16 of the edge: plain region tests pick a wrong region
  // for about 1% of these queries.
  Random rng(9);
  for (int trial = 0; trial < 30000; ++trial) {
    const Vec3 a = randomPoint(rng, -1, 1), b = randomPoint(rng, -1, 1);
    const Vec3 off = cross(randomPoint(rng, -1, 1), b - a);
    const double height = std::pow(10.0, -12 - 2 * (trial % 3));
    const Vec3 c = a + (b - a) * rng.uniform(-0.5, 1.5) + off * height;
    const Vec3 p = randomPoint(rng, -2, 2);
    expectClosest(p, a, b, c, closestPointOnTriangle(p, a, b, c));
  }
}

TEST(ClosestPointOnTriangle, ScaleInvariant) {
  // Squared areas of such triangles underflow or overflow in double.
  Random rng(13);
  for (int trial = 0; trial < 3000; ++trial) {
    const Vec3 a = randomPoint(rng, -1, 1), b = randomPoint(rng, -1, 1);
    const Vec3 c = randomPoint(rng, -1, 1);
    const Vec3 p = randomPoint(rng, -2, 2);
    const auto w = closestPointOnTriangle(p, a, b, c);
    for (double s : {1e-150, 1e150}) {
      const auto ws = closestPointOnTriangle(p * s, a * s, b * s, c * s);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(ws[k], w[k], 1e-9) << "scale " << s;
    }
  }
}

TEST(ClosestPointOnTriangle, DegenerateTrianglesGiveFiniteAnswers) {
  const Vec3 a{0, 0, 0}, b{2, 0, 0};
  const Vec3 p{1.5, 1, 0.5};
  // Collinear: the closest point is on the segment [a, b], at x = 1.5.
  auto w = closestPointOnTriangle(p, a, b, {1, 0, 0});
  expectClosest(p, a, b, {1, 0, 0}, w);
  EXPECT_NEAR(pointOf(w, a, b, {1, 0, 0}).x, 1.5, 1e-15);
  // Two coincident corners, in each position.
  for (int k = 0; k < 3; ++k) {
    std::array<Vec3, 3> t{{a, b, b}};
    std::rotate(t.begin(), t.begin() + k, t.end());
    w = closestPointOnTriangle(p, t[0], t[1], t[2]);
    expectClosest(p, t[0], t[1], t[2], w);
    EXPECT_NEAR(distance(p, pointOf(w, t[0], t[1], t[2])), std::sqrt(1.25), 1e-15);
  }
  // A single point.
  w = closestPointOnTriangle(p, b, b, b);
  EXPECT_NEAR(distance(p, pointOf(w, b, b, b)), distance(p, b), 1e-15);
}

// Closest distance over every face, the reference for the tree.
double bruteForce(const TriangleMesh& mesh, const Vec3& x) {
  double best = std::numeric_limits<double>::infinity();
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const auto& v = mesh.faceVertices(f);
    const Vec3 &a = mesh.position(v[0]), &b = mesh.position(v[1]), &c = mesh.position(v[2]);
    best = std::min(best, distance(x, pointOf(closestPointOnTriangle(x, a, b, c), a, b, c)));
  }
  return best;
}

// `tol`: on distances against brute force; `surfaceTol`: for queries sampled
// on the surface (their coordinates are rounded too). Absolute, mesh units.
void expectLocatorMatchesBruteForce(const MeshArrays& arrays, double lo, double hi,
                                    double tol = 1e-12, double surfaceTol = 1e-15) {
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(arrays.points, arrays.triangles, mesh).ok());
  ClosestPointLocator locator(mesh);
  Random rng(11);
  for (int q = 0; q < 2000; ++q) {
    Vec3 x = randomPoint(rng, lo, hi);
    if (q % 4 == 0) {  // a point on the surface: distance 0
      const auto& v = mesh.faceVertices(q % mesh.numFaces());
      const double s = rng.uniform(), t = rng.uniform() * (1 - s);
      x = mesh.position(v[0]) * (1 - s - t) + mesh.position(v[1]) * s + mesh.position(v[2]) * t;
    }
    SurfacePoint p;
    double d = -1;
    ASSERT_TRUE(locator.closestPoint(x, p, &d));
    ASSERT_EQ(p.kind, SurfacePoint::Kind::Face);
    ASSERT_GE(p.id, 0);
    ASSERT_LT(p.id, mesh.numFaces());
    const auto& v = mesh.faceVertices(p.id);
    const Vec3 onFace = pointOf(p.coords, mesh.position(v[0]), mesh.position(v[1]),
                                mesh.position(v[2]));
    EXPECT_NEAR(distance(x, onFace), d, surfaceTol);
    EXPECT_NEAR(d, bruteForce(mesh, x), tol) << "query " << q;
    if (q % 4 == 0) {
      EXPECT_LT(d, surfaceTol);
    }
  }
}

TEST(ClosestPointLocator, MatchesBruteForceOnIcosphere) {
  expectLocatorMatchesBruteForce(testing::icosphere(3), -1.5, 1.5);
}

TEST(ClosestPointLocator, MatchesBruteForceOnPerturbedPlane) {
  const MeshArrays plane =
      testing::perturbed(testing::planeWithRandomInteriorVertices(30, 3), 0.01, 5);
  expectLocatorMatchesBruteForce(plane, -0.3, 1.3);
}

MeshArrays scaled(MeshArrays m, double s, double offset) {
  for (double& x : m.points) x = x * s + offset;
  return m;
}

TEST(ClosestPointLocator, MatchesBruteForceAtExtremeScales) {
  // At the ends of the scales TriangleMesh::build takes (kSmallestExtent,
  // kLargestCoordinate), where squared distances in single precision would
  // underflow or overflow (boxes are normalized to the mesh).
  const MeshArrays sphere = testing::icosphere(2);
  expectLocatorMatchesBruteForce(scaled(sphere, 1e-29, 0), -1.5e-29, 1.5e-29, 1e-41, 1e-44);
  expectLocatorMatchesBruteForce(scaled(sphere, 1e29, 0), -1.5e29, 1.5e29, 1e17, 1e14);
  // Millimetre features a thousand kilometres from the origin, where a
  // coordinate's rounding is 1.2e-10.
  const double off = 1e6;
  expectLocatorMatchesBruteForce(scaled(sphere, 1e-3, off), off - 2e-3, off + 2e-3, 1e-12, 1e-9);
}

TEST(ClosestPointLocator, FarQuery) {
  const MeshArrays sphere = testing::icosphere(3);
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(sphere.points, sphere.triangles, mesh).ok());
  ClosestPointLocator locator(mesh);
  for (const Vec3& x : {Vec3{1e6, 2e5, -3e5}, Vec3{0, 0, -1e9}, Vec3{-3, 4, 12}}) {
    SurfacePoint p;
    double d = 0;
    ASSERT_TRUE(locator.closestPoint(x, p, &d));
    EXPECT_NEAR(d, bruteForce(mesh, x), 1e-12 * norm(x));
    // The mesh lies between the unit sphere and its inscribed polyhedron.
    EXPECT_GE(d, norm(x) - 1 - 1e-12 * norm(x));
    EXPECT_LE(d, norm(x) - 0.99);
  }
}

TEST(ClosestPointLocator, RefusesNonFiniteQueryAndEmptyMesh) {
  const MeshArrays sphere = testing::icosphere(1);
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(sphere.points, sphere.triangles, mesh).ok());
  ClosestPointLocator locator(mesh);
  SurfacePoint p;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(locator.closestPoint({nan, 0, 0}, p));
  EXPECT_FALSE(locator.closestPoint({0, inf, 0}, p));
  EXPECT_FALSE(locator.closestPoint({0, 0, -inf}, p));
  EXPECT_TRUE(locator.closestPoint({0, 0, 0}, p));

  TriangleMesh empty;
  ClosestPointLocator emptyLocator(empty);
  EXPECT_FALSE(emptyLocator.closestPoint({0, 0, 0}, p));
}

}  // namespace
}  // namespace geodesic
