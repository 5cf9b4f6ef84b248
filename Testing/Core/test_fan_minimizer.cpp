// Fan minimizer (Eberly, "Geodesics on Triangle Meshes", Sections 3-4) on random fans:
// exact answers where the fan unfolds to a plane, and an independent derivative-free
// brute-force minimization of the path length everywhere else.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <random>
#include <vector>

#include "geodesic/fan_minimizer.h"

namespace geodesic {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Rng = std::mt19937_64;

double uniform(Rng& rng, double lo, double hi) {
  return lo + (hi - lo) * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
}

Vec3 randomUnit(Rng& rng) {
  std::normal_distribution<double> normal;
  for (;;) {
    const Vec3 v{normal(rng), normal(rng), normal(rng)};
    if (norm(v) > 1e-3) return v / norm(v);
  }
}

Vec3 unitPerpendicular(const Vec3& e, Rng& rng) {
  for (;;) {
    const Vec3 v = randomUnit(rng);
    const Vec3 p = v - e * dot(v, e);
    if (norm(p) > 1e-3) return p / norm(p);
  }
}

// L(t) of eq. 55 written independently of fanLength.
double pathLength(const FanProblem& f, const std::vector<double>& t) {
  Vec3 prev = f.p0;
  double length = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    const Vec3 m = f.apex + (f.spokes[i] - f.apex) * t[i];
    length += distance(prev, m);
    prev = m;
  }
  return length + distance(prev, f.p1);
}

double edgePathLength(const FanProblem& f) {
  return distance(f.p0, f.apex) + distance(f.apex, f.p1);
}

// --- Independent brute force: derivative-free, multi-start -------------------------------

// Golden-section search of a convex phi on [lo, hi]; returns the best abscissa seen.
template <class F>
double goldenSection(F phi, double lo, double hi, double* value) {
  const double ratio = (std::sqrt(5.0) - 1) / 2;
  double a = lo, b = hi;
  double x1 = b - ratio * (b - a), x2 = a + ratio * (b - a);
  double f1 = phi(x1), f2 = phi(x2);
  for (int k = 0; k < 70 && b - a > 1e-15; ++k) {
    if (f1 < f2) {
      b = x2, x2 = x1, f2 = f1, x1 = b - ratio * (b - a), f1 = phi(x1);
    } else {
      a = x1, x1 = x2, f1 = f2, x2 = a + ratio * (b - a), f2 = phi(x2);
    }
  }
  double best = f1 < f2 ? x1 : x2, bestValue = std::min(f1, f2);
  for (const double end : {lo, hi}) {
    const double v = phi(end);
    if (v < bestValue) best = end, bestValue = v;
  }
  *value = bestValue;
  return best;
}

// Exact line search of L from t along dir inside the box [0, 1]^n; keeps t if nothing is better.
void lineSearch(const FanProblem& f, std::vector<double>& t, const std::vector<double>& dir,
                double& length, std::vector<double>& trial) {
  double smin = -std::numeric_limits<double>::infinity(), smax = -smin;
  for (size_t i = 0; i < t.size(); ++i) {
    if (dir[i] > 0) {
      smin = std::max(smin, -t[i] / dir[i]), smax = std::min(smax, (1 - t[i]) / dir[i]);
    } else if (dir[i] < 0) {
      smin = std::max(smin, (1 - t[i]) / dir[i]), smax = std::min(smax, -t[i] / dir[i]);
    }
  }
  if (!(smax > smin)) return;
  auto at = [&](double s) {
    for (size_t i = 0; i < t.size(); ++i) trial[i] = std::clamp(t[i] + s * dir[i], 0.0, 1.0);
    return pathLength(f, trial);
  };
  double value;
  const double s = goldenSection(at, smin, smax, &value);
  if (value < length) {
    at(s);
    t = trial;
    length = value;
  }
}

