#include "exact_geodesic.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "edge_faces.h"
#include "window_overlap.h"

namespace geodesic {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTwoPi = 6.283185307179586;
// A vertex whose angle sum exceeds 2 pi by more than this is a saddle. Below
// it the shadow behind the vertex is narrower than 1e-11 rad: the distances
// found there are longer than exact by at most 1e-11 of their length.
constexpr double kSaddleExcess = 1e-11;
// The certificate's margin: windows whose lower bound is within this fraction
// of the best length found are not explored (so the result is proven
// shortest to this relative precision).
constexpr double kCertifyMargin = 1e-12;
// Relative slack of the trimming test (beaten by more than rounding).
constexpr double kTrimSlack = 1e-13;

struct Vec2 {
  double x, y;
};

// The point at distance d0 from (0, 0) and d1 from (L, 0), with y >= 0.
Vec2 placeAbove(double d0, double d1, double L) {
  const double x = (d0 * d0 - d1 * d1 + L * L) / (2 * L);
  const double y2 = d0 * d0 - x * x;
  return {x, y2 > 0 ? std::sqrt(y2) : 0.0};
}

double length2(double x, double y) { return std::sqrt(x * x + y * y); }

// Where the line from the source image (sx, sy) through (x, 0) crosses the
// segment q0 -> q1, as a fraction of the segment.
double rayCrossing(double sx, double sy, double x, const Vec2& q0, const Vec2& q1) {
  const double dx = x - sx, dy = -sy;
  const double c0 = dx * (q0.y - sy) - dy * (q0.x - sx);
  const double c1 = dx * (q1.y - sy) - dy * (q1.x - sx);
  const double den = c0 - c1;
  const double u = den != 0 ? c0 / den : 0.5;
  return std::min(1.0, std::max(0.0, u));
}

}  // namespace

ExactGeodesicSearch::ExactGeodesicSearch(const TriangleMesh& mesh) : mesh_(mesh) {}

std::size_t ExactGeodesicSearch::memoryBytes() const {
  return peakBytes_ + pseudoSource_.capacity() +
         (vertexDistance_.capacity() + emittedDistance_.capacity()) * sizeof(double) +
         vertexOrigin_.capacity() * sizeof(Origin) + touched_.capacity() * sizeof(int) +
         edgeHead_.capacity() * sizeof(int) + edgeStamp_.capacity() * sizeof(std::uint32_t);
}

void ExactGeodesicSearch::classifyVertices() {
  const int n = mesh_.numVertices();
  pseudoSource_.assign(n, 0);
  std::vector<double> angle(n, 0.0);
  for (int f = 0; f < mesh_.numFaces(); ++f) {
    const auto& fv = mesh_.faceVertices(f);
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = mesh_.position(fv[k]);
      const Vec3 a = mesh_.position(fv[(k + 1) % 3]) - p;
      const Vec3 b = mesh_.position(fv[(k + 2) % 3]) - p;
      angle[fv[k]] += std::atan2(norm(cross(a, b)), dot(a, b));
      if (mesh_.isCutEdge(mesh_.faceEdge(f, k))) {
        pseudoSource_[fv[k]] = kOtherPseudoSource;
        pseudoSource_[fv[(k + 1) % 3]] = kOtherPseudoSource;
      }
    }
  }
  for (int v = 0; v < n; ++v) {
    if (pseudoSource_[v] || mesh_.vertexFace(v) == TriangleMesh::kNone) continue;
    const bool saddle = angle[v] > kTwoPi + kSaddleExcess;
    // No cut edge at v: walk its fan; fewer faces than incident means several
    // fans meet at v (a path can pass from one to another through v).
    const int start = mesh_.vertexFace(v);
    const int incident = mesh_.incidentEnd(v) - mesh_.incidentBegin(v);
    int f = start, entered = TriangleMesh::kNone, count = 0;
    do {
      ++count;
      const int c = mesh_.cornerOf(f, v);
      const int k = mesh_.faceEdge(f, c) != entered ? c : (c + 2) % 3;
      entered = mesh_.faceEdge(f, k);
      f = mesh_.faceAcross(f, k);
    } while (f != TriangleMesh::kNone && f != start && count <= incident);
    if (count != incident) {
      pseudoSource_[v] = kOtherPseudoSource;
    } else if (saddle) {
      pseudoSource_[v] = kSaddle;
    }
  }
  edgeLength_.resize(mesh_.numEdges());
  for (int e = 0; e < mesh_.numEdges(); ++e) {
    const auto& ev = mesh_.edgeVertices(e);
    edgeLength_[e] = distance(mesh_.position(ev[0]), mesh_.position(ev[1]));
  }
  classified_ = true;
}

