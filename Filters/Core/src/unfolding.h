// Planar unfolding helpers of the exact search (exact_geodesic.h): a window
// lives in its edge's frame, the edge from (0, 0) to (L, 0).
#pragma once

#include <algorithm>
#include <cmath>

#include "geodesic/vec3.h"

namespace geodesic {
namespace unfolding {

struct Vec2 {
  double x, y;
};

// Point q in the frame of the edge from p0 (at (0, 0)) to p1 (at (L, 0),
// L = |p1 - p0|), on the side y >= 0. From the vectors, not from the three
// distances: the height sqrt(|q p0|^2 - x^2) of a needle loses all but a few
// digits to cancellation (a height of 1e-7 L comes out wrong by 1e-9 L, and
// so do the distances unfolded across it), while the cross product gives it
// to rounding in the coordinates.
inline Vec2 placeAbove(const Vec3& q, const Vec3& p0, const Vec3& p1, double L) {
  const Vec3 axis = p1 - p0, u = q - p0;
  return {dot(u, axis) / L, norm(cross(axis, u)) / L};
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