// Rounds of coordinate line searches, a pattern move along each round's displacement
// (Hooke-Jeeves) and a random direction, from two starts; the smallest length wins.
double bruteForce(const FanProblem& f, uint64_t seed, int maxRounds = 3000, int starts = 2) {
  const size_t n = f.spokes.size();
  Rng rng(seed);
  double best = pathLength(f, std::vector<double>(n, 0.0));
  std::normal_distribution<double> normal;
  std::vector<double> t(n), start(n), dir(n), trial(n);
  for (int s = 0; s < starts; ++s) {
    for (auto& x : t) x = s == 0 ? 0.5 : uniform(rng, 0.0, 1.0);
    double length = pathLength(f, t);
    int stall = 0;
    for (int round = 0; round < maxRounds && stall < 4; ++round) {
      const double before = length;
      start = t;
      for (size_t j = 0; j < n; ++j) {
        std::fill(dir.begin(), dir.end(), 0.0);
        dir[j] = 1;
        lineSearch(f, t, dir, length, trial);
      }
      for (size_t j = 0; j < n; ++j) dir[j] = t[j] - start[j];
      lineSearch(f, t, dir, length, trial);
      for (auto& x : dir) x = normal(rng);
      lineSearch(f, t, dir, length, trial);
      stall = before - length <= 1e-16 * before ? stall + 1 : 0;
    }
    best = std::min(best, length);
  }
  return best;
}

// --- Fan construction ----------------------------------------------------------------------

// A fan given intrinsically: the angles at A between consecutive rays P0, B_0, .., B_{n-2}, P1
// and the ray lengths. L depends only on these, so every embedding has the same minimum.
struct Intrinsic {
  std::vector<double> angle;   // n angles for n triangles
  std::vector<double> radius;  // n + 1 lengths: |P0 - A|, |B_i - A|, |P1 - A|
};

// planar: all rays in one random plane; otherwise each triangle turns about the previous ray by
// a random dihedral angle (a "folded" fan, a non-planar fan with the same unfolding).
FanProblem embed(const Intrinsic& in, Rng& rng, bool planar) {
  FanProblem f;
  f.apex = Vec3{uniform(rng, -5, 5), uniform(rng, -5, 5), uniform(rng, -5, 5)};
  const Vec3 e0 = randomUnit(rng), f0 = unitPerpendicular(e0, rng);
  std::vector<Vec3> rays{e0};
  double total = 0;
  for (double a : in.angle) {
    total += a;
    const Vec3& e = rays.back();
    rays.push_back(planar ? e0 * std::cos(total) + f0 * std::sin(total)
                          : e * std::cos(a) + unitPerpendicular(e, rng) * std::sin(a));
  }
  f.p0 = f.apex + rays.front() * in.radius.front();
  f.p1 = f.apex + rays.back() * in.radius.back();
  for (size_t i = 1; i + 1 < rays.size(); ++i) f.spokes.push_back(f.apex + rays[i] * in.radius[i]);
  return f;
}

// Random angles summing to total, none smaller than ~0.3 of the mean.
std::vector<double> randomAngles(int triangles, double total, Rng& rng) {
  std::vector<double> w(triangles);
  double sum = 0;
  for (auto& x : w) sum += (x = uniform(rng, 0.3, 1.0));
  for (auto& x : w) x *= total / sum;
  return w;
}

// 2D geometry of an intrinsic fan unfolded with P0 on the x axis.
struct Unfolded {
  std::vector<double> px, py;  // ray end points
};
Unfolded unfold(const Intrinsic& in) {
  Unfolded u;
  double phi = 0;
  for (size_t k = 0; k < in.radius.size(); ++k) {
    u.px.push_back(in.radius[k] * std::cos(phi));
    u.py.push_back(in.radius[k] * std::sin(phi));
    if (k < in.angle.size()) phi += in.angle[k];
  }
  return u;
}

// Distance from A to the segment (x0,y0)-(x1,y1) along the ray at angle phi.
double rayHit(double phi, double x0, double y0, double x1, double y1) {
  const double dx = x1 - x0, dy = y1 - y0;
  return (x0 * dy - y0 * dx) / (std::cos(phi) * dy - std::sin(phi) * dx);
}

// A fan of total angle < pi whose spokes all reach beyond the segment P0 P1: the minimum is that
// segment. Spoke i is cut at the parameter 1/factor[i].
Intrinsic convexFan(int triangles, double total, Rng& rng, std::vector<double>* tExpected) {
  Intrinsic in{randomAngles(triangles, total, rng), {}};
  const double r0 = uniform(rng, 0.5, 2.0), r1 = uniform(rng, 0.5, 2.0);
  in.radius.push_back(r0);
  double phi = 0;
  tExpected->clear();
  for (int i = 0; i + 1 < triangles; ++i) {
    phi += in.angle[i];
    const double hit = rayHit(phi, r0, 0, r1 * std::cos(total), r1 * std::sin(total));
    const double factor = uniform(rng, 1.05, 3.0);
    in.radius.push_back(hit * factor);
    tExpected->push_back(1 / factor);
  }
  in.radius.push_back(r1);
  return in;
}

