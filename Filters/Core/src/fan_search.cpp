// Coordinate search of the fan minimizer (Eberly, "Geodesics on Triangle Meshes", Sections 3.4.2,
// 3.5 Search/GetLRoot, 4.3-4.5), with the two accelerations described in fan_minimizer.cpp.
#include <algorithm>
#include <cmath>
#include <limits>

#include "fan_minimizer_detail.h"

namespace geodesic {
namespace fan_detail {
namespace {

constexpr double kNeedle = 1e-8;  // sin^2 of the apex angle below which spokes count as parallel

}  // namespace

// L_{t_j} of eq. 56 at the parameters t.
double partial(const Work& w, const Sub& s, const double* t, int j) {
  const double tj = t[j];
  const Vec3 mj = w.d[j] * tj;
  const double at = w.a[j] * tj;
  double num0, len0, num1, len1;
  if (j == s.lo) {
    num0 = at - s.b0;
    len0 = norm(mj - s.delta0);
  } else {
    num0 = at - w.dn[j - 1] * t[j - 1];
    len0 = norm(mj - w.d[j - 1] * t[j - 1]);
  }
  if (j == s.hi - 1) {
    num1 = at - s.b1;
    len1 = norm(mj - s.delta1);
  } else {
    num1 = at - w.dn[j] * t[j + 1];
    len1 = norm(mj - w.d[j + 1] * t[j + 1]);
  }
  return segmentDerivative(num0, len0, w.len[j]) + segmentDerivative(num1, len1, w.len[j]);
}

namespace {

// Search: the minimum of L along coordinate j, by bisection on L_{t_j}.
void search(Work& w, const Sub& s, int j) {
  double& tj = w.t[j];
  const double save = tj;
  auto der = [&](double x) {
    tj = x;
    return partial(w, s, w.t, j);
  };
  if (w.g[j] > 0) {
    const double der0 = der(0.0);
    tj = der0 < 0 ? bisect(der, 0.0, save, w.iterations) : 0.0;
  } else {
    const double der1 = der(1.0);
    tj = der1 > 0 ? bisect(der, save, 1.0, w.iterations) : 1.0;
  }
}

}  // namespace

double subLength(const Work& w, const Sub& s, const double* t) {
  const int last = s.hi - 1;
  double length = norm(w.d[s.lo] * t[s.lo] - s.delta0) + norm(w.d[last] * t[last] - s.delta1);
  for (int j = s.lo; j < last; ++j) length += norm(w.d[j + 1] * t[j + 1] - w.d[j] * t[j]);
  return length;
}

namespace {

double projectedNorm(const Sub& s, const double* t, const double* g) {
  double sum = 0;
  for (int j = s.lo; j < s.hi; ++j) sum += projected(t[j], g[j]) * projected(t[j], g[j]);
  return std::sqrt(sum);
}

// Projected Newton step on the free parameters with the tridiagonal Hessian of eqs. 57-58,
// solved by the Thomas algorithm; a parameter held at a bound decouples its neighbours.
// Backtracking accepts a shorter path, or, where L is flat to rounding, a smaller projected
// gradient. Returns false when no step was taken.
bool newtonStep(Work& w, const Sub& s, double& length) {
  const int lo = s.lo, last = s.hi - 1;
  auto isFree = [&](int j) { return projected(w.t[j], w.g[j]) != 0 || w.g[j] == 0; };
  std::fill(w.hd + lo, w.hd + s.hi, 0.0);
  const double l0 = norm(w.d[lo] * w.t[lo] - s.delta0), l1 = norm(w.d[last] * w.t[last] - s.delta1);
  if (l0 > 0) w.hd[lo] += s.s0 / (l0 * l0 * l0);  // e_0
  if (l1 > 0) w.hd[last] += s.s1 / (l1 * l1 * l1);  // e_1
  for (int j = lo; j < last; ++j) {
    const double l = norm(w.d[j + 1] * w.t[j + 1] - w.d[j] * w.t[j]);
    const double f = l > 0 ? w.sigma[j] / (l * l * l) : 0.0;  // f_j
    w.hd[j] += f * w.t[j + 1] * w.t[j + 1];
    w.hd[j + 1] += f * w.t[j] * w.t[j];
    w.ho[j] = -f * w.t[j] * w.t[j + 1];
  }
  for (int j = lo; j <= last; ++j) {  // forward elimination: hd = pivots, p = reduced rhs
    w.p[j] = 0;
    if (!isFree(j)) continue;
    double diag = w.hd[j], rhs = -w.g[j];
    if (j > lo && isFree(j - 1)) {
      const double m = w.ho[j - 1] / w.hd[j - 1];
      diag -= m * w.ho[j - 1];
      rhs -= m * w.p[j - 1];
    }
    if (!(diag > 0) || !std::isfinite(diag)) return false;
    w.hd[j] = diag;
    w.p[j] = rhs;
  }
  for (int j = last; j >= lo; --j) {  // back substitution
    if (!isFree(j)) continue;
    w.p[j] = (w.p[j] - (j < last && isFree(j + 1) ? w.ho[j] * w.p[j + 1] : 0.0)) / w.hd[j];
  }
  const double gnorm = projectedNorm(s, w.t, w.g);
  double alpha = 1;
  for (int k = 0; k < 40; ++k, alpha *= 0.5) {
    bool moved = false;
    for (int j = lo; j <= last; ++j) {
      w.tt[j] = std::clamp(w.t[j] + alpha * w.p[j], 0.0, 1.0);
      moved = moved || w.tt[j] != w.t[j];
    }
    if (!moved) return false;
    const double trial = subLength(w, s, w.tt);
    bool accept = trial < length;
    if (!accept && trial <= length * (1 + 4 * std::numeric_limits<double>::epsilon())) {
      for (int j = lo; j <= last; ++j) w.hd[j] = partial(w, s, w.tt, j);  // pivots not needed
      accept = projectedNorm(s, w.tt, w.hd) < gnorm;
    }
    if (!accept) continue;
    std::copy(w.tt + lo, w.tt + s.hi, w.t + lo);
    for (int j = lo; j <= last; ++j) w.g[j] = partial(w, s, w.t, j);
    length = trial;
    return true;
  }
  return false;
}

// A run [i0, i1] of nearly parallel spokes (needle triangles between them) makes L almost
// kinked along t_k |D_k| = const: single coordinates cannot leave the kink and Newton sees no
// curvature across it. Move the run's points along their rays by the same distance instead.
void runSearch(Work& w, const Sub& s, int i0, int i1) {
  // d/ds L when M_k moves by s along E_k for k in [i0, i1]: the segments inside the run change
  // by (E_{k+1} - E_k) only, so their kinks do not count.
  auto derivative = [&]() {
    auto point = [&](int k) { return w.d[k] * w.t[k]; };
    auto term = [](const Vec3& rate, const Vec3& seg, double bound) {
      const double l = norm(seg);
      return l > 0 ? std::clamp(dot(rate, seg) / l, -bound, bound) : bound;
    };
    const Vec3 e0 = w.d[i0] / w.len[i0], e1 = w.d[i1] / w.len[i1];
    double sum = term(e0, point(i0) - (i0 == s.lo ? s.delta0 : point(i0 - 1)), 1.0) +
                 term(e1, point(i1) - (i1 == s.hi - 1 ? s.delta1 : point(i1 + 1)), 1.0);
    for (int k = i0; k < i1; ++k) {
      const Vec3 rate = w.d[k + 1] / w.len[k + 1] - w.d[k] / w.len[k];
      sum += term(rate, point(k + 1) - point(k), norm(rate));
    }
    return sum;
  };
  double smin = -std::numeric_limits<double>::infinity(), smax = -smin;
  for (int k = i0; k <= i1; ++k) {
    w.tt[k] = w.t[k];
    smin = std::max(smin, -w.t[k] * w.len[k]);
    smax = std::min(smax, (1 - w.t[k]) * w.len[k]);
  }
  auto moveTo = [&](double sv) {
    for (int k = i0; k <= i1; ++k) w.t[k] = std::clamp(w.tt[k] + sv / w.len[k], 0.0, 1.0);
    return derivative();
  };
  const double der = derivative();
  double target = 0;
  if (der > 0 && smin < 0) {
    target = moveTo(smin) < 0 ? bisect(moveTo, smin, 0.0, w.iterations) : smin;
  } else if (der < 0 && smax > 0) {
    target = moveTo(smax) > 0 ? bisect(moveTo, 0.0, smax, w.iterations) : smax;
  }
  moveTo(target);
  for (int k = std::max(s.lo, i0 - 1); k <= std::min(s.hi - 1, i1 + 1); ++k) {
    w.g[k] = partial(w, s, w.t, k);
  }
}

}  // namespace

int coordinateSearch(Work& w, const Sub& s, const FanOptions& o) {
  for (int j = s.lo; j < s.hi; ++j) {
    w.g[j] = partial(w, s, w.t, j);
    w.prev[j] = 0.0;
  }
  double length = 0;  // L of the sub-fan, refreshed before each Newton step
  int sweeps = 0;
  while (sweeps < o.maxCoordinateSweeps) {
    double dt2 = 0;
    for (int j = s.lo; j < s.hi; ++j) dt2 += (w.t[j] - w.prev[j]) * (w.t[j] - w.prev[j]);
    if (projectedNorm(s, w.t, w.g) < o.gradientEpsilon || std::sqrt(dt2) < o.differenceEpsilon) {
      break;
    }
    std::copy(w.t + s.lo, w.t + s.hi, w.prev + s.lo);
    for (int j = s.lo; j < s.hi; ++j) {
      if (projected(w.t[j], w.g[j]) == 0) continue;
      search(w, s, j);
      // Only the two segments at M_j changed: refresh the three affected partials.
      for (int k = std::max(s.lo, j - 1); k <= std::min(s.hi - 1, j + 1); ++k) {
        w.g[k] = partial(w, s, w.t, k);
      }
    }
    for (int i0 = s.lo; i0 + 1 < s.hi;) {
      int i1 = i0;
      while (i1 + 1 < s.hi && w.w[i1 + 1] < kNeedle && w.c[i1 + 1] > 0) ++i1;
      if (i1 > i0) runSearch(w, s, i0, i1);
      i0 = i1 + 1;
    }
    if (o.newtonAcceleration) {
      length = subLength(w, s, w.t);
      newtonStep(w, s, length);
    }
    ++sweeps;
  }
  return sweeps;
}

}  // namespace fan_detail
}  // namespace geodesic
