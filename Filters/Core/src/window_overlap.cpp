#include "window_overlap.h"

#include <algorithm>
#include <cmath>

namespace geodesic {
namespace {

// Relative difference below which two distances are a tie.
constexpr double kTie = 1e-13;

// Roots in (l, r) of a.at(x) = b.at(x), among at most two candidates of the
// quadratic obtained by squaring twice (spurious ones only add split points).
int crossings(const EdgeDistance& a, const EdgeDistance& b, double l, double r, double roots[2]) {
  // sqrt((x-p)^2 + h) - sqrt((x-q)^2 + k) = delta
  const double p = a.sx, q = b.sx, h = a.sy * a.sy, k = b.sy * b.sy;
  const double delta = b.sigma - a.sigma;
  const double m = 2 * (q - p);
  const double n = p * p - q * q + h - k - delta * delta;
  const double d2 = 4 * delta * delta;
  const double c2 = m * m - d2;
  const double c1 = 2 * m * n + 2 * d2 * q;
  const double c0 = n * n - d2 * (q * q + k);
  double candidates[2];
  int count = 0;
  const double scale = std::fabs(c1) + std::fabs(c2) * (std::fabs(l) + std::fabs(r));
  if (delta == 0) {
    // Equal sigmas: (x - p)^2 + h = (x - q)^2 + k is linear, m x + n = 0.
    // (Squared, it is a perfect square whose discriminant rounding can make
    // negative: the crossing was dropped, and the window that wins at the
    // overlap's middle took all of it, a shorter one's part included.)
    if (m != 0) candidates[count++] = -n / m;
  } else if (std::fabs(c2) * (std::fabs(l) + std::fabs(r)) <= 1e-12 * scale) {
    if (c1 != 0) candidates[count++] = -c0 / c1;
  } else {
    const double disc = c1 * c1 - 4 * c2 * c0;
    if (disc >= 0) {
      const double s = std::sqrt(disc);
      // Numerically stable pair of roots.
      const double t = -0.5 * (c1 + (c1 >= 0 ? s : -s));
      candidates[count++] = t / c2;
      if (t != 0) candidates[count++] = c0 / t;
    } else {
      // No real root, or a double root (or two close ones) that rounding
      // took below zero: split at the parabola's vertex, where such roots
      // lie; a split where the distances do not cross only adds a piece.
      candidates[count++] = -c1 / (2 * c2);
    }
  }
  int inside = 0;
  for (int i = 0; i < count; ++i) {
    if (std::isfinite(candidates[i]) && candidates[i] > l && candidates[i] < r) {
      roots[inside++] = candidates[i];
    }
  }
  if (inside == 2 && roots[0] > roots[1]) std::swap(roots[0], roots[1]);
  return inside;
}

// Cuts the beaten prefix and suffix of [lo, hi] given, for the pieces
// [cuts[i], cuts[i + 1]] of the overlap, whether this window is beaten there.
void cutEnds(double& lo, double& hi, const double* cuts, const bool* beaten, int pieces) {
  const double overlapLo = cuts[0], overlapHi = cuts[pieces];
  bool all = true;
  for (int i = 0; i < pieces; ++i) all = all && beaten[i];
  if (all && overlapLo == lo && overlapHi == hi) {
    lo = 1;
    hi = 0;  // beaten everywhere
    return;
  }
  double newLo = lo, newHi = hi;
  if (overlapLo == lo) {
    int i = 0;
    while (i < pieces && beaten[i]) ++i;
    newLo = cuts[i];
  }
  if (overlapHi == hi) {
    int i = pieces - 1;
    while (i >= 0 && beaten[i]) --i;
    newHi = cuts[i + 1];
  }
  lo = newLo;
  hi = newHi;
}

}  // namespace

double EdgeDistance::at(double x) const { return sigma + std::sqrt((x - sx) * (x - sx) + sy * sy); }

void resolveOverlap(const EdgeDistance& a, double& a0, double& a1, const EdgeDistance& b,
                    double& b0, double& b1) {
  const double l = std::max(a0, b0), r = std::min(a1, b1);
  if (!(l <= r)) return;
  double roots[2];
  const int n = l < r ? crossings(a, b, l, r, roots) : 0;
  double cuts[4] = {l, 0, 0, 0};
  for (int i = 0; i < n; ++i) cuts[1 + i] = roots[i];
  cuts[n + 1] = r;
  const int pieces = n + 1;
  bool aBeaten[3], bBeaten[3];
  for (int i = 0; i < pieces; ++i) {
    const double mid = 0.5 * (cuts[i] + cuts[i + 1]);
    const double fa = a.at(mid), fb = b.at(mid);
    aBeaten[i] = fa >= fb - kTie * fb;  // ties go to the window already there
    bBeaten[i] = !aBeaten[i];
  }
  cutEnds(a0, a1, cuts, aBeaten, pieces);
  cutEnds(b0, b1, cuts, bBeaten, pieces);
}

}  // namespace geodesic