double segmentLength(const Intrinsic& in) {
  const double r0 = in.radius.front(), r1 = in.radius.back();
  double total = 0;
  for (double a : in.angle) total += a;
  return std::sqrt(std::max(0.0, r0 * r0 + r1 * r1 - 2 * r0 * r1 * std::cos(total)));
}

// A fan with an apex lifted above a ring of random points: a generic non-planar fan.
FanProblem liftedFan(int triangles, Rng& rng) {
  const double total = uniform(rng, 0.4 * kPi, 1.9 * kPi);
  const std::vector<double> gaps = randomAngles(triangles, total, rng);
  const double h = uniform(rng, 0.2, 1.5);
  std::vector<Vec3> ring;
  double phi = 0;
  for (int k = 0; k <= triangles; ++k) {
    // Short spokes (down to 0.1) make the minimum clamp at fan vertices often.
    const double rho = k == 0 || k == triangles ? uniform(rng, 0.5, 2.0) : uniform(rng, 0.1, 2.0);
    ring.push_back({rho * std::cos(phi), rho * std::sin(phi), uniform(rng, -0.4, 0.4)});
    if (k < triangles) phi += gaps[k];
  }
  FanProblem f;
  f.apex = {0, 0, h};
  f.p0 = ring.front();
  f.p1 = ring.back();
  f.spokes.assign(ring.begin() + 1, ring.end() - 1);
  return f;
}

// A folded fan of random triangles with total angle < pi: the path shortens, often clamped.
FanProblem foldedFan(int triangles, Rng& rng) {
  Intrinsic in{randomAngles(triangles, uniform(rng, 0.3, 0.95) * kPi, rng), {}};
  for (int k = 0; k <= triangles; ++k) {
    in.radius.push_back(k == 0 || k == triangles ? uniform(rng, 0.5, 2.0) : uniform(rng, 0.1, 2.0));
  }
  return embed(in, rng, false);
}

// Exact minimum of L from the unfolding: L depends only on the triangles, so lay them out in the
// plane around A. A total angle >= pi keeps the path through A. Otherwise the unfolding is a
// polygon star-shaped from A, and the shortest path from P0 to P1 in it is the chain, facing A,
// of the convex hull of P0, P1 and the fan vertices inside the triangle A P0 P1.
double unfoldedMinimum(const FanProblem& f) {
  std::vector<Vec3> rays{f.p0 - f.apex};
  for (const Vec3& b : f.spokes) rays.push_back(b - f.apex);
  rays.push_back(f.p1 - f.apex);
  std::vector<double> x, y;
  double phi = 0;
  for (size_t k = 0; k < rays.size(); ++k) {
    if (k > 0) phi += std::atan2(norm(cross(rays[k - 1], rays[k])), dot(rays[k - 1], rays[k]));
    x.push_back(norm(rays[k]) * std::cos(phi));
    y.push_back(norm(rays[k]) * std::sin(phi));
  }
  if (phi >= kPi) return edgePathLength(f);
  // cross(b - a, c - a) for point indices; index -1 is A at the origin.
  auto px = [&](int i) { return i < 0 ? 0.0 : x[i]; };
  auto py = [&](int i) { return i < 0 ? 0.0 : y[i]; };
  auto side = [&](int a, int b, int c) {
    return (px(b) - px(a)) * (py(c) - py(a)) - (py(b) - py(a)) * (px(c) - px(a));
  };
  const int last = static_cast<int>(rays.size()) - 1;
  std::vector<int> chain{0};
  for (int k = 1; k <= last; ++k) {
    if (k < last && !(side(0, last, k) * side(0, last, -1) > 0)) continue;  // beyond P0 P1
    while (chain.size() >= 2) {
      const int a = chain[chain.size() - 2], b = chain.back();
      if (side(a, k, b) * side(a, k, -1) > 0) break;  // b bulges toward A: a hull vertex
      chain.pop_back();
    }
    chain.push_back(k);
  }
  double length = 0;
  for (size_t i = 1; i < chain.size(); ++i) {
    length += std::hypot(x[chain[i]] - x[chain[i - 1]], y[chain[i]] - y[chain[i - 1]]);
  }
  return length;
}

