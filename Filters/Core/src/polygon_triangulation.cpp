// Ear clipping on the Newell plane (see polygon_triangulation.h for the
// method and its sources).
#include "geodesic/polygon_triangulation.h"

#include <cmath>

#include "geodesic/vec3.h"

namespace geodesic {

namespace {

// A corner is convex when the sine of its turn exceeds this: a corner
// collinear with its neighbours up to rounding is not an ear, so that no
// ear is a flat triangle (which the mesh builder would drop, cutting the
// polygon off from its neighbours along that edge).
constexpr double kMinSine = 1e-12;
// Ears whose quality is within this fraction of the best tie: the first
// corner of the polygon wins, whatever the last bits of the coordinates.
constexpr double kQualityTie = 1e-9;

struct Point2 {
  double x, y;
};

double cross2(const Point2& a, const Point2& b, const Point2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

class EarClipper {
 public:
  EarClipper(const double* points, const std::int64_t* ids, std::size_t n)
      : ids_(ids), n_(n), p3_(n), p2_(n), prev_(n), next_(n), quality_(n) {
    for (std::size_t i = 0; i < n; ++i) {
      const double* x = points + 3 * ids[i];
      p3_[i] = {x[0], x[1], x[2]};
    }
  }

  bool run(std::vector<std::int64_t>& triangles) {
    if (!project()) return false;
    for (std::size_t i = 0; i < n_; ++i) {
      prev_[i] = (i + n_ - 1) % n_;
      next_[i] = (i + 1) % n_;
    }
    for (std::size_t i = 0; i < n_; ++i) quality_[i] = earQuality(i);
    const std::size_t first = triangles.size();
    std::size_t head = 0;  // a corner still in the polygon
    for (std::size_t left = n_; left > 3; --left) {
      const std::size_t ear = bestEar(head, left);
      if (ear == n_) {
        triangles.resize(first);
        return false;
      }
      const std::size_t a = prev_[ear], c = next_[ear];
      triangles.insert(triangles.end(), {ids_[a], ids_[ear], ids_[c]});
      next_[a] = c;
      prev_[c] = a;
      head = a;
      quality_[a] = earQuality(a);
      quality_[c] = earQuality(c);
    }
    triangles.insert(triangles.end(), {ids_[prev_[head]], ids_[head], ids_[next_[head]]});
    return true;
  }

 private:
  // The corners in the plane through their centroid normal to Newell's
  // normal, in a basis (u, v) where the polygon winds counterclockwise.
  // False for a polygon of zero (or non-finite) area.
  bool project() {
    Vec3 centroid{0.0, 0.0, 0.0};
    for (const Vec3& x : p3_) centroid += x;
    centroid = centroid / static_cast<double>(n_);
    Vec3 normal{0.0, 0.0, 0.0};
    double perimeter2 = 0.0;
    for (std::size_t i = 0; i < n_; ++i) {
      const Vec3 a = p3_[i] - centroid, b = p3_[(i + 1) % n_] - centroid;
      normal += cross(a, b);
      perimeter2 += norm2(b - a);
    }
    const double length = norm(normal);  // twice the projected area
    if (!(length > kMinSine * perimeter2) || !std::isfinite(length)) return false;
    normal = normal / length;
    // u: normal to the normal, from the axis least aligned with it.
    const double ax = std::fabs(normal.x), ay = std::fabs(normal.y), az = std::fabs(normal.z);
    const Vec3 axis = ax <= ay && ax <= az ? Vec3{1.0, 0.0, 0.0}
                      : ay <= az           ? Vec3{0.0, 1.0, 0.0}
                                           : Vec3{0.0, 0.0, 1.0};
    Vec3 u = cross(axis, normal);
    u = u / norm(u);
    const Vec3 v = cross(normal, u);
    for (std::size_t i = 0; i < n_; ++i) {
      const Vec3 d = p3_[i] - centroid;
      p2_[i] = {dot(d, u), dot(d, v)};
    }
    return true;
  }

  // The quality of the ear at corner b (its 3D triangle's area over the sum
  // of its squared edges), or -1 when b is not an ear: not strictly convex
  // in the plane, or another corner in or on its triangle (a corner naming
  // the same point as one of the ear's, as where a polygon touches itself,
  // does not count).
  double earQuality(std::size_t b) const {
    const std::size_t a = prev_[b], c = next_[b];
    const Point2 &pa = p2_[a], &pb = p2_[b], &pc = p2_[c];
    const double turn = cross2(pa, pb, pc);
    const double ab = std::hypot(pb.x - pa.x, pb.y - pa.y), bc = std::hypot(pc.x - pb.x, pc.y - pb.y);
    if (!(turn > kMinSine * ab * bc)) return -1.0;
    for (std::size_t k = next_[c]; k != a; k = next_[k]) {
      if (ids_[k] == ids_[a] || ids_[k] == ids_[b] || ids_[k] == ids_[c]) continue;
      const Point2& p = p2_[k];
      if (cross2(pa, pb, p) >= 0.0 && cross2(pb, pc, p) >= 0.0 && cross2(pc, pa, p) >= 0.0) {
        return -1.0;
      }
    }
    const Vec3 e1 = p3_[b] - p3_[a], e2 = p3_[c] - p3_[b], e3 = p3_[a] - p3_[c];
    const double edges2 = norm2(e1) + norm2(e2) + norm2(e3);
    return edges2 > 0.0 ? norm(cross(e1, e2)) / edges2 : -1.0;
  }

  // The best ear of the `left` corners linked from `head` (n_ if none); of
  // ears that tie, the one with the smallest index in the polygon.
  std::size_t bestEar(std::size_t head, std::size_t left) const {
    double best = -1.0;
    std::size_t k = head;
    for (std::size_t i = 0; i < left; ++i, k = next_[k]) {
      if (quality_[k] > best) best = quality_[k];
    }
    if (!(best > 0.0)) return n_;
    std::size_t chosen = n_;
    k = head;
    for (std::size_t i = 0; i < left; ++i, k = next_[k]) {
      if (quality_[k] >= best * (1.0 - kQualityTie) && k < chosen) chosen = k;
    }
    return chosen;
  }

  const std::int64_t* ids_;
  std::size_t n_;
  std::vector<Vec3> p3_;
  std::vector<Point2> p2_;
  std::vector<std::size_t> prev_, next_;
  std::vector<double> quality_;
};

}  // namespace

bool earClipPolygon(const double* points, const std::int64_t* ids, std::size_t n,
                    std::vector<std::int64_t>& triangles) {
  if (n < 3) return false;
  if (n == 3) {
    triangles.insert(triangles.end(), {ids[0], ids[1], ids[2]});
    return true;
  }
  return EarClipper(points, ids, n).run(triangles);
}

PolygonTriangles triangulatePolygons(const double* points, std::int64_t numPoints,
                                     const std::int64_t* offsets, std::size_t numPolygons,
                                     const std::int64_t* connectivity) {
  PolygonTriangles out;
  out.triangles.reserve(3 * numPolygons);
  out.polygon.reserve(numPolygons);
  for (std::size_t p = 0; p < numPolygons; ++p) {
    const std::int64_t* ids = connectivity + offsets[p];
    const std::size_t n = static_cast<std::size_t>(offsets[p + 1] - offsets[p]);
    if (n < 3) {
      ++out.skipped;
      continue;
    }
    bool pointsExist = true;
    for (std::size_t k = 0; k < n && pointsExist; ++k) pointsExist = ids[k] >= 0 && ids[k] < numPoints;
    if (!pointsExist || !earClipPolygon(points, ids, n, out.triangles)) {
      if (pointsExist) ++out.fanned;
      for (std::size_t k = 1; k + 1 < n; ++k) {
        out.triangles.insert(out.triangles.end(), {ids[0], ids[k], ids[k + 1]});
      }
    }
    out.polygon.resize(out.triangles.size() / 3, static_cast<std::int64_t>(p));
  }
  return out;
}

}  // namespace geodesic
