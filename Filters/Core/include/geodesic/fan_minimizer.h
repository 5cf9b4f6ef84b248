// Shortest path through a fan of triangles around a mesh vertex.
//
// Citation: David Eberly, "Geodesics on Triangle Meshes", Geometric Tools,
// 2008 (Sections 2-4). The path <P0, A, P1> passes through the apex A of a fan
// of n triangles whose interior edges ("spokes") go from A to B_0 .. B_{n-2},
// in order from the side of P0 to the side of P1. The path is replaced by
// <P0, M_0, ..., M_{n-2}, P1> with M_i = A + t_i (B_i - A), t_i in [0, 1],
// minimizing the convex length
//   L(t) = |t_0 D_0 - Delta_0| + sum |t_{i+1} D_{i+1} - t_i D_i| + |t_{n-2} D_{n-2} - Delta_1|
// with D_i = B_i - A and Delta_j = P_j - A.
//
// The minimization follows the paper: ComputeLargestInitialDecrease decides
// whether any direction into the parameter box shortens the path (if not, the
// path stays through A: t = 0); ClampToDomain walks along that direction to
// the line minimum or the box boundary; a coordinate search with bisection
// then converges to the minimum. A parameter clamped to 1 puts the path
// through the fan vertex B_j, which splits the problem into two smaller fans
// that are solved recursively.
//
// The seed's pseudocode has typos; this implementation follows its
// equations (see fan_minimizer.cpp for the list).
#pragma once

#include <vector>

#include "geodesic/vec3.h"

namespace geodesic {

struct FanOptions {
  // Bisection steps for every 1D root search: ceil(digits * log2(10)).
  int bisectionIterations = 60;
  // Maximum sweeps of the coordinate search.
  int maxCoordinateSweeps = 2000;
  // Stop when the projected gradient norm is below this value ...
  double gradientEpsilon = 1e-13;
  // ... or when a sweep moves the parameters less than this.
  double differenceEpsilon = 1e-15;
  // After every sweep, a projected Newton step with the seed's tridiagonal Hessian (eqs. 57-58).
  // The pure coordinate search converges linearly and stalls on needle triangles; false keeps
  // the seed's coordinate search alone.
  bool newtonAcceleration = true;
};

// The fan problem: apex A, path neighbours P0 and P1, spoke end points B_i.
struct FanProblem {
  Vec3 apex;                 // A
  Vec3 p0;                   // P0, on the first triangle (A, P0, B_0)
  Vec3 p1;                   // P1, on the last triangle (A, B_{n-2}, P1)
  std::vector<Vec3> spokes;  // B_0 .. B_{n-2}; may be empty (one triangle)
};

struct FanSolution {
  std::vector<double> t;     // one parameter per spoke, in [0, 1]
  double length = 0;         // L(t)
  // H_min of ComputeLargestInitialDecrease for the whole fan: negative when
  // the path through A can be shortened on this side (0 when the paper's early
  // exit finds none; with no spokes, the relative length change of P0 P1).
  double initialDecrease = 0;
  bool shortened = false;    // true when L(t) < |Delta_0| + |Delta_1|
  int sweeps = 0;            // coordinate-search sweeps used (all sub-fans)
};

// Section 2: two triangles sharing the edge <A, B>. Returns t in [0, 1]
// minimizing |A + t (B - A) - P0| + |A + t (B - A) - P1|.
double minimizeOverEdge(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b,
                        int bisectionIterations = 60);

// Length L(t) of the fan path for the given parameters (NaN unless t has one
// entry per spoke).
double fanLength(const FanProblem& fan, const std::vector<double>& t);

// Sections 3-4: minimize L over t in [0, 1]^{n-1}, with the recursion on
// parameters clamped to 1. With no spokes the path is the segment P0 P1.
// Degenerate input (zero-length spokes or Delta, non-finite coordinates) gives
// t = 0: the path through A is kept.
FanSolution minimizeFan(const FanProblem& fan, const FanOptions& options = {});

// ComputeLargestInitialDecrease alone: returns H_min (< 0 means a decrease
// exists) and, if u is not null, the unit direction U (all zeros otherwise).
double largestInitialDecrease(const FanProblem& fan, std::vector<double>* u = nullptr);

}  // namespace geodesic