void expectValid(const FanProblem& f, const FanSolution& sol, const std::string& where) {
  ASSERT_EQ(sol.t.size(), f.spokes.size()) << where;
  for (double t : sol.t) {
    ASSERT_TRUE(t >= 0 && t <= 1) << where << " t = " << t;
  }
  ASSERT_TRUE(std::isfinite(sol.length)) << where;
  ASSERT_TRUE(std::isfinite(sol.initialDecrease)) << where;
  EXPECT_LE(sol.length, edgePathLength(f) * (1 + 1e-15)) << where;
  EXPECT_NEAR(sol.length, pathLength(f, sol.t), 1e-13 * sol.length) << where;
  EXPECT_EQ(sol.length, fanLength(f, sol.t)) << where;
  EXPECT_EQ(sol.shortened, sol.length < edgePathLength(f) * (1 - 1e-14)) << where;
}

std::string label(uint64_t seed, int triangles, const char* kind) {
  return std::string(kind) + " seed " + std::to_string(seed) + " triangles " +
         std::to_string(triangles);
}

// --- Tests -----------------------------------------------------------------------------------

// Planar and folded fans of total angle < pi: the shortest path is the segment P0 P1 in the
// unfolding, crossing spoke i at the known parameter.
TEST(FanMinimizer, ConvexFansGiveTheUnfoldedSegment) {
  int fans = 0;
  double worst = 0;
  for (int triangles = 2; triangles <= 12; ++triangles) {
    for (uint64_t k = 0; k < 8; ++k) {
      const uint64_t seed = 1000 * triangles + k;
      Rng rng(seed);
      std::vector<double> tExpected;
      const Intrinsic in = convexFan(triangles, uniform(rng, 0.2, 0.95) * kPi, rng, &tExpected);
      for (const bool planar : {true, false}) {
        const FanProblem f = embed(in, rng, planar);
        const std::string where = label(seed, triangles, planar ? "planar" : "folded");
        const FanSolution sol = minimizeFan(f);
        expectValid(f, sol, where);
        const double exact = segmentLength(in);
        EXPECT_NEAR(sol.length, exact, 1e-9 * exact) << where;
        worst = std::max(worst, std::fabs(sol.length - exact) / exact);
        EXPECT_TRUE(sol.shortened) << where;
        EXPECT_LT(sol.initialDecrease, 0) << where;
        for (size_t i = 0; i < tExpected.size(); ++i) {
          EXPECT_NEAR(sol.t[i], tExpected[i], 1e-7) << where << " spoke " << i;
        }
        if (planar) {
          EXPECT_NEAR(sol.length, distance(f.p0, f.p1), 1e-9 * exact) << where;
        }
        ++fans;
      }
    }
  }
  EXPECT_EQ(fans, 176);
  std::cout << "[ convex fans ] " << fans << " fans, worst relative error " << worst << "\n";
}

// Total angle > pi: the apex is a reflex vertex of the unfolding, no direction decreases L.
TEST(FanMinimizer, FansWiderThanPiDoNotShorten) {
  for (int triangles = 2; triangles <= 12; ++triangles) {
    for (uint64_t k = 0; k < 6; ++k) {
      const uint64_t seed = 2000 * triangles + k;
      Rng rng(seed);
      Intrinsic in{randomAngles(triangles, uniform(rng, 1.03, 1.97) * kPi, rng), {}};
      for (int i = 0; i <= triangles; ++i) in.radius.push_back(uniform(rng, 0.2, 2.0));
      for (const bool planar : {true, false}) {
        const FanProblem f = embed(in, rng, planar);
        const std::string where = label(seed, triangles, planar ? "planar" : "folded");
        const FanSolution sol = minimizeFan(f);
        expectValid(f, sol, where);
        EXPECT_EQ(sol.t, std::vector<double>(f.spokes.size(), 0.0)) << where;
        EXPECT_FALSE(sol.shortened) << where;
        EXPECT_GE(sol.initialDecrease, 0) << where;
        EXPECT_EQ(sol.length, edgePathLength(f)) << where;
        EXPECT_EQ(sol.sweeps, 0) << where;
      }
    }
  }
}

