// Shortest path through a fan of triangles: Eberly, "Geodesics on Triangle Meshes",
// Sections 2-4 (see fan_minimizer.h for the problem statement).
//
// The seed's pseudocode has typos; this file follows its equations instead:
//  - Sec. 2.4 GetPath: the L'(1) <= 0 branch misses "tmin = 1; return" (it falls through into
//    the bisection). The text also says "root to L(t) = 0" for L'(t) = 0.
//  - Sec. 3.5 GetPath: the mHMin >= 0 branch misses "return"; "lmin = L(rkTMin)" is L(tmin)
//    (also in 4.3 and 4.4).
//  - Sec. 3.5 L(t) drops the middle term |t0 D0 - t1 D1| (diffM) from the sum (eq. 13).
//  - Sec. 3.5 ComputeLargestInitialDecrease: E1 = mD1 * invD0Length must use invD1Length;
//    LDer uses diff0/diffM without computing them (eqs. 14-15).
//  - Sec. 4.3: "mD1DotD1 = Dot(mD0,mD1)" is D0.D1 and "E0XiI = Dot(E2,XiI)" is E2.Xi1.
//    Sec. 4.4: prevtmin is a Vector4, not a Vector3.
//  - Sec. 4.5: the rootP branch evaluates diff with rootM (must be rootP); sqrt(fArg) is
//    sqrt(arg); abs is fabs; the O(N^2) update of U is done here as a forward product.
//  - Sec. 4 text: l0 = |t0 D0 - Delta0| (not Delta1); L_{t_{n-2}} uses b1 (not b_{n-2});
//    the last term of eq. 57 is over lambda^3 (not lambda^2).
//  - Example 2.3: Delta1 = P1 - A = (-1, 2, 0), not (2, -1, 0) (b1 = -1, c1 = 5 as stated).
//    Example 3.1: M1 = t1 B1 = (1/4, 1/2, 0), not (1/4, 1/3, 0).
//
// Root of g_i'(r) = (r - c)/|E_{i-1} - r E_i| + g = 0 (eqs. 50, 68, 72, 84, 87): the equation
// forces sign(r - c) = -sign(g), so the true root is r = c - g sqrt((1 - c^2)/(1 - g^2)) and the
// "+" root is the extraneous one created by squaring. Both are tried, as in the paper, and the
// positive one with the smaller |g_i'| wins. When 1 - g^2 is tiny (a needle triangle next to
// P1, or rounding) the closed form divides by ~0, so a safeguarded bisection on g_i' is used.
//
// Beyond the seed (both in fan_search.cpp): the coordinate search converges linearly, slowly on
// long fans (the Hessian is a weighted path Laplacian, Sec. 4.2), and it stalls where L is almost
// kinked: in the valley t_k |D_k| = t_{k+1} |D_{k+1}| of a needle triangle between two spokes.
//  - A run of nearly parallel spokes is also searched along the direction that moves all its
//    points by the same distance along their rays.
//  - With FanOptions::newtonAcceleration, each sweep is followed by a projected Newton step with
//    the seed's tridiagonal Hessian (eqs. 57-58, positive definite by Sec. 4.2; the Hessian-based
//    directions of Sec. 3.4.2), safeguarded by backtracking. Sweeps drop from ~140 to ~2 on
//    typical fans.
#include "geodesic/fan_minimizer.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fan_minimizer_detail.h"

