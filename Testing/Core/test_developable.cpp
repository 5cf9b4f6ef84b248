// Surfaces with known geodesic distances: the relaxed path must match them.
#include <gtest/gtest.h>

#include <cmath>

#include "geodesic/geodesic_solver.h"
#include "test_meshes.h"

namespace geodesic {
namespace {

using testing::MeshArrays;
using testing::Random;
using testing::randomFacePoint;
using Built = testing::BuiltMesh;



TEST(Developable, PlaneWithRandomInteriorVerticesGivesEuclideanDistance) {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    Built b(testing::planeWithRandomInteriorVertices(24, seed));
    GeodesicSolver solver(b.mesh);
    Random random(seed * 7919);
    for (int trial = 0; trial < 20; ++trial) {
      const SurfacePoint p = randomFacePoint(b.mesh, random);
      const SurfacePoint q = trial % 2 ? SurfacePoint::atVertex(int(random.uniform() * 600) + 25)
                                       : randomFacePoint(b.mesh, random);
      const GeodesicResult r = solver.computePath({p, q});
      ASSERT_TRUE(r.status.ok()) << r.status.message;
      const double exact = distance(positionOf(b.mesh, p), positionOf(b.mesh, q));
      EXPECT_NEAR(r.length / exact, 1.0, 1e-9) << "seed " << seed << " trial " << trial;
      EXPECT_TRUE(r.locallyShortest);
      EXPECT_LE(r.length, r.initialLength + 1e-15);
    }
  }
}

// Angle between the axial half-planes through a and c (surfaces of revolution about z).
double aroundAngle(const Vec3& a, const Vec3& c) {
  return std::fabs(std::remainder(std::atan2(a.y, a.x) - std::atan2(c.y, c.x), 2 * M_PI));
}

// Relaxes `count` random face-point pairs accepted by `usable` and compares
// each length with `exact`.
template <class Usable, class Exact>
void expectExactOnRandomPairs(const TriangleMesh& mesh, unsigned seed, int count, Usable usable,
                              Exact exact) {
  GeodesicSolver solver(mesh);
  Random random(seed);
  for (int tested = 0; tested < count;) {
    const SurfacePoint p = randomFacePoint(mesh, random);
    const SurfacePoint q = randomFacePoint(mesh, random);
    const Vec3 a = positionOf(mesh, p), c = positionOf(mesh, q);
    if (!usable(a, c)) continue;
    ++tested;
    const GeodesicResult r = solver.computePath({p, q});
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_NEAR(r.length / exact(a, c), 1.0, 1e-9) << "trial " << tested;
    EXPECT_TRUE(r.locallyShortest);
  }
}

TEST(Developable, CylinderGivesTheUnrolledStraightLine) {
  const double radius = 1.0, height = 3.0;
  const int nAround = 40;
  Built b(testing::cylinder(radius, height, nAround, 24, true));
  // Far from antipodal, so that the shorter way around is unambiguous.
  expectExactOnRandomPairs(
      b.mesh, 11, 40, [](const Vec3& a, const Vec3& c) { return aroundAngle(a, c) <= 0.75 * M_PI; },
      [&](const Vec3& a, const Vec3& c) { return testing::cylinderDistance(radius, nAround, a, c); });
}

TEST(Developable, ConeGivesTheUnrolledStraightLine) {
  const double radius = 1.0, height = 1.5;
  const int nAround = 36;
  Built b(testing::cone(radius, height, nAround, 12));
  // One way round the apex, away from it.
  expectExactOnRandomPairs(
      b.mesh, 5, 30,
      [](const Vec3& a, const Vec3& c) {
        return aroundAngle(a, c) <= 0.5 * M_PI && a.z <= 1.2 && c.z <= 1.2;
      },
      [&](const Vec3& a, const Vec3& c) {
        return testing::coneDistance(radius, height, nAround, a, c);
      });
}

TEST(Developable, UnitCubeAcrossAnEdgeUnfolds) {
  Built b(testing::unitCube(4));
  GeodesicSolver solver(b.mesh);
  struct Case {
    Vec3 a, c;
    double exact;
  };
  // Top face (z = 1) to front face (y = 0): unfold the front face up about
  // the edge y = 0, z = 1; to the right face (x = 1) likewise.
  const Case cases[] = {
      {{0.5, 0.3, 1}, {0.4, 0, 0.6}, std::sqrt(0.01 + 0.7 * 0.7)},
      {{0.2, 0.25, 1}, {0.6, 0, 0.3}, std::sqrt(0.16 + 0.95 * 0.95)},
      {{0.7, 0.6, 1}, {1, 0.45, 0.55}, std::sqrt(0.75 * 0.75 + 0.15 * 0.15)},
  };
  for (const Case& c : cases) {
    SurfacePoint p, q;
    ASSERT_TRUE(solver.projectToSurface(c.a, p).ok());
    ASSERT_TRUE(solver.projectToSurface(c.c, q).ok());
    const GeodesicResult r = solver.computePath({p, q});
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_NEAR(r.length, c.exact, 1e-9 * c.exact);
    EXPECT_TRUE(r.locallyShortest);
  }
}

TEST(Curved, SphereErrorShrinksWithRefinement) {
  double previousError = 1;
  for (int level = 1; level <= 5; ++level) {
    Built b(testing::icosphere(level));
    GeodesicSolver solver(b.mesh);
    const Vec3 dirA = Vec3(1, 0.2, 0.1) / norm(Vec3(1, 0.2, 0.1));
    const Vec3 dirB = Vec3(-0.1, 1, 0.3) / norm(Vec3(-0.1, 1, 0.3));
    SurfacePoint p, q;
    ASSERT_TRUE(solver.projectToSurface(dirA, p).ok());
    ASSERT_TRUE(solver.projectToSurface(dirB, q).ok());
    const GeodesicResult r = solver.computePath({p, q});
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_TRUE(r.locallyShortest);
    const Vec3 a = positionOf(b.mesh, p), c = positionOf(b.mesh, q);
    const double greatCircle = std::acos(dot(a, c) / (norm(a) * norm(c)));
    const double error = std::fabs(r.length / greatCircle - 1);
    std::printf("icosphere(%d): %d faces, relative error %.3e\n", level, b.mesh.numFaces(), error);
    EXPECT_LT(error, previousError) << "level " << level;
    previousError = error;
  }
  EXPECT_LT(previousError, 2e-3);
}

}  // namespace
}  // namespace geodesic