// Spoke j ends short of the segment P0 P1, so the segment leaves the fan: the path wraps around
// B_j (t_j clamped to 1) and the two sides, solved recursively, are straight.
TEST(FanMinimizer, ClampedSpokeRecursesToPathThroughVertex) {
  double worst = 0;
  for (int triangles = 2; triangles <= 12; ++triangles) {
    for (uint64_t k = 0; k < 4; ++k) {
      const uint64_t seed = 3000 * triangles + k;
      Rng rng(seed);
      std::vector<double> tLine;
      const double total = uniform(rng, 0.4, 0.9) * kPi;
      Intrinsic in = convexFan(triangles, total, rng, &tLine);
      const int j = static_cast<int>(rng() % (triangles - 1));
      // B_j moves inside the triangle A P0 P1, to a fraction of the distance to the segment.
      in.radius[j + 1] *= tLine[j] * uniform(rng, 0.3, 0.85);
      const Unfolded u = unfold(in);
      const double exact = std::hypot(u.px[j + 1] - u.px[0], u.py[j + 1] - u.py[0]) +
                           std::hypot(u.px.back() - u.px[j + 1], u.py.back() - u.py[j + 1]);
      for (const bool planar : {true, false}) {
        const FanProblem f = embed(in, rng, planar);
        const std::string where = label(seed, triangles, planar ? "planar" : "folded");
        const FanSolution sol = minimizeFan(f);
        expectValid(f, sol, where);
        EXPECT_EQ(sol.t[j], 1.0) << where << " j " << j;
        EXPECT_NEAR(sol.length, exact, 1e-9 * exact) << where;
        worst = std::max(worst, std::fabs(sol.length - exact) / exact);
        if (planar) {
          const double direct = distance(f.p0, f.spokes[j]) + distance(f.spokes[j], f.p1);
          EXPECT_NEAR(sol.length, direct, 1e-9 * exact) << where;
        }
        EXPECT_GT(sol.length, segmentLength(in)) << where;
        EXPECT_TRUE(sol.shortened) << where;
      }
    }
  }
  std::cout << "[ clamped fans ] 88 fans, worst relative error " << worst << "\n";
}

// Generic non-planar fans, lifted-apex and folded, N = 2..12 triangles, 10 fans each: against
// the independent brute force (1e-8) and the exact unfolded minimum (1e-9, relative).
TEST(FanMinimizer, RandomNonPlanarFansMatchBruteForce) {
  int decreased = 0, clamped = 0, stayed = 0, fans = 0;
  double worstBrute = 0, worstExact = 0;
  for (int triangles = 2; triangles <= 12; ++triangles) {
    for (uint64_t k = 0; k < 10; ++k) {
      const uint64_t seed = 4000 * triangles + k;
      Rng rng(seed);
      const bool lifted = k < 6;
      const FanProblem f = lifted ? liftedFan(triangles, rng) : foldedFan(triangles, rng);
      const std::string where = label(seed, triangles, lifted ? "lifted" : "folded");
      const FanSolution sol = minimizeFan(f);
      expectValid(f, sol, where);
      const double brute = bruteForce(f, seed), exact = unfoldedMinimum(f);
      EXPECT_LE(sol.length, brute + 1e-8) << where;
      EXPECT_GE(sol.length, brute - 1e-8) << where;
      EXPECT_NEAR(sol.length, exact, 1e-9 * exact) << where;
      EXPECT_NEAR(brute, exact, 1e-8) << where << " (brute force against the unfolding)";
      worstBrute = std::max(worstBrute, std::fabs(sol.length - brute));
      worstExact = std::max(worstExact, std::fabs(sol.length - exact) / exact);
      ++fans;
      if (sol.shortened) {
        ++decreased;
        if (std::count(sol.t.begin(), sol.t.end(), 1.0) > 0) ++clamped;
      } else {
        ++stayed;
      }
    }
  }
  // The sample must exercise every branch.
  EXPECT_GE(decreased, 40);
  EXPECT_GE(clamped, 15);
  EXPECT_GE(stayed, 15);
  std::cout << "[ random fans ] " << fans << " fans: shortened " << decreased << " (clamped "
            << clamped << "), stayed " << stayed << "; worst |minimizeFan - brute force| "
            << worstBrute << ", worst relative error to the unfolding " << worstExact << "\n";
}