void ExactGeodesicSearch::reset(const SurfacePoint& source, const SurfacePoint& target,
                                double upperBound) {
  const int n = mesh_.numVertices();
  if (static_cast<int>(vertexDistance_.size()) != n) {
    vertexDistance_.assign(n, kInf);
    emittedDistance_.assign(n, kInf);
    vertexOrigin_.assign(n, Origin());
    touched_.clear();
  }
  for (int v : touched_) {
    vertexDistance_[v] = kInf;
    emittedDistance_[v] = kInf;
  }
  touched_.clear();
  if (static_cast<int>(edgeHead_.size()) != mesh_.numEdges()) {
    edgeHead_.assign(mesh_.numEdges(), -1);
    edgeStamp_.assign(mesh_.numEdges(), 0);
    generation_ = 0;
  }
  if (++generation_ == 0) {  // wrapped: clear the stamps
    std::fill(edgeStamp_.begin(), edgeStamp_.end(), 0);
    generation_ = 1;
  }
  windows_.clear();
  heap_.clear();
  source_ = source;
  target_ = target;
  targetPosition_ = positionOf(mesh_, target);
  targetVertex_ = TriangleMesh::kNone;
  targetEdge_ = TriangleMesh::kNone;
  targetFaces_.clear();
  switch (target.kind) {
    case SurfacePoint::Kind::Vertex:
      targetVertex_ = target.id;
      for (int i = mesh_.incidentBegin(target.id); i < mesh_.incidentEnd(target.id); ++i) {
        targetFaces_.push_back(mesh_.incidentFace(i));
      }
      break;
    case SurfacePoint::Kind::Edge: {
      targetEdge_ = target.id;
      const auto& ev = mesh_.edgeVertices(target.id);
      targetX_ = target.edgeT() * distance(mesh_.position(ev[0]), mesh_.position(ev[1]));
      anyFaceOfEdge(mesh_, target.id, [&](int f) {
        targetFaces_.push_back(f);
        return false;
      });
      break;
    }
    case SurfacePoint::Kind::Face:
      targetFaces_.push_back(target.id);
      break;
  }
  best_ = upperBound;
  pruneBound_ = best_ * (1 - kCertifyMargin);
  bestOrigin_ = Origin();
  bestFound_ = false;
}

void ExactGeodesicSearch::push(double key, int id) {
  heap_.push_back({key, id});
  std::push_heap(heap_.begin(), heap_.end());
}

bool ExactGeodesicSearch::offerTarget(double d, const Origin& origin) {
  if (!(d < best_)) return false;
  best_ = d;
  pruneBound_ = best_ * (1 - kCertifyMargin);
  bestOrigin_ = origin;
  bestFound_ = true;
  return true;
}

bool ExactGeodesicSearch::offerVertex(int v, double d, const Origin& origin) {
  if (!(d < vertexDistance_[v])) return false;
  if (vertexDistance_[v] == kInf) touched_.push_back(v);
  vertexDistance_[v] = d;
  vertexOrigin_[v] = origin;
  if (v == targetVertex_) offerTarget(d, origin);
  if (pseudoSource_[v]) {
    const double key = d + distance(mesh_.position(v), targetPosition_);
    if (key < pruneBound_) push(key, -1 - v);
  }
  return true;
}

