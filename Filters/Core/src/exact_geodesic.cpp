#include "exact_geodesic.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "edge_faces.h"
#include "unfolding.h"
#include "window_overlap.h"

namespace geodesic {
namespace {

using unfolding::length2;
using unfolding::placeAbove;
using unfolding::rayCrossing;
using unfolding::Vec2;

constexpr double kInf = std::numeric_limits<double>::infinity();
// The certificate's margin: windows whose lower bound is within this fraction
// of the best length found are not explored (so the result is proven
// shortest to this relative precision).
constexpr double kCertifyMargin = 1e-12;
// The queue's order leans this fraction of each window's straight-line bound
// to the target towards its distance so far (see orderKey).
constexpr double kTieBreak = 0.003;
// Relative slack of the trimming test (beaten by more than rounding).
constexpr double kTrimSlack = 1e-13;

}  // namespace

ExactGeodesicSearch::ExactGeodesicSearch(const TriangleMesh& mesh) : mesh_(mesh) {}

std::size_t ExactGeodesicSearch::memoryBytes() const {
  return peakBytes_ + pseudoSource_.capacity() +
         (vertexDistance_.capacity() + emittedDistance_.capacity()) * sizeof(double) +
         vertexOrigin_.capacity() * sizeof(Origin) + touched_.capacity() * sizeof(int) +
         edgeHead_.capacity() * sizeof(int) + edgeStamp_.capacity() * sizeof(std::uint32_t) +
         edgeLength_.capacity() * sizeof(double) +
         apexInFrame_.capacity() * sizeof(apexInFrame_[0]);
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
  targetEnds_ = {TriangleMesh::kNone, TriangleMesh::kNone};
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
      targetEnds_ = ev;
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
  // A target inside an edge, from either end along the edge (the header
  // says why): propagate keeps no window whose source lies on its edge's
  // line, so the ray along the target's edge is in none.
  if (v == targetEnds_[0] || v == targetEnds_[1]) {
    const double along = v == targetEnds_[0] ? targetX_ : edgeLength_[targetEdge_] - targetX_;
    offerTarget(d + along, Origin{-1, 0, -2 - v});
  }
  if (pseudoSource_[v]) queueEmission(v, d);
  return true;
}

void ExactGeodesicSearch::queueEmission(int v, double d) {
  const double key = d + distance(mesh_.position(v), targetPosition_);
  if (key < pruneBound_) push(key, -1 - v);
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
    const Vec2 s = placeAbove(p, p0, p1, L);
    if (!(s.y > 0)) {
      // p lies on the edge's line: at one of its ends, to rounding (a source
      // on an edge 1e-17 from a vertex), and the rays beyond this edge leave
      // from there. Both ends emit as vertices do, at the distances just
      // offered them, so that the paths beyond are in windows (without them
      // a local geodesic 4.7% too long was certified).
      for (int v : ev) {
        if (vertexDistance_[v] < kInf) queueEmission(v, vertexDistance_[v]);
      }
      continue;
    }
    addWindow(e, mesh_.faceAcross(f, k), 0, L, s.x, -s.y, sigma, emitter);
  }
}

double ExactGeodesicSearch::orderKey(const Window& w, double lowerBound) const {
  const double nearest = w.sx < w.b0 ? length2(w.b0 - w.sx, w.sy)
                         : w.sx > w.b1 ? length2(w.sx - w.b1, w.sy)
                                       : -w.sy;
  return lowerBound - kTieBreak * (lowerBound - w.sigma - nearest);
}

