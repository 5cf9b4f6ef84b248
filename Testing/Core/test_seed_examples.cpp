// The worked examples of Eberly, "Geodesics on Triangle Meshes", Sections 2.3 and 3.3,
// reproduced by the fan minimizer (Sections 2-4) to 1e-9.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "geodesic/fan_minimizer.h"

namespace geodesic {
namespace {

constexpr double kTol = 1e-9;

void expectPoint(const Vec3& p, const Vec3& expected, const char* what) {
  EXPECT_NEAR(p.x, expected.x, kTol) << what;
  EXPECT_NEAR(p.y, expected.y, kTol) << what;
  EXPECT_NEAR(p.z, expected.z, kTol) << what;
}

Vec3 pathPoint(const FanProblem& fan, const FanSolution& sol, size_t i) {
  return fan.apex + (fan.spokes[i] - fan.apex) * sol.t[i];
}

// Dense scan of H(v) = -E0.Xi0 + |E0 - v E1| - (E1.Xi1) v (eq. 46) for v in (0, 50]: an
// independent estimate of the H_min of the three-triangle examples.
double scanH3(const FanProblem& f) {
  const Vec3 e0 = (f.spokes[0] - f.apex) / norm(f.spokes[0] - f.apex);
  const Vec3 e1 = (f.spokes[1] - f.apex) / norm(f.spokes[1] - f.apex);
  const double e0xi0 = dot(e0, (f.p0 - f.apex) / norm(f.p0 - f.apex));
  const double e1xi1 = dot(e1, (f.p1 - f.apex) / norm(f.p1 - f.apex));
  double best = 1 - e0xi0;  // v -> 0
  for (int k = 1; k <= 500000; ++k) {
    const double v = k * 1e-4;
    best = std::min(best, -e0xi0 + norm(e0 - e1 * v) - e1xi1 * v);
  }
  return best;
}

// Section 2 examples go through both entry points, which must agree.
void checkTwoTriangles(const FanProblem& fan, double t, double length) {
  const double edgeT = minimizeOverEdge(fan.p0, fan.p1, fan.apex, fan.spokes[0]);
  const FanSolution sol = minimizeFan(fan);
  ASSERT_EQ(sol.t.size(), 1u);
  EXPECT_NEAR(edgeT, t, kTol);
  EXPECT_NEAR(sol.t[0], t, kTol);
  EXPECT_NEAR(sol.t[0], edgeT, 1e-12);
  EXPECT_NEAR(sol.length, length, kTol);
  const Vec3 m = fan.apex + (fan.spokes[0] - fan.apex) * edgeT;
  EXPECT_NEAR(distance(fan.p0, m) + distance(m, fan.p1), length, kTol);
}

TEST(SeedExamples, Example2_1) {
  const FanProblem fan{{0, 0, 0}, {1, -1, 0}, {0, 1, 0}, {{2, 2, 0}}};
  checkTwoTriangles(fan, 1.0 / 6.0, std::sqrt(5.0));
  const FanSolution sol = minimizeFan(fan);
  expectPoint(pathPoint(fan, sol, 0), {1.0 / 3.0, 1.0 / 3.0, 0}, "M");
  EXPECT_TRUE(sol.shortened);
  // H = L'(0)/|D| = -E.Xi0 - E.Xi1 = -1/sqrt(2); L'(0) = -2 (eq. 9).
  EXPECT_NEAR(largestInitialDecrease(fan), -1 / std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(sol.initialDecrease * std::sqrt(8.0), -2.0, 1e-12);
  // The extraneous root r1 = 1/2 of eq. 6 has L = 3.
  EXPECT_NEAR(fanLength(fan, {0.5}), 3.0, 1e-14);
}

TEST(SeedExamples, Example2_2) {
  const FanProblem fan{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {{2, 2, 0}}};
  checkTwoTriangles(fan, 0.25, std::sqrt(2.0));
  const FanSolution sol = minimizeFan(fan);
  expectPoint(pathPoint(fan, sol, 0), {0.5, 0.5, 0}, "M");
  EXPECT_TRUE(sol.shortened);
  // L'(0) = -4 (eq. 10), |D| = sqrt(8).
  EXPECT_NEAR(largestInitialDecrease(fan) * std::sqrt(8.0), -4.0, 1e-12);
}

TEST(SeedExamples, Example2_3EdgePathStays) {
  const FanProblem fan{{1, 0, 0}, {0, -1, 0}, {0, 2, 0}, {{2, 0, 0}}};
  const double edgeLength = std::sqrt(2.0) + std::sqrt(5.0);
  checkTwoTriangles(fan, 0.0, edgeLength);
  const FanSolution sol = minimizeFan(fan);
  EXPECT_EQ(sol.t[0], 0.0);
  EXPECT_FALSE(sol.shortened);
  EXPECT_EQ(sol.sweeps, 0);
  // L'(0) = 1/sqrt(2) + 1/sqrt(5) > 0 with |D| = 1 (eq. 11).
  EXPECT_NEAR(largestInitialDecrease(fan), 1 / std::sqrt(2.0) + 1 / std::sqrt(5.0), 1e-14);
  EXPECT_GE(sol.initialDecrease, 0.0);
}

TEST(SeedExamples, Example3_1) {
  const FanProblem fan{{0, 0, 0}, {1, -1, 0}, {0, 1, 0}, {{3, 1, 0}, {1, 2, 0}}};
  const FanSolution sol = minimizeFan(fan);
  ASSERT_EQ(sol.t.size(), 2u);
  EXPECT_NEAR(sol.t[0], 1.0 / 7.0, kTol);
  EXPECT_NEAR(sol.t[1], 0.25, kTol);
  EXPECT_NEAR(sol.length, std::sqrt(5.0), kTol);
  EXPECT_NEAR(fanLength(fan, sol.t), sol.length, 1e-15);
  expectPoint(pathPoint(fan, sol, 0), {3.0 / 7.0, 1.0 / 7.0, 0}, "M0");
  // The seed prints M1 = (1/4, 1/3, 0); t1 B1 = (1/4, 1/2, 0) is on the segment P0 P1.
  expectPoint(pathPoint(fan, sol, 1), {0.25, 0.5, 0}, "M1");
  EXPECT_TRUE(sol.shortened);
  // The other stationary points of the polynomial system (Sec. 3.3).
  EXPECT_NEAR(fanLength(fan, {7.0 / 25.0, 0.7}), 2 * std::sqrt(13.0 / 5.0), 1e-14);
  EXPECT_NEAR(fanLength(fan, {1.0 / 3.0, 0.5}), 8.0 / 3.0, 1e-14);
  const double h = largestInitialDecrease(fan);
  EXPECT_LT(h, 0.0);
  EXPECT_NEAR(h, scanH3(fan), 1e-7);
  EXPECT_EQ(sol.initialDecrease, h);
}

TEST(SeedExamples, Example3_2DegenerateQuartic) {
  const FanProblem fan{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {{3, 1, 0}, {1, 2, 0}}};
  const FanSolution sol = minimizeFan(fan);
  ASSERT_EQ(sol.t.size(), 2u);
  EXPECT_NEAR(sol.t[0], 0.25, kTol);
  EXPECT_NEAR(sol.t[1], 1.0 / 3.0, kTol);
  EXPECT_NEAR(sol.length, std::sqrt(2.0), kTol);
  expectPoint(pathPoint(fan, sol, 0), {0.75, 0.25, 0}, "M0");
  expectPoint(pathPoint(fan, sol, 1), {1.0 / 3.0, 2.0 / 3.0, 0}, "M1");
  const double h = largestInitialDecrease(fan);
  EXPECT_LT(h, 0.0);
  EXPECT_NEAR(h, scanH3(fan), 1e-7);
}

TEST(SeedExamples, Example3_3ClampedAtVertex) {
  const FanProblem fan{{0, 0, 0}, {4, -3, 0}, {1, 1, 0}, {{2, -1, 0}, {3, 0, 0}}};
  const FanSolution sol = minimizeFan(fan);
  ASSERT_EQ(sol.t.size(), 2u);
  EXPECT_EQ(sol.t[0], 1.0);  // clamped: the path passes through B0
  EXPECT_NEAR(sol.t[1], 0.5, kTol);
  // Eq. 34 at t1 = 1/2: sqrt(8) + 2 sqrt(1/4 + 1).
  const double expected = std::sqrt(8.0) + 2 * std::sqrt(1.25);
  EXPECT_NEAR(sol.length, expected, kTol);
  expectPoint(pathPoint(fan, sol, 1), {1.5, 0, 0}, "M1");
  EXPECT_TRUE(sol.shortened);
  EXPECT_LT(largestInitialDecrease(fan), 0.0);
  EXPECT_EQ(sol.initialDecrease, largestInitialDecrease(fan));
  EXPECT_NEAR(sol.initialDecrease, scanH3(fan), 1e-7);
  // The unconstrained minimum L(7/5, 7/12) = 5 lies outside the domain.
  EXPECT_NEAR(fanLength(fan, {1.4, 7.0 / 12.0}), 5.0, 1e-14);
  EXPECT_GT(sol.length, 5.0);
}

TEST(SeedExamples, Example3_4StaysAtApex) {
  const FanProblem fan{{0, 0, 0}, {-1, -1, 0}, {-1, 1, 0}, {{1, 0, 0}, {1, 1, 0}}};
  const FanSolution sol = minimizeFan(fan);
  ASSERT_EQ(sol.t.size(), 2u);
  EXPECT_EQ(sol.t[0], 0.0);
  EXPECT_EQ(sol.t[1], 0.0);
  EXPECT_NEAR(sol.length, 2 * std::sqrt(2.0), kTol);
  EXPECT_FALSE(sol.shortened);
  std::vector<double> u;
  EXPECT_GE(largestInitialDecrease(fan, &u), 0.0);
  EXPECT_EQ(u, std::vector<double>(2, 0.0));
  EXPECT_NEAR(largestInitialDecrease(fan), scanH3(fan), 1e-7);
}

// The seed's coordinate search alone (no Newton acceleration) reproduces Section 3.3 as well.
TEST(SeedExamples, CoordinateSearchAlone) {
  FanOptions seedOnly;
  seedOnly.newtonAcceleration = false;
  struct Case {
    FanProblem fan;
    std::vector<double> t;
    double length;
  };
  const std::vector<Case> cases{
      {{{0, 0, 0}, {1, -1, 0}, {0, 1, 0}, {{3, 1, 0}, {1, 2, 0}}}, {1.0 / 7.0, 0.25}, std::sqrt(5.0)},
      {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {{3, 1, 0}, {1, 2, 0}}}, {0.25, 1.0 / 3.0}, std::sqrt(2.0)},
      {{{0, 0, 0}, {4, -3, 0}, {1, 1, 0}, {{2, -1, 0}, {3, 0, 0}}},
       {1.0, 0.5},
       std::sqrt(8.0) + 2 * std::sqrt(1.25)},
      {{{0, 0, 0}, {-1, -1, 0}, {-1, 1, 0}, {{1, 0, 0}, {1, 1, 0}}}, {0.0, 0.0}, 2 * std::sqrt(2.0)},
  };
  for (size_t k = 0; k < cases.size(); ++k) {
    const FanSolution sol = minimizeFan(cases[k].fan, seedOnly);
    ASSERT_EQ(sol.t.size(), 2u);
    EXPECT_NEAR(sol.t[0], cases[k].t[0], kTol) << "example 3." << k + 1;
    EXPECT_NEAR(sol.t[1], cases[k].t[1], kTol) << "example 3." << k + 1;
    EXPECT_NEAR(sol.length, cases[k].length, kTol) << "example 3." << k + 1;
  }
}

}  // namespace
}  // namespace geodesic