void ExactGeodesicSearch::emit(int f, const Vec3& p, const SurfacePoint& where, double sigma,
                               int emitter) {
  const auto& fv = mesh_.faceVertices(f);
  const Origin direct{-1, 0, emitter};
  for (int k = 0; k < 3; ++k) {
    if (where.kind == SurfacePoint::Kind::Vertex && where.id == fv[k]) continue;
    offerVertex(fv[k], sigma + distance(p, mesh_.position(fv[k])), direct);
  }
  if (std::find(targetFaces_.begin(), targetFaces_.end(), f) != targetFaces_.end()) {
    offerTarget(sigma + distance(p, targetPosition_), direct);
  }
  for (int k = 0; k < 3; ++k) {
    const int e = mesh_.faceEdge(f, k);
    const auto& ev = mesh_.edgeVertices(e);
    if (where.kind == SurfacePoint::Kind::Edge && where.id == e) continue;
    if (where.kind == SurfacePoint::Kind::Vertex && (where.id == ev[0] || where.id == ev[1])) {
      continue;
    }
    const Vec3& p0 = mesh_.position(ev[0]);
    const Vec3& p1 = mesh_.position(ev[1]);
    const double L = distance(p0, p1);
    const Vec2 s = placeAbove(distance(p, p0), distance(p, p1), L);
    if (!(s.y > 0)) continue;  // p lies on the edge's line
    addWindow(e, f, 0, L, s.x, -s.y, sigma, emitter);
  }
}

bool ExactGeodesicSearch::emitShadow(int v, double d) {
  const Origin& origin = vertexOrigin_[v];
  if (pseudoSource_[v] != kSaddle || !origin.straight || origin.window < 0) return false;
  const Window& w = windows_[origin.window];
  if (w.face == TriangleMesh::kNone || mesh_.cornerOf(w.face, v) < 0) return false;
  const auto& ev = mesh_.edgeVertices(w.edge);
  const Vec3& pv = mesh_.position(v);
  auto cornerAngle = [&](const Vec3& a, const Vec3& b) {
    const Vec3 u = a - pv, t = b - pv;
    return std::atan2(norm(cross(u, t)), dot(u, t));
  };
  // Angles round v from the arrival direction (back along the ray, towards
  // its crossing of w's edge), turning first through the spoke to ev[0].
  const Vec3& p0 = mesh_.position(ev[0]);
  const Vec3 crossing = p0 + (mesh_.position(ev[1]) - p0) * (origin.x / distance(p0, mesh_.position(ev[1])));
  double total = 0;
  for (int i = mesh_.incidentBegin(v); i < mesh_.incidentEnd(v); ++i) {
    const int f = mesh_.incidentFace(i);
    const int c = mesh_.cornerOf(f, v);
    const auto& fv = mesh_.faceVertices(f);
    total += cornerAngle(mesh_.position(fv[(c + 1) % 3]), mesh_.position(fv[(c + 2) % 3]));
  }
  const double slack = 1e-9;
  const double shadowBegin = M_PI - slack, shadowEnd = total - M_PI + slack;
  double theta = cornerAngle(crossing, p0);
  int f = w.face, spokeTo = ev[0];
  const int incident = mesh_.incidentEnd(v) - mesh_.incidentBegin(v);
  for (int step = 0; step < incident && theta < shadowEnd; ++step) {
    // Cross the spoke from v to spokeTo into the next face of the fan.
    int next = TriangleMesh::kNone;
    for (int k = 0; k < 3; ++k) {
      const auto& e = mesh_.edgeVertices(mesh_.faceEdge(f, k));
      if ((e[0] == v && e[1] == spokeTo) || (e[1] == v && e[0] == spokeTo)) {
        next = mesh_.faceAcross(f, k);
      }
    }
    if (next == TriangleMesh::kNone || next == w.face) return step > 0;
    const auto& nv = mesh_.faceVertices(next);
    const int c = mesh_.cornerOf(next, v);
    const int far = nv[(c + 1) % 3] == spokeTo ? nv[(c + 2) % 3] : nv[(c + 1) % 3];
    const double span = cornerAngle(mesh_.position(spokeTo), mesh_.position(far));
    if (theta + span > shadowBegin) emit(next, pv, SurfacePoint::atVertex(v), d, -2 - v);
    theta += span;
    f = next;
    spokeTo = far;
  }
  return true;
}