// FanOptions::newtonAcceleration = false, the seed's coordinate search alone: still exact on
// non-degenerate fans up to 12 triangles, only slower.
TEST(FanMinimizer, SeedCoordinateSearchAlone) {
  FanOptions seedOnly;
  seedOnly.newtonAcceleration = false;
  long sweeps = 0, accelerated = 0;
  for (int triangles = 2; triangles <= 12; ++triangles) {
    for (uint64_t k = 0; k < 6; ++k) {
      const uint64_t seed = 4500 * triangles + k;
      Rng rng(seed);
      const FanProblem f = k % 2 ? liftedFan(triangles, rng) : foldedFan(triangles, rng);
      const std::string where = label(seed, triangles, "seed-only");
      const FanSolution sol = minimizeFan(f, seedOnly);
      expectValid(f, sol, where);
      const double exact = unfoldedMinimum(f);
      EXPECT_NEAR(sol.length, exact, 1e-9 * exact) << where;
      EXPECT_LE(sol.sweeps, seedOnly.maxCoordinateSweeps * triangles) << where;
      sweeps += sol.sweeps;
      accelerated += minimizeFan(f).sweeps;
    }
  }
  EXPECT_LT(accelerated, sweeps);
  std::cout << "[ seed-only ] 66 fans: " << sweeps << " sweeps, " << accelerated
            << " with newtonAcceleration\n";
}

// ComputeLargestInitialDecrease: U is a unit direction with F'(0) of eq. 61 equal to H_min
// scaled by u_0 |D_0|, and H_min is below H(v) of eq. 62 at random v > 0.
TEST(FanMinimizer, LargestInitialDecreaseIsMinimal) {
  for (int triangles = 2; triangles <= 12; ++triangles) {
    for (uint64_t k = 0; k < 6; ++k) {
      const uint64_t seed = 5000 * triangles + k;
      Rng rng(seed);
      const FanProblem f = liftedFan(triangles, rng);
      const std::string where = label(seed, triangles, "lid");
      const size_t n = f.spokes.size();
      std::vector<Vec3> d, e;
      for (const Vec3& b : f.spokes) {
        d.push_back(b - f.apex);
        e.push_back(d.back() / norm(d.back()));
      }
      const Vec3 xi0 = (f.p0 - f.apex) / norm(f.p0 - f.apex);
      const Vec3 xi1 = (f.p1 - f.apex) / norm(f.p1 - f.apex);
      auto hOf = [&](const std::vector<double>& v) {  // v_0 = 1
        double h = -dot(e[0], xi0) - dot(e[n - 1], xi1) * v[n - 1];
        for (size_t i = 0; i + 1 < n; ++i) h += norm(e[i] * v[i] - e[i + 1] * v[i + 1]);
        return h;
      };
      std::vector<double> u;
      const double hMin = largestInitialDecrease(f, &u);
      ASSERT_EQ(u.size(), n) << where;
      if (hMin < 0) {
        double g = -dot(d[0], xi0) * u[0] - dot(d[n - 1], xi1) * u[n - 1], unit = 0;
        for (size_t i = 0; i + 1 < n; ++i) g += norm(d[i] * u[i] - d[i + 1] * u[i + 1]);
        for (size_t i = 0; i < n; ++i) {
          EXPECT_GT(u[i], 0) << where;
          unit += u[i] * u[i];
        }
        EXPECT_NEAR(unit, 1.0, 1e-14) << where;
        EXPECT_NEAR(g, hMin * u[0] * norm(d[0]), 1e-12) << where;
        std::vector<double> v(n);
        for (size_t i = 0; i < n; ++i) v[i] = u[i] * norm(d[i]) / (u[0] * norm(d[0]));
        EXPECT_NEAR(hOf(v), hMin, 1e-12) << where;
      } else {
        EXPECT_EQ(u, std::vector<double>(n, 0.0)) << where;
      }
      std::vector<double> v(n, 1.0);
      for (int trial = 0; trial < 2000; ++trial) {
        for (size_t i = 1; i < n; ++i) v[i] = std::exp(uniform(rng, -4, 2));
        EXPECT_GE(hOf(v), hMin - 1e-12) << where;
      }
    }
  }
}

