// Internals of the fan minimizer shared by fan_minimizer.cpp (largest initial decrease, clamp,
// recursion) and fan_search.cpp (the coordinate search and its acceleration). Not installed.
#pragma once

#include <algorithm>
#include <vector>

#include "geodesic/fan_minimizer.h"

namespace geodesic {
namespace fan_detail {

// Fan data shared by the whole recursion. Sub-fans use disjoint index ranges of the same
// arrays, so one allocation serves every level.
struct Work {
  std::vector<Vec3> d;      // D_i = B_i - A
  std::vector<double> buf;  // storage of the arrays below
  double* len;              // |D_i|
  double* a;                // a_i = |D_i|^2
  double* dn;               // d_i = D_i . D_{i+1}
  double* c;                // c[i] = E_{i-1} . E_i                      (i >= 1)
  double* w;                // w[i] = 1 - c[i]^2 = |E_{i-1} x E_i|^2     (i >= 1)
  double* t;                // parameters
  double* g;                // partial derivatives L_{t_i}
  double* u;                // direction U of the largest initial decrease
  double* r;                // ratios r_i = v_i / v_{i-1}
  double* prev;             // parameters before the current sweep
  double* sigma;            // sigma_i = |D_i x D_{i+1}|^2 (eq. 19)
  double* hd;               // Hessian diagonal, then Thomas pivots
  double* ho;               // Hessian off-diagonal H_{i,i+1}
  double* p;                // Newton step
  double* tt;               // trial parameters
  int iterations = 60;      // bisection steps
};

// Sub-fan: spokes [lo, hi) between the fixed path points A + delta0 and A + delta1.
struct Sub {
  int lo, hi;
  Vec3 delta0, delta1;
  double len0, len1;  // |delta0|, |delta1|
  double b0, b1;      // D_lo . delta0, D_{hi-1} . delta1
  double s0, s1;      // |D_lo x delta0|^2, |D_{hi-1} x delta1|^2 (eq. 19)
};

// Derivative num/len of a segment length |t D - X| (num = D.(t D - X)). Cauchy-Schwarz bounds
// it by |D|; where the segment vanishes (degenerate input only) the right derivative |D| is used.
inline double segmentDerivative(double num, double len, double bound) {
  if (!(len > 0)) return bound;
  return std::clamp(num / len, -bound, bound);
}

// Root of a nondecreasing derivative f with f(s0) < 0 < f(s1): the seed's GetFRoot/GetLRoot.
// Ends early when f vanishes, is NaN, or the interval stops shrinking (no endless loops).
template <class F>
double bisect(F f, double s0, double s1, int iterations) {
  double root = 0.5 * (s0 + s1);
  for (int i = 0; i < iterations; ++i) {
    root = 0.5 * (s0 + s1);
    if (root <= s0 || root >= s1) break;
    const double der = f(root);
    if (der < 0) {
      s0 = root;
    } else if (der > 0) {
      s1 = root;
    } else {
      break;
    }
  }
  return root;
}

// The gradient component that can still move t_j inside [0, 1].
inline double projected(double t, double g) {
  return ((t >= 1 && g < 0) || (t <= 0 && g > 0)) ? 0.0 : g;
}

// L_{t_j} of eq. 56 at the parameters t.
double partial(const Work& w, const Sub& s, const double* t, int j);

// The sub-fan's part of L (eq. 55) at the parameters t (s must hold a spoke).
double subLength(const Work& w, const Sub& s, const double* t);

// Coordinate-direction search of the seed from the clamped start (with FanOptions'
// acceleration); returns the sweeps used.
int coordinateSearch(Work& w, const Sub& s, const FanOptions& o);

}  // namespace fan_detail
}  // namespace geodesic