double ExactGeodesicSearch::lowerBoundTo(const Window& w) const {
  // Any path through the window reaches some p of its interval along a ray,
  // then goes on to the target T, which is at least |p T| away. Rotating T
  // about the edge's line into the window's plane, on the far side from the
  // source image, keeps |p T| for every p of the line; so the least of
  // |I p| + |p T| is the straight line from I to the rotated T, or its
  // nearer end of the interval.
  const auto& ev = mesh_.edgeVertices(w.edge);
  const Vec3& p0 = mesh_.position(ev[0]);
  const Vec3 axis = mesh_.position(ev[1]) - p0;
  const Vec3 toTarget = targetPosition_ - p0;
  const double L = norm(axis);
  const double tx = dot(toTarget, axis) / L;
  const double ty = std::sqrt(std::max(0.0, norm2(toTarget) - tx * tx));
  const double xc = w.sx + (tx - w.sx) * (-w.sy) / (ty - w.sy);
  const double x = std::min(w.b1, std::max(w.b0, xc));
  return w.sigma + length2(x - w.sx, w.sy) + length2(tx - x, ty);
}

bool ExactGeodesicSearch::trim(Window& w) const {
  const auto& ev = mesh_.edgeVertices(w.edge);
  const double L = edgeLength_[w.edge];
  auto through = [&](double x) { return w.sigma + length2(x - w.sx, w.sy); };
  // At the first vertex: beaten(x) = through(x) - x - d0 never increases.
  const double d0 = vertexDistance_[ev[0]];
  if (d0 < kInf) {
    const double slack = kTrimSlack * (d0 + L);
    auto beaten = [&](double x) { return through(x) - x - d0 - slack; };
    if (beaten(w.b1) > 0) return false;
    if (beaten(w.b0) > 0) {
      const double c = d0 + slack - w.sigma;
      const double den = 2 * (w.sx + c);
      double x = (w.sx * w.sx + w.sy * w.sy - c * c) / den;
      x -= 1e-12 * L;  // keep a sliver rather than cut an unbeaten ray
      if (std::isfinite(x) && x > w.b0 && x < w.b1 && beaten(x) > 0) w.b0 = x;
    }
  }
  // At the second vertex: beaten(x) = through(x) - (L - x) - d1 never decreases.
  const double d1 = vertexDistance_[ev[1]];
  if (d1 < kInf) {
    const double slack = kTrimSlack * (d1 + L);
    auto beaten = [&](double x) { return through(x) - (L - x) - d1 - slack; };
    if (beaten(w.b0) > 0) return false;
    if (beaten(w.b1) > 0) {
      const double c = d1 + slack - w.sigma;
      const double sxr = L - w.sx;
      const double z = (sxr * sxr + w.sy * w.sy - c * c) / (2 * (sxr + c));
      double x = L - z;
      x += 1e-12 * L;
      if (std::isfinite(x) && x > w.b0 && x < w.b1 && beaten(x) > 0) w.b1 = x;
    }
  }
  return w.b0 <= w.b1;
}

void ExactGeodesicSearch::addWindow(int edge, int from, double b0, double b1, double sx,
                                    double sy, double sigma, int parent) {
  int face = TriangleMesh::kNone;
  for (int k = 0; k < 3; ++k) {
    if (mesh_.faceEdge(from, k) == edge) face = mesh_.faceAcross(from, k);
  }
  const int id = static_cast<int>(windows_.size());
  windows_.push_back({b0, b1, sx, sy, sigma, edge, face, parent, -1});
  const auto& ev = mesh_.edgeVertices(edge);
  const double L = edgeLength_[edge];
  // Real paths: the ray to an end of the window, then along the edge.
  bool referenced = offerVertex(ev[0], sigma + length2(b0 - sx, sy) + b0, {id, b0, -1});
  referenced |= offerVertex(ev[1], sigma + length2(b1 - sx, sy) + (L - b1), {id, b1, -1});
  if (edge == targetEdge_) {
    const double x = std::min(b1, std::max(b0, targetX_));
    referenced |= offerTarget(sigma + length2(x - sx, sy) + std::fabs(targetX_ - x), {id, x, -1});
  }
  // A window that is neither kept nor the origin of a distance is forgotten.
  auto drop = [&] {
    if (!referenced) windows_.pop_back();
  };
  Window trimmed = windows_.back();
  if (face == TriangleMesh::kNone || !trim(trimmed)) return drop();
  const double key = lowerBoundTo(trimmed);
  if (!(key < pruneBound_)) return drop();
  // Against the windows already on this edge (unlinking the dead ones).
  if (edgeStamp_[edge] != generation_) {
    edgeStamp_[edge] = generation_;
    edgeHead_[edge] = -1;
  }
  const EdgeDistance mine{sx, sy, sigma};
  int* link = &edgeHead_[edge];
  while (*link != -1) {
    Window& other = windows_[*link];
    if (other.b0 <= other.b1) {
      resolveOverlap(mine, trimmed.b0, trimmed.b1, {other.sx, other.sy, other.sigma}, other.b0,
                     other.b1);
      if (trimmed.b0 > trimmed.b1) return drop();
    }
    if (other.b0 > other.b1) {
      *link = other.next;
    } else {
      link = &other.next;
    }
  }
  Window& kept = windows_[id];
  kept.b0 = trimmed.b0;
  kept.b1 = trimmed.b1;
  kept.next = edgeHead_[edge];
  edgeHead_[edge] = id;
  push(key, id);
}