// One spoke: minimizeFan and the Section 2 minimizer agree.
TEST(FanMinimizer, OneSpokeAgreesWithEdgeMinimizer) {
  Rng rng(6000);
  for (int k = 0; k < 200; ++k) {
    const FanProblem f = liftedFan(2, rng);
    const double t = minimizeOverEdge(f.p0, f.p1, f.apex, f.spokes[0]);
    const FanSolution sol = minimizeFan(f);
    EXPECT_NEAR(sol.t[0], t, 1e-12) << "fan " << k;
    EXPECT_NEAR(sol.length, distance(f.p0, f.apex + (f.spokes[0] - f.apex) * t) +
                                distance(f.apex + (f.spokes[0] - f.apex) * t, f.p1),
                1e-14)
        << "fan " << k;
  }
}

// 50 triangles: converges within the caps, exact on a convex fan, no worse than brute force.
TEST(FanMinimizer, FiftyTriangles) {
  const FanOptions options;
  for (uint64_t seed = 7000; seed < 7004; ++seed) {
    Rng rng(seed);
    std::vector<double> tExpected;
    const Intrinsic in = convexFan(50, uniform(rng, 0.5, 0.95) * kPi, rng, &tExpected);
    const FanProblem folded = embed(in, rng, false);
    const FanSolution sol = minimizeFan(folded, options);
    const std::string where = label(seed, 50, "folded");
    expectValid(folded, sol, where);
    EXPECT_NEAR(sol.length, segmentLength(in), 1e-9 * segmentLength(in)) << where;
    EXPECT_LE(sol.sweeps, options.maxCoordinateSweeps) << where;

    const FanProblem lifted = liftedFan(50, rng);
    const FanSolution lsol = minimizeFan(lifted, options);
    expectValid(lifted, lsol, label(seed, 50, "lifted"));
    EXPECT_LE(lsol.sweeps, 50 * options.maxCoordinateSweeps) << where;
    EXPECT_LE(lsol.length, bruteForce(lifted, seed, 40, 1) + 1e-8) << label(seed, 50, "lifted");
  }
}

