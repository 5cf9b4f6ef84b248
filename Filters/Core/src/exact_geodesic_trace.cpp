// The trace-back of the exact search (exact_geodesic.h): from the target
// through the windows' rays and the pseudo-sources back to the source, as
// surface points (edge crossings and vertices) in order.
#include <algorithm>

#include "exact_geodesic.h"
#include "unfolding.h"

namespace geodesic {

using unfolding::placeAbove;
using unfolding::Vec2;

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
    // The part of a merged window that holds x has the right parent.
    for (int a = windows_[id].absorbed; a != -1; a = windows_[a].next) {
      if (x >= windows_[a].b0 && x <= windows_[a].b1) {
        id = a;
        break;
      }
    }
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
      return placeAbove(mesh_.position(v), p0, p1, L);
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

}  // namespace geodesic