void ExactGeodesicSearch::propagate(int id) {
  Window w = windows_[id];
  if (!(w.b0 <= w.b1) || !trim(w)) return;
  if (w.b0 != windows_[id].b0 || w.b1 != windows_[id].b1) {
    windows_[id].b0 = w.b0;
    windows_[id].b1 = w.b1;
    if (!(lowerBoundTo(w) < pruneBound_)) return;
  }
  const int f = w.face;
  const auto& ev = mesh_.edgeVertices(w.edge);
  const auto& fv = mesh_.faceVertices(f);
  int apex = fv[0];
  for (int v : fv) {
    if (v != ev[0] && v != ev[1]) apex = v;
  }
  const Vec3& p0 = mesh_.position(ev[0]);
  const Vec3& p1 = mesh_.position(ev[1]);
  const Vec3& pa = mesh_.position(apex);
  const double L = distance(p0, p1);
  const Vec2 a = placeAbove(distance(pa, p0), distance(pa, p1), L);
  if (!(a.y > 0)) return;  // a needle face flattened to its edge: nothing crosses it
  auto reachPoint = [&](const Vec2& q, const Origin& origin, bool isVertex) {
    // Through the window's ray to q, or to the nearer end of the window and
    // then straight to q (both real paths inside this face).
    const double xq = w.sx + (q.x - w.sx) * (-w.sy) / (q.y - w.sy);
    const double x = std::min(w.b1, std::max(w.b0, xq));
    const double d = w.sigma + length2(x - w.sx, w.sy) + length2(q.x - x, q.y);
    Origin o = origin;
    o.x = x;
    o.straight = xq > w.b0 && xq < w.b1;
    if (isVertex) {
      offerVertex(apex, d, o);
    } else {
      offerTarget(d, o);
    }
    return xq;
  };
  if (target_.kind == SurfacePoint::Kind::Face && target_.id == f) {
    const Vec2 t = placeAbove(distance(targetPosition_, p0), distance(targetPosition_, p1), L);
    if (t.y > 0) reachPoint(t, {id, 0, -1}, false);
  }
  const double xa = reachPoint(a, {id, 0, -1}, true);
  const Vec2 q[3] = {{0, 0}, {L, 0}, a};
  auto local = [&](int v) { return v == ev[0] ? q[0] : (v == ev[1] ? q[1] : q[2]); };
  for (int k = 0; k < 3; ++k) {
    const int e = mesh_.faceEdge(f, k);
    if (e == w.edge) continue;
    const auto& cv = mesh_.edgeVertices(e);
    const bool left = cv[0] == ev[0] || cv[1] == ev[0];  // the edge from ev[0] to the apex
    const double lo = left ? w.b0 : std::max(w.b0, xa);
    const double hi = left ? std::min(w.b1, xa) : w.b1;
    // A single ray (lo == hi) ends at the apex, whose distance is recorded.
    if (!(lo < hi)) continue;
    const Vec2 q0 = local(cv[0]), q1 = local(cv[1]);
    const double cl = length2(q1.x - q0.x, q1.y - q0.y);
    // Ends of the rays on the new edge; the ray through the apex ends there.
    const double apexU = cv[1] == apex ? 1.0 : 0.0;
    const double u0 = !left && lo == xa ? apexU : rayCrossing(w.sx, w.sy, lo, q0, q1);
    const double u1 = left && hi == xa ? apexU : rayCrossing(w.sx, w.sy, hi, q0, q1);
    // The new frame: origin q0, x along the edge, the current face at y < 0.
    const double ux = (q1.x - q0.x) / cl, uy = (q1.y - q0.y) / cl;
    const Vec2 other = local(left ? ev[1] : ev[0]);
    double nx = -uy, ny = ux;
    if ((other.x - q0.x) * nx + (other.y - q0.y) * ny > 0) {
      nx = -nx;
      ny = -ny;
    }
    const double sx = (w.sx - q0.x) * ux + (w.sy - q0.y) * uy;
    const double sy = (w.sx - q0.x) * nx + (w.sy - q0.y) * ny;
    if (!(sy < 0)) continue;  // rays grazing the new edge only reach its ends
    double c0 = u0 * cl, c1 = u1 * cl;
    if (c0 > c1) std::swap(c0, c1);
    addWindow(e, f, c0, c1, sx, sy, w.sigma, id);
  }
}

