// Planar unfolding helpers of the exact search (exact_geodesic.h): a window
// lives in its edge's frame, the edge from (0, 0) to (L, 0).
#pragma once

#include <algorithm>
#include <cmath>

namespace geodesic {
namespace unfolding {

struct Vec2 {
  double x, y;
};

// The point at distance d0 from (0, 0) and d1 from (L, 0), with y >= 0.
inline Vec2 placeAbove(double d0, double d1, double L) {
  const double x = (d0 * d0 - d1 * d1 + L * L) / (2 * L);
  const double y2 = d0 * d0 - x * x;
  return {x, y2 > 0 ? std::sqrt(y2) : 0.0};
}

inline double length2(double x, double y) { return std::sqrt(x * x + y * y); }

// Where the line from the source image (sx, sy) through (x, 0) crosses the
// segment q0 -> q1, as a fraction of the segment.
inline double rayCrossing(double sx, double sy, double x, const Vec2& q0, const Vec2& q1) {
  const double dx = x - sx, dy = -sy;
  const double c0 = dx * (q0.y - sy) - dy * (q0.x - sx);
  const double c1 = dx * (q1.y - sy) - dy * (q1.x - sx);
  const double den = c0 - c1;
  const double u = den != 0 ? c0 / den : 0.5;
  return std::min(1.0, std::max(0.0, u));
}

}  // namespace unfolding
}  // namespace geodesic