double ExactGeodesicSearch::lowerBoundTo(const Window& w) const {
  // Any path through the window reaches some p of its interval along a ray,
  // then goes on to the target T, which is at least |p T| away. Rotating T
  // about the edge's line into the window's plane, on the far side from the
  // source image, keeps |p T| for every p of the line; so the least of
  // |I p| + |p T| is the straight line from I to the rotated T, or its
  // nearer end of the interval.
  const auto& ev = mesh_.edgeVertices(w.edge);
  // The target's height over the edge's line from the cross product
  // (placeAbove): for a target on or near that line (on the next edge of a
  // straight run, say) sqrt(|T p0|^2 - tx^2) is all rounding, up to 1e-8 of
  // |T p0|, and the bound would be too high by as much.
  const Vec2 t = placeAbove(targetPosition_, mesh_.position(ev[0]), mesh_.position(ev[1]),
                            edgeLength_[w.edge]);
  const double tx = t.x, ty = t.y;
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

void ExactGeodesicSearch::addWindow(int edge, int face, double b0, double b1, double sx,
                                    double sy, double sigma, int parent) {
  const int id = static_cast<int>(windows_.size());
  windows_.push_back({b0, b1, sx, sy, sigma, edge, face, parent, -1, -1, false});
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
  const double sameImage = 1e-12 * (std::fabs(sx) - sy + L + sigma);
  const double touching = 1e-10 * L;
  for (int o = edgeHead_[edge]; o != -1; o = windows_[o].next) {
    Window& other = windows_[o];
    if (other.propagated || other.face != face || !(other.b0 <= other.b1) ||
        std::fabs(other.sx - sx) > sameImage || std::fabs(other.sy - sy) > sameImage ||
        std::fabs(other.sigma - sigma) > sameImage ||
        !(std::fabs(other.b1 - kept.b0) <= touching || std::fabs(kept.b1 - other.b0) <= touching)) {
      continue;
    }
    other.b0 = std::min(other.b0, kept.b0);
    other.b1 = std::max(other.b1, kept.b1);
    kept.next = other.absorbed;
    other.absorbed = id;
    // Queued again with the merged part's bound when that is lower (the
    // second pop of a propagated window is skipped).
    push(orderKey(kept, key), o);
    return;
  }
  kept.next = edgeHead_[edge];
  edgeHead_[edge] = id;
  push(orderKey(kept, key), id);
}

void ExactGeodesicSearch::propagate(int id) {
  if (windows_[id].propagated) return;  // queued again after a merge
  windows_[id].propagated = true;
  Window w = windows_[id];
  if (!(w.b0 <= w.b1) || !trim(w)) return;
  if (w.b0 != windows_[id].b0 || w.b1 != windows_[id].b1) {
    windows_[id].b0 = w.b0;
    windows_[id].b1 = w.b1;
    if (!(lowerBoundTo(w) < pruneBound_)) return;
  }
  const int f = w.face;
  const auto& ev = mesh_.edgeVertices(w.edge);
  int slot = 0;
  while (mesh_.faceEdge(f, slot) != w.edge) ++slot;
  const int apex = mesh_.faceVertices(f)[(slot + 2) % 3];
  const Vec2 a{apexInFrame_[3 * std::size_t(f) + slot][0], apexInFrame_[3 * std::size_t(f) + slot][1]};
  const double L = edgeLength_[w.edge];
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
    const Vec2 t = placeAbove(targetPosition_, mesh_.position(ev[0]), mesh_.position(ev[1]), L);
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
    // The new frame: origin q0, x along the edge, the source image at y < 0.
    // The rays enter this face through w's edge and leave through this one,
    // so their source lies on this face's side of it, whatever the face's
    // shape (even flattened to a segment).
    const double ux = (q1.x - q0.x) / cl, uy = (q1.y - q0.y) / cl;
    const double sx = (w.sx - q0.x) * ux + (w.sy - q0.y) * uy;
    const double sy = -std::fabs((w.sy - q0.y) * ux - (w.sx - q0.x) * uy);
    if (!(sy < 0)) continue;  // rays along the new edge only reach its ends
    double c0 = u0 * cl, c1 = u1 * cl;
    if (c0 > c1) std::swap(c0, c1);
    addWindow(e, mesh_.faceAcross(f, k), c0, c1, sx, sy, w.sigma, id);
  }
}

ExactSearchResult ExactGeodesicSearch::shortestPath(const SurfacePoint& source,
                                                    const SurfacePoint& target,
                                                    double upperBound,
                                                    const ExactSearchOptions& options) {
  if (!prepared_) prepareMesh();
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