SurfacePoint ExactGeodesicSearch::edgePoint(int edge, double x) const {
  const double t = x / edgeLength_[edge];
  const auto& ev = mesh_.edgeVertices(edge);
  if (!(t > 0)) return SurfacePoint::atVertex(ev[0]);
  if (!(t < 1)) return SurfacePoint::atVertex(ev[1]);
  return SurfacePoint::onEdge(edge, t);
}

void ExactGeodesicSearch::traceEmitter(int emitter, std::vector<SurfacePoint>& out) const {
  std::size_t guard = 0;
  while (emitter != -1) {
    const int v = -2 - emitter;
    out.push_back(SurfacePoint::atVertex(v));
    const Origin& o = vertexOrigin_[v];
    if (o.window >= 0) {
      traceWindow(o.window, o.x, out);
      return;
    }
    emitter = o.emitter;
    if (++guard > vertexOrigin_.size()) {
      out.clear();
      return;
    }
  }
  out.push_back(source_);
}

void ExactGeodesicSearch::traceWindow(int id, double x, std::vector<SurfacePoint>& out) const {
  // Each vertex passed is emitted again by a strictly closer origin, so the
  // walk ends; the guard only protects against a corrupt state.
  std::size_t guard = 0;
  while (true) {
    const Window& w = windows_[id];
    out.push_back(edgePoint(w.edge, x));
    if (w.parent < 0) {
      traceEmitter(w.parent, out);
      return;
    }
    // The ray from this point back to the parent's source image crosses the
    // parent's edge: express the point in the parent's frame.
    const Window& p = windows_[w.parent];
    const auto& pe = mesh_.edgeVertices(p.edge);
    const auto& we = mesh_.edgeVertices(w.edge);
    const Vec3& p0 = mesh_.position(pe[0]);
    const Vec3& p1 = mesh_.position(pe[1]);
    const double L = distance(p0, p1);
    auto local = [&](int v) {
      if (v == pe[0]) return Vec2{0, 0};
      if (v == pe[1]) return Vec2{L, 0};
      return placeAbove(distance(mesh_.position(v), p0), distance(mesh_.position(v), p1), L);
    };
    const Vec2 q0 = local(we[0]), q1 = local(we[1]);
    const double wl = distance(mesh_.position(we[0]), mesh_.position(we[1]));
    const double t = x / wl;
    const Vec2 y{q0.x + t * (q1.x - q0.x), q0.y + t * (q1.y - q0.y)};
    const double xp = y.y - p.sy != 0 ? y.x + (p.sx - y.x) * y.y / (y.y - p.sy) : y.x;
    x = std::min(L, std::max(0.0, xp));
    id = w.parent;
    if (++guard > windows_.size()) {
      out.clear();
      return;
    }
  }
}