namespace geodesic {
namespace {

using fan_detail::bisect;
using fan_detail::coordinateSearch;
using fan_detail::segmentDerivative;
using fan_detail::subLength;
using fan_detail::Sub;
using fan_detail::Work;

constexpr double kShortenedRelEps = 1e-14;  // relative margin for FanSolution::shortened
constexpr double kDegenerateRel = 1e-12;    // shorter lengths (relative to the fan) count as 0
constexpr double kClosedFormMinDenom = 1e-6;  // 1 - g^2 below this: bisection, not eq. 87
constexpr double kMaxRatio = 1e6;  // cap of a ratio r_i when g_i' < 0 up to there (g ~ -1)

// Fills w and the full-range sub-fan; false for degenerate input (non-finite coordinates,
// zero-length spokes or Delta), where the path through A cannot be improved.
bool prepare(const FanProblem& fan, Work& w, Sub& s, int iterations) {
  const int n = static_cast<int>(fan.spokes.size());
  s.lo = 0;
  s.hi = n;
  s.delta0 = fan.p0 - fan.apex;
  s.delta1 = fan.p1 - fan.apex;
  s.len0 = norm(s.delta0);
  s.len1 = norm(s.delta1);
  w.iterations = std::max(1, iterations);
  w.d.resize(n);
  w.buf.assign(15 * static_cast<size_t>(n), 0.0);
  double* p = w.buf.data();
  for (double** q : {&w.len, &w.a, &w.dn, &w.c, &w.w, &w.t, &w.g, &w.u, &w.r, &w.prev, &w.sigma,
                     &w.hd, &w.ho, &w.p, &w.tt}) {
    *q = p;
    p += n;
  }
  double scale = std::max(s.len0, s.len1);
  for (int i = 0; i < n; ++i) {
    w.d[i] = fan.spokes[i] - fan.apex;
    w.a[i] = norm2(w.d[i]);
    w.len[i] = std::sqrt(w.a[i]);
    scale = std::max(scale, w.len[i]);
  }
  if (!std::isfinite(scale) || !isFinite(fan.apex) || !(scale > 0)) return false;
  const double tiny = kDegenerateRel * scale;
  if (!(s.len0 > tiny && s.len1 > tiny)) return false;
  for (int i = 0; i < n; ++i) {
    if (!(w.len[i] > tiny)) return false;
    if (i + 1 < n) w.dn[i] = dot(w.d[i], w.d[i + 1]);
    if (i > 0) {
      // From unit vectors: 1 - c^2 as a cross product stays accurate for needle triangles.
      const Vec3 e0 = w.d[i - 1] / w.len[i - 1], e1 = w.d[i] / w.len[i];
      w.c[i] = dot(e0, e1);
      w.w[i] = norm2(cross(e0, e1));
      w.sigma[i - 1] = norm2(cross(w.d[i - 1], w.d[i]));
    }
  }
  s.b0 = dot(w.d[0], s.delta0);
  s.b1 = dot(w.d[n - 1], s.delta1);
  s.s0 = norm2(cross(w.d[0], s.delta0));
  s.s1 = norm2(cross(w.d[n - 1], s.delta1));
  return true;
}

// g_i'(r) = (r - c)/sqrt((r - c)^2 + w) + g (eqs. 65-66, 76-77); 0 at the kink of a flat triangle.
inline double ratioDerivative(double r, double c, double w, double g) {
  const double x = r - c;
  const double q = std::sqrt(x * x + w);
  return q > 0 ? x / q + g : 0.0;
}

// The r > 0 with g_i'(r) = 0, given g_i'(0) = g - c < 0 (Sec. 4.1).
double ratioRoot(double c, double w, double g, int iterations) {
  const double den = 1 - g * g;
  if (den > kClosedFormMinDenom) {
    const double root = std::sqrt(w / den);
    double best = -1, bestAbs = std::numeric_limits<double>::infinity();
    for (const double r : {c - g * root, c + g * root}) {
      if (!(r > 0)) continue;
      const double der = std::fabs((r - c) + g * std::sqrt((r - c) * (r - c) + w));
      if (der < bestAbs) {
        bestAbs = der;
        best = r;
      }
    }
    if (best > 0) return best;
  }
  // Safeguarded bisection: bracket by doubling, capped where g ~ -1 pushes the root to infinity.
  double r0 = 0, r1 = std::max(c, 0.0) + 1;
  double der1 = ratioDerivative(r1, c, w, g);
  while (der1 < 0 && r1 < kMaxRatio) {
    r0 = r1;
    r1 *= 2;
    der1 = ratioDerivative(r1, c, w, g);
  }
  if (!(der1 > 0)) return r1;
  return bisect([&](double r) { return ratioDerivative(r, c, w, g); }, r0, r1, iterations);
}

// ComputeLargestInitialDecrease (Sec. 4.5): backward recursion over the ratios r_i. Returns
// H_min and leaves the unit direction in w.u (zeros when H_min >= 0).
double largestDecrease(Work& w, const Sub& s) {
  const int lo = s.lo, hi = s.hi;
  std::fill(w.u + lo, w.u + hi, 0.0);
  double gr = -s.b1 / (w.len[hi - 1] * s.len1);  // -E_{N-1} . Xi1
  for (int i = hi - 1; i > lo; --i) {
    const double c = w.c[i], ww = w.w[i];
    // g_i'(0) >= 0: g_i increases on r >= 0, so H cannot be negative on its domain.
    if (!(gr - c < 0)) return 0.0;
    const double r = ratioRoot(c, ww, gr, w.iterations);
    w.r[i] = r;
    gr = std::sqrt((r - c) * (r - c) + ww) + gr * r;  // g_i(r_i)
  }
  double h = gr - s.b0 / (w.len[lo] * s.len0);  // minus E_0 . Xi0
  if (!std::isfinite(h)) h = 0.0;
  if (!(h < 0)) return h;
  // u_i = (1/|D_i|) r_1 ... r_i, rescaled on the way so that long fans cannot overflow.
  w.u[lo] = 1 / w.len[lo];
  for (int i = lo + 1; i < hi; ++i) {
    w.u[i] = w.u[i - 1] * w.r[i] * w.len[i - 1] / w.len[i];
    if (w.u[i] > 1e150) {
      for (int k = lo; k <= i; ++k) w.u[k] *= 1e-150;
    }
  }
  double n2 = 0;
  for (int i = lo; i < hi; ++i) n2 += w.u[i] * w.u[i];
  const double inv = 1 / std::sqrt(n2);
  for (int i = lo; i < hi; ++i) w.u[i] *= inv;
  return h;
}

// F'(s) of eq. 60 along the ray t = s U; mid is the constant sum of |u_i D_i - u_{i+1} D_{i+1}|.
double rayDerivative(const Work& w, const Sub& s, double sv, double mid) {
  const int lo = s.lo, last = s.hi - 1;
  const double u0 = w.u[lo], u1 = w.u[last];
  return mid +
         segmentDerivative(u0 * (w.a[lo] * u0 * sv - s.b0), norm(w.d[lo] * (sv * u0) - s.delta0),
                           u0 * w.len[lo]) +
         segmentDerivative(u1 * (w.a[last] * u1 * sv - s.b1),
                           norm(w.d[last] * (sv * u1) - s.delta1), u1 * w.len[last]);
}

// ClampToDomain: the minimum of L on the ray s U, or where the ray leaves [0, 1]^n.
void clampToDomain(Work& w, const Sub& s) {
  int imax = s.lo;
  double mid = 0;
  for (int i = s.lo; i < s.hi; ++i) {
    if (w.u[i] > w.u[imax]) imax = i;
    if (i + 1 < s.hi) mid += norm(w.d[i] * w.u[i] - w.d[i + 1] * w.u[i + 1]);
  }
  const double smax = 1 / w.u[imax];
  double root = smax;
  if (rayDerivative(w, s, smax, mid) > 0) {
    // F'(0) < 0 (it has the sign of H_min) and F'(smax) > 0: bisect.
    root = bisect([&](double sv) { return rayDerivative(w, s, sv, mid); }, 0.0, smax,
                  w.iterations);
  }
  for (int i = s.lo; i < s.hi; ++i) w.t[i] = std::min(1.0, root * w.u[i]);
  if (root == smax) w.t[imax] = 1.0;
}

// Sections 3-4 on one sub-fan, with the recursion at a parameter clamped to 1 (Example 3.3):
// the path then passes through B_j and the two sides are independent smaller fans.
double solve(Work& w, const Sub& s, const FanOptions& o, int& sweeps) {
  if (s.lo >= s.hi) return 0.0;
  const double h = largestDecrease(w, s);
  if (!(h < 0)) {
    std::fill(w.t + s.lo, w.t + s.hi, 0.0);
    return h;
  }
  clampToDomain(w, s);
  sweeps += coordinateSearch(w, s, o);
  for (int j = s.lo; j < s.hi; ++j) {
    if (w.t[j] != 1.0) continue;
    const bool hasLeft = j > s.lo, hasRight = j + 1 < s.hi;
    const Sub left{s.lo, j, s.delta0, w.d[j], s.len0, w.len[j],
                   s.b0, hasLeft ? w.dn[j - 1] : 0.0, s.s0, hasLeft ? w.sigma[j - 1] : 0.0};
    const Sub right{j + 1, s.hi, w.d[j], s.delta1, w.len[j], s.len1,
                    hasRight ? w.dn[j] : 0.0, s.b1, hasRight ? w.sigma[j] : 0.0, s.s1};
    // The sub-fans restart from the path through A. With few (or no) coordinate sweeps, a
    // sub-fan's result can be longer than the parameters that led here, which are then kept:
    // otherwise the fan could end longer than the path through A that it was to shorten.
    const std::vector<double> before(w.t, w.t + s.hi);
    for (const Sub& sub : {left, right}) {
      if (sub.lo >= sub.hi) continue;
      solve(w, sub, o, sweeps);
      if (subLength(w, sub, w.t) > subLength(w, sub, before.data())) {
        std::copy(before.begin() + sub.lo, before.begin() + sub.hi, w.t + sub.lo);
      }
    }
    break;
  }
  return h;
}

// One triangle: the path P0 P1 replaces P0 A P1. Reported as the relative length change,
// negative when the segment is shorter (the analogue of H_min, which has no parameter here).
double segmentDecrease(const FanProblem& fan, double l0) {
  const double change = (distance(fan.p0, fan.p1) - l0) / l0;
  return std::isfinite(change) ? change : 0.0;
}

}  // namespace

double minimizeOverEdge(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b,
                        int bisectionIterations) {
  const Vec3 d = b - a, delta0 = p0 - a, delta1 = p1 - a;
  const double dd = norm2(d), len = std::sqrt(dd), b0 = dot(d, delta0), b1 = dot(d, delta1);
  const double tiny = kDegenerateRel * std::max({len, norm(delta0), norm(delta1)});
  if (!std::isfinite(tiny) || !(len > tiny) || !(norm(delta0) > tiny) ||
      !(norm(delta1) > tiny)) {
    return 0.0;
  }
  // L'(t) of eq. 4, with the lengths taken from the vectors (no cancellation in a t^2 - 2 b t + c).
  auto der = [&](double s) {
    const Vec3 m = d * s;
    return segmentDerivative(dd * s - b0, norm(m - delta0), len) +
           segmentDerivative(dd * s - b1, norm(m - delta1), len);
  };
  if (!(der(0.0) < 0)) return 0.0;
  if (!(der(1.0) > 0)) return 1.0;
  return bisect(der, 0.0, 1.0, std::max(1, bisectionIterations));
}

double fanLength(const FanProblem& fan, const std::vector<double>& t) {
  const size_t n = fan.spokes.size();
  if (t.size() != n) return std::numeric_limits<double>::quiet_NaN();
  const Vec3 delta0 = fan.p0 - fan.apex, delta1 = fan.p1 - fan.apex;
  if (n == 0) return norm(delta1 - delta0);
  Vec3 m = (fan.spokes[0] - fan.apex) * t[0];
  double length = norm(m - delta0);
  for (size_t i = 1; i < n; ++i) {
    const Vec3 next = (fan.spokes[i] - fan.apex) * t[i];
    length += norm(next - m);
    m = next;
  }
  return length + norm(m - delta1);
}

FanSolution minimizeFan(const FanProblem& fan, const FanOptions& options) {
  FanSolution sol;
  const size_t n = fan.spokes.size();
  const double l0 = norm(fan.p0 - fan.apex) + norm(fan.p1 - fan.apex);
  sol.t.assign(n, 0.0);
  sol.length = l0;
  if (n == 0) {
    sol.length = distance(fan.p0, fan.p1);
    sol.initialDecrease = segmentDecrease(fan, l0);
    sol.shortened = sol.length < l0 - kShortenedRelEps * l0;
    return sol;
  }
  Work w;
  Sub s;
  if (!prepare(fan, w, s, options.bisectionIterations)) return sol;  // degenerate: no change
  int sweeps = 0;
  sol.initialDecrease = solve(w, s, options, sweeps);
  sol.sweeps = sweeps;
  if (!(sol.initialDecrease < 0)) return sol;
  sol.t.assign(w.t, w.t + n);
  sol.length = fanLength(fan, sol.t);
  // Rounding guard: the result is never longer than the path through A.
  if (!(sol.length <= l0)) {
    std::fill(sol.t.begin(), sol.t.end(), 0.0);
    sol.length = l0;
  }
  sol.shortened = sol.length < l0 - kShortenedRelEps * l0;
  return sol;
}

double largestInitialDecrease(const FanProblem& fan, std::vector<double>* u) {
  const size_t n = fan.spokes.size();
  if (u != nullptr) u->assign(n, 0.0);
  if (n == 0) return segmentDecrease(fan, norm(fan.p0 - fan.apex) + norm(fan.p1 - fan.apex));
  Work w;
  Sub s;
  if (!prepare(fan, w, s, 60)) return 0.0;
  const double h = largestDecrease(w, s);
  if (u != nullptr && h < 0) u->assign(w.u, w.u + n);
  return h;
}

}  // namespace geodesic