// Needle and degenerate triangles: no NaN, never longer, exact where the answer is known.
TEST(FanMinimizer, NeedleTriangles) {
  for (const double needle : {1e-4, 1e-7, 1e-10, 1e-13}) {
    for (int where = 0; where < 3; ++where) {  // first, middle, last triangle
      Rng rng(8000 + where);
      std::vector<double> tExpected;
      Intrinsic in = convexFan(6, 0.7 * kPi, rng, &tExpected);
      const int idx = where == 0 ? 0 : where == 1 ? 3 : 5;
      in.angle[idx] = needle;
      // Keep every spoke beyond the segment after the angles changed.
      const Unfolded u = unfold({in.angle, std::vector<double>(in.radius.size(), 1.0)});
      double phi = 0;
      for (size_t i = 1; i + 1 < in.radius.size(); ++i) {
        phi += in.angle[i - 1];
        const double hit = rayHit(phi, in.radius[0], 0, in.radius.back() * u.px.back(),
                                  in.radius.back() * u.py.back());
        in.radius[i] = 1.5 * hit;
      }
      for (const bool planar : {true, false}) {
        const FanProblem f = embed(in, rng, planar);
        const std::string msg = "needle " + std::to_string(needle) + " at " +
                                std::to_string(idx) + (planar ? " planar" : " folded");
        const FanSolution sol = minimizeFan(f);
        expectValid(f, sol, msg);
        EXPECT_NEAR(sol.length, segmentLength(in), 1e-9 * segmentLength(in)) << msg;
      }
    }
  }
  // Degenerate: zero-area (collinear) spokes, a zero-length spoke, P0 = A, opposite spokes, NaN.
  const Vec3 a{0, 0, 0};
  const std::vector<FanProblem> degenerate{
      {a, {1, -1, 0}, {0, 1, 0}, {{2, 1, 0}, {4, 2, 0}, {1, 2, 0}}},
      {a, {1, -1, 0}, {0, 1, 0}, {{2, 1, 0}, {0, 0, 0}, {1, 2, 0}}},
      {a, {0, 0, 0}, {0, 1, 0}, {{2, 1, 0}, {1, 2, 0}}},
      {a, {1, -1, 0}, {0, 1, 0}, {{1, 0, 0}, {-1, 0, 0}}},
      {a, {1, -1, 0}, {0, 1, 0}, {{1e-300, 0, 0}, {1, 2, 0}}},
      {a, {1, -1, 0}, {0, 1, 0}, {{1e300, 1e300, 0}, {1, 2, 0}}},
  };
  for (size_t k = 0; k < degenerate.size(); ++k) {
    const FanSolution sol = minimizeFan(degenerate[k]);
    expectValid(degenerate[k], sol, "degenerate " + std::to_string(k));
  }
  // The collinear pair is a flat zero-area triangle: the path is still the segment P0 P1.
  EXPECT_NEAR(minimizeFan(degenerate[0]).length, std::sqrt(5.0), 1e-9);
  // Zero-length spoke or Delta: the path must pass through A, nothing changes.
  for (size_t k : {1u, 2u, 4u}) {
    const FanSolution sol = minimizeFan(degenerate[k]);
    EXPECT_EQ(sol.t, std::vector<double>(degenerate[k].spokes.size(), 0.0)) << k;
    EXPECT_FALSE(sol.shortened) << k;
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const FanProblem bad{a, {nan, 0, 0}, {0, 1, 0}, {{2, 1, 0}}};
  const FanSolution sol = minimizeFan(bad);
  EXPECT_EQ(sol.t, std::vector<double>{0.0});
  EXPECT_FALSE(sol.shortened);
  EXPECT_EQ(minimizeOverEdge(bad.p0, bad.p1, bad.apex, bad.spokes[0]), 0.0);
}

TEST(FanMinimizer, NoSpokesIsTheSegment) {
  const FanProblem f{{0, 0, 0}, {1, -1, 0}, {0, 1, 0}, {}};
  const FanSolution sol = minimizeFan(f);
  EXPECT_TRUE(sol.t.empty());
  EXPECT_NEAR(sol.length, std::sqrt(5.0), 1e-15);
  EXPECT_TRUE(sol.shortened);
  EXPECT_LT(sol.initialDecrease, 0);
  EXPECT_NEAR(fanLength(f, {}), std::sqrt(5.0), 1e-15);
  // A on the segment: nothing to shorten.
  const FanProblem straight{{0, 0, 0}, {-1, 0, 0}, {2, 0, 0}, {}};
  EXPECT_FALSE(minimizeFan(straight).shortened);
  EXPECT_EQ(minimizeFan(straight).length, 3.0);
  // One parameter per spoke, or no length.
  EXPECT_TRUE(std::isnan(fanLength({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {{1, 1, 0}}}, {})));
}

// Caps are respected and a capped search still returns a valid, not longer, path.
TEST(FanMinimizer, SweepCapIsHonoured) {
  FanOptions capped;
  capped.maxCoordinateSweeps = 2;
  for (uint64_t seed = 9000; seed < 9020; ++seed) {
    Rng rng(seed);
    const FanProblem f = liftedFan(8, rng);
    const FanSolution sol = minimizeFan(f, capped);
    expectValid(f, sol, label(seed, 8, "capped"));
    EXPECT_LE(sol.sweeps, 2 * 8) << seed;
    EXPECT_GE(sol.length, minimizeFan(f).length - 1e-12) << seed;
  }
}

// Throughput on typical mesh fans (3-7 triangles), reported, not asserted.
TEST(FanMinimizer, Timing) {
  Rng rng(10000);
  std::vector<FanProblem> fans;
  for (int k = 0; k < 400; ++k) fans.push_back(liftedFan(3 + k % 5, rng));
  for (const bool newton : {true, false}) {
    FanOptions options;
    options.newtonAcceleration = newton;
    const auto start = std::chrono::steady_clock::now();
    double sum = 0;
    long sweeps = 0;
    for (const FanProblem& f : fans) {
      const FanSolution sol = minimizeFan(f, options);
      sum += sol.length;
      sweeps += sol.sweeps;
    }
    const double us = std::chrono::duration<double, std::micro>(
                          std::chrono::steady_clock::now() - start).count() / fans.size();
    EXPECT_TRUE(std::isfinite(sum));
    std::cout << "[ timing ] " << (newton ? "accelerated" : "seed-only") << ": " << us
              << " us per fan (3-7 triangles), mean sweeps "
              << static_cast<double>(sweeps) / fans.size() << "\n";
  }
}

}  // namespace
}  // namespace geodesic