std::vector<SurfacePoint> ExactGeodesicSearch::trace() const {
  std::vector<SurfacePoint> out{target_};
  if (bestOrigin_.window >= 0) {
    traceWindow(bestOrigin_.window, bestOrigin_.x, out);
  } else {
    traceEmitter(bestOrigin_.emitter, out);
  }
  if (out.empty()) return out;
  std::reverse(out.begin(), out.end());
  return out;
}

ExactSearchResult ExactGeodesicSearch::shortestPath(const SurfacePoint& source,
                                                    const SurfacePoint& target,
                                                    double upperBound,
                                                    const ExactSearchOptions& options) {
  if (!classified_) classifyVertices();
  reset(source, target, upperBound);
  const std::int64_t limit =
      options.windowLimit > 0
          ? options.windowLimit
          : std::min<std::int64_t>(64 * std::int64_t(mesh_.numFaces()) + 1000000, 40000000);
  ExactSearchResult result;
  const Vec3 sp = positionOf(mesh_, source);
  if (source.kind == SurfacePoint::Kind::Vertex) {
    const int s = source.id;
    touched_.push_back(s);
    vertexDistance_[s] = 0;
    emittedDistance_[s] = 0;
    vertexOrigin_[s] = Origin{-1, 0, -1};
    if (s == targetVertex_) offerTarget(0, vertexOrigin_[s]);
    for (int i = mesh_.incidentBegin(s); i < mesh_.incidentEnd(s); ++i) {
      emit(mesh_.incidentFace(i), sp, source, 0, -1);
    }
  } else if (source.kind == SurfacePoint::Kind::Edge) {
    anyFaceOfEdge(mesh_, source.id, [&](int f) {
      emit(f, sp, source, 0, -1);
      return false;
    });
  } else {
    emit(source.id, sp, source, 0, -1);
  }
  const double firstBound = distance(sp, targetPosition_);
  std::int64_t pops = 0;
  bool capped = false;
  double stopKey = kInf;
  while (!heap_.empty()) {
    std::pop_heap(heap_.begin(), heap_.end());
    const Event event = heap_.back();
    heap_.pop_back();
    if (!(event.key < pruneBound_)) {
      stopKey = event.key;
      break;
    }
    if (static_cast<std::int64_t>(windows_.size()) > limit) {
      capped = true;
      stopKey = event.key;
      break;
    }
    if ((++pops & 4095) == 0 && options.progress) {
      const double span = best_ - firstBound;
      const double fraction = span > 0 ? (event.key - firstBound) / span : 1;
      if (!options.progress(std::min(1.0, std::max(0.0, fraction)))) {
        result.cancelled = true;
        break;
      }
    }
    if (event.id >= 0) {
      propagate(event.id);
      continue;
    }
    const int v = -1 - event.id;
    const double d = vertexDistance_[v];
    if (!(d < emittedDistance_[v])) continue;  // emitted already at this distance
    emittedDistance_[v] = d;
    if (emitShadow(v, d)) continue;
    for (int i = mesh_.incidentBegin(v); i < mesh_.incidentEnd(v); ++i) {
      emit(mesh_.incidentFace(i), mesh_.position(v), SurfacePoint::atVertex(v), d, -2 - v);
    }
  }
  peakBytes_ = std::max(peakBytes_, windows_.capacity() * sizeof(Window) +
                                        heap_.capacity() * sizeof(Event));
  result.windows = static_cast<std::int64_t>(windows_.size());
  result.length = best_;
  if (result.cancelled) {
    result.reason = "cancelled by the caller";
    return result;
  }
  if (capped) {
    result.lowerBound = std::min(stopKey, pruneBound_);
    result.reason = "the exact search stopped at its window limit (" + std::to_string(limit) +
                    " windows) before it could prove the path shortest";
  } else {
    result.lowerBound = pruneBound_;
    result.certified = true;
  }
  if (bestFound_) {
    result.path = trace();
    result.improved = !result.path.empty();
    if (!result.improved) {
      result.certified = false;
      result.reason = "the shorter path found could not be traced back";
    }
  }
  return result;
}

}  // namespace geodesic
