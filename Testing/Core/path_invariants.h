// Invariants every GeodesicResult must satisfy, shared by the robustness
// tests (bad input, hard meshes, fuzzing). checkResult returns an empty
// string when they all hold, otherwise a description of the first violation,
// so that a failing assertion names what broke.
#pragma once

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "geodesic/geodesic_solver.h"

namespace geodesic {
namespace testing {

// Whether `p` names an existing element and holds sane parameters.
inline std::string checkPoint(const TriangleMesh& mesh, const SurfacePoint& p) {
  std::ostringstream msg;
  switch (p.kind) {
    case SurfacePoint::Kind::Vertex:
      if (p.id < 0 || p.id >= mesh.numVertices()) {
        msg << "vertex id " << p.id << " out of range";
      } else if (mesh.vertexFace(p.id) == TriangleMesh::kNone) {
        msg << "vertex " << p.id << " is not on the surface";
      }
      break;
    case SurfacePoint::Kind::Edge:
      if (p.id < 0 || p.id >= mesh.numEdges()) {
        msg << "edge id " << p.id << " out of range";
      } else if (!(p.edgeT() >= 0 && p.edgeT() <= 1)) {
        msg << "edge " << p.id << " parameter " << p.edgeT() << " outside [0, 1]";
      }
      break;
    case SurfacePoint::Kind::Face: {
      const double sum = p.coords[0] + p.coords[1] + p.coords[2];
      if (p.id < 0 || p.id >= mesh.numFaces()) {
        msg << "face id " << p.id << " out of range";
      } else if (!(std::fabs(sum - 1) <= 1e-9) || !(p.coords[0] >= -1e-12) ||
                 !(p.coords[1] >= -1e-12) || !(p.coords[2] >= -1e-12)) {
        msg << "face " << p.id << " weights " << p.coords[0] << " " << p.coords[1] << " "
            << p.coords[2];
      }
      break;
    }
  }
  return msg.str();
}

// Checks a successful result for the (already simplified or raw) waypoints it
// was computed for: the polyline lies on the surface (consecutive points share
// a face), starts and ends at the waypoints, has finite coordinates, its length
// is the sum of its segments, lies between the chain of straight distances
// (a lower bound for any surface path) and the initial edge path, and the
// locally-shortest flag is set or explained.
inline std::string checkResult(const TriangleMesh& mesh, const std::vector<SurfacePoint>& waypoints,
                               bool closedLoop, const GeodesicResult& r) {
  std::ostringstream msg;
  if (!r.status.ok()) {
    if (!r.points.empty()) return "failed status with a non-empty path";
    if (r.status.message.empty()) return "failed status without a message";
    return "";
  }
  // A waypoint at the same surface point as the one before it adds no leg
  // (GeodesicSolver::pathStops); all one point: the path is that point.
  // Compared simplified, as pathStops does: two edge points at a shared end
  // vertex are that vertex, in a common face although their edges share none.
  std::vector<SurfacePoint> distinct;
  for (const SurfacePoint& given : waypoints) {
    const SurfacePoint w = simplify(mesh, given);
    if (distinct.empty() || distance(positionOf(mesh, distinct.back()), positionOf(mesh, w)) > 0 ||
        !shareFace(mesh, distinct.back(), w)) {
      distinct.push_back(w);
    }
  }
  if (closedLoop && distinct.size() > 1 &&
      distance(positionOf(mesh, distinct.back()), positionOf(mesh, distinct.front())) <= 0 &&
      shareFace(mesh, distinct.back(), distinct.front())) {
    distinct.pop_back();
  }
  if (distinct.size() == 1) {
    if (closedLoop) return "a closed loop through one point did not fail";
    if (r.points.size() != 1 || r.legStarts != std::vector<int>{0} || r.length != 0) {
      return "a path from a point to itself is not that one point";
    }
    return "";
  }
  if (r.points.size() < 2) return "fewer than two path points";
  std::vector<Vec3> stops;
  for (const SurfacePoint& w : distinct) stops.push_back(positionOf(mesh, w));
  if (closedLoop) stops.push_back(stops.front());
  const std::size_t numLegs = stops.size() - 1;
  if (r.legStarts.size() != numLegs) {
    msg << "legStarts has " << r.legStarts.size() << " entries for " << numLegs << " legs";
    return msg.str();
  }
  double sum = 0;
  for (std::size_t i = 0; i < r.points.size(); ++i) {
    const PathPoint& p = r.points[i];
    const std::string bad = checkPoint(mesh, p.where);
    if (!bad.empty()) {
      msg << "point " << i << ": " << bad;
      return msg.str();
    }
    if (!isFinite(p.position)) {
      msg << "point " << i << " has a non-finite coordinate";
      return msg.str();
    }
    const double scale = 1e-12 * (1 + mesh.longestEdge() + norm(p.position));
    if (distance(p.position, positionOf(mesh, p.where)) > scale) {
      msg << "point " << i << ": position does not match its surface point";
      return msg.str();
    }
    if (i > 0) {
      if (!shareFace(mesh, r.points[i - 1].where, p.where)) {
        msg << "points " << i - 1 << " and " << i
            << " share no face (the segment leaves the surface)";
        return msg.str();
      }
      sum += distance(r.points[i - 1].position, p.position);
    }
  }
  for (std::size_t leg = 0; leg < numLegs; ++leg) {
    const int at = r.legStarts[leg];
    if (at < 0 || at >= static_cast<int>(r.points.size()) ||
        distance(r.points[at].position, stops[leg]) > 1e-12 * (1 + mesh.longestEdge())) {
      msg << "leg " << leg << " does not start at its waypoint";
      return msg.str();
    }
  }
  if (distance(r.points.back().position, stops.back()) > 1e-12 * (1 + mesh.longestEdge())) {
    return "the path does not end at the last waypoint";
  }
  double lowerBound = 0;
  for (std::size_t leg = 0; leg < numLegs; ++leg)
    lowerBound += distance(stops[leg], stops[leg + 1]);
  msg.precision(17);
  if (!std::isfinite(r.length) || std::fabs(r.length - sum) > 1e-12 * (1 + sum)) {
    msg << "length " << r.length << " is not the sum of the segments " << sum;
  } else if (!(r.length <= r.initialLength * (1 + 1e-12))) {
    msg << "length " << r.length << " exceeds the initial edge path " << r.initialLength;
  } else if (!(r.length >= lowerBound * (1 - 1e-12))) {
    msg << "length " << r.length << " is below the straight-line bound " << lowerBound;
  } else if (!r.locallyShortest && r.notShortestReason.empty()) {
    msg << "not locally shortest, and no reason given";
  } else if (r.iterations < 0) {
    msg << "negative iteration count";
  }
  return msg.str();
}

namespace detail {

inline double angleBetween(const Vec3& u, const Vec3& w) {
  return std::atan2(norm(cross(u, w)), dot(u, w));
}

// The spoke (edge incident to apex) holding p, or kNone.
inline int spokeOf(const TriangleMesh& mesh, int apex, const SurfacePoint& p) {
  if (p.kind == SurfacePoint::Kind::Vertex) return mesh.findEdge(apex, p.id);
  if (p.kind == SurfacePoint::Kind::Edge) {
    const auto& ev = mesh.edgeVertices(p.id);
    if (ev[0] == apex || ev[1] == apex) return p.id;
  }
  return TriangleMesh::kNone;
}

// Whether p lies in face f (which has corner apex) off its spokes.
inline bool insideWedgeOf(const TriangleMesh& mesh, int f, int apex, const SurfacePoint& p) {
  return spokeOf(mesh, apex, p) == TriangleMesh::kNone && faceContains(mesh, f, p);
}

inline Vec3 spokeDirection(const TriangleMesh& mesh, int apex, int e) {
  const auto& ev = mesh.edgeVertices(e);
  return mesh.position(ev[0] == apex ? ev[1] : ev[0]) - mesh.position(apex);
}

inline int otherSpokeOf(const TriangleMesh& mesh, int f, int apex, int spoke) {
  const int c = mesh.cornerOf(f, apex);
  const int e1 = mesh.faceEdge(f, c), e2 = mesh.faceEdge(f, (c + 2) % 3);
  return e1 == spoke ? e2 : e1;
}

}  // namespace detail

// The angles at vertex `apex` between the path neighbours p and q, measured
// over the faces around apex on each side that connects them (walking
// through manifold edges only: a side blocked by a boundary or cut edge is
// not listed). Written independently of the solver's fan sweep, to check it.
inline std::vector<double> sideAngles(const TriangleMesh& mesh, const SurfacePoint& p, int apex,
                                      const SurfacePoint& q) {
  using detail::angleBetween;
  std::vector<double> sides;
  const Vec3 a = mesh.position(apex);
  const Vec3 dp = positionOf(mesh, p) - a, dq = positionOf(mesh, q) - a;
  const int qSpoke = detail::spokeOf(mesh, apex, q);
  // Continues a side that has left face f through `spoke` after sweeping `angle`.
  auto walk = [&](int start, int f, int spoke, double angle) {
    for (int guard = 0; guard <= mesh.numFaces(); ++guard) {
      if (spoke == qSpoke) {
        sides.push_back(angle);
        return;
      }
      int k = 0;
      while (k < 3 && mesh.faceEdge(f, k) != spoke) ++k;
      const int g = mesh.faceAcross(f, k);
      if (g == TriangleMesh::kNone || g == start) return;
      const Vec3 in = detail::spokeDirection(mesh, apex, spoke);
      if (detail::insideWedgeOf(mesh, g, apex, q)) {
        sides.push_back(angle + angleBetween(in, dq));
        return;
      }
      const int out = detail::otherSpokeOf(mesh, g, apex, spoke);
      angle += angleBetween(in, detail::spokeDirection(mesh, apex, out));
      f = g;
      spoke = out;
    }
  };
  const int pSpoke = detail::spokeOf(mesh, apex, p);
  for (int i = mesh.incidentBegin(apex); i < mesh.incidentEnd(apex); ++i) {
    const int f = mesh.incidentFace(i);
    const int c = mesh.cornerOf(f, apex);
    const int s1 = mesh.faceEdge(f, c), s2 = mesh.faceEdge(f, (c + 2) % 3);
    if (pSpoke != TriangleMesh::kNone) {
      if (pSpoke != s1 && pSpoke != s2) continue;
      // One side per face on p's spoke: the side through that face.
      const int out = pSpoke == s1 ? s2 : s1;
      if (detail::insideWedgeOf(mesh, f, apex, q)) {
        sides.push_back(angleBetween(dp, dq));
      } else {
        walk(f, f, out, angleBetween(dp, detail::spokeDirection(mesh, apex, out)));
      }
    } else if (detail::insideWedgeOf(mesh, f, apex, p)) {
      if (detail::insideWedgeOf(mesh, f, apex, q)) {
        const double direct = angleBetween(dp, dq);
        sides.push_back(direct);
        continue;
      }
      for (int out : {s1, s2}) {
        walk(f, f, out, angleBetween(dp, detail::spokeDirection(mesh, apex, out)));
      }
    }
  }
  return sides;
}

// Independent local-optimality test of a result the solver calls locally
// shortest: at every interior edge point, sliding the point along its edge
// does not shorten the path (checked by a golden-section search of the convex
// two-segment length); at every interior vertex that is not a waypoint, the
// angle on each connected side is at least pi - angleTolerance, unless
// cutting that corner would save less than 1e-10 of the two segments.
inline std::string checkLocallyShortest(const TriangleMesh& mesh, const GeodesicResult& r,
                                        double angleTolerance = 1e-6) {
  std::ostringstream msg;
  msg.precision(17);
  std::vector<bool> waypoint(r.points.size(), false);
  for (int s : r.legStarts) waypoint[s] = true;
  for (std::size_t i = 1; i + 1 < r.points.size(); ++i) {
    if (waypoint[i]) continue;
    const SurfacePoint& w = r.points[i].where;
    const Vec3 p = r.points[i - 1].position, q = r.points[i + 1].position;
    if (w.kind == SurfacePoint::Kind::Edge) {
      const auto& ev = mesh.edgeVertices(w.id);
      const Vec3 a = mesh.position(ev[0]), d = mesh.position(ev[1]) - a;
      auto f = [&](double t) { return distance(a + d * t, p) + distance(a + d * t, q); };
      double lo = 0, hi = 1;
      const double g = (std::sqrt(5.0) - 1) / 2;
      for (int it = 0; it < 200 && hi - lo > 1e-17; ++it) {
        const double m1 = hi - g * (hi - lo), m2 = lo + g * (hi - lo);
        if (f(m1) < f(m2)) {
          hi = m2;
        } else {
          lo = m1;
        }
      }
      const double best = std::min({f(lo), f(hi), f(0), f(1)});
      const double current = f(w.edgeT());
      // Lengths are computed from coordinates: an absolute rounding floor.
      if (current - best > 1e-11 * current + 1e-14 * (1 + norm(r.points[i].position))) {
        msg << "point " << i << " on edge " << w.id << " at t = " << w.edgeT()
            << " can slide: length " << current << " -> " << best;
        return msg.str();
      }
    } else if (w.kind == SurfacePoint::Kind::Vertex) {
      const Vec3 a = r.points[i].position;
      const double l0 = distance(p, a), l1 = distance(a, q);
      for (double angle : sideAngles(mesh, r.points[i - 1].where, w.id, r.points[i + 1].where)) {
        // What cutting the corner in the unfolded wedge would save: a vertex
        // whose neighbour is a rounding distance away cannot shorten the path,
        // whatever its angle.
        const double gain =
            l0 + l1 - std::sqrt(std::max(0.0, l0 * l0 + l1 * l1 - 2 * l0 * l1 * std::cos(angle)));
        if (angle < M_PI - angleTolerance && gain > 1e-10 * (l0 + l1) + 1e-14 * (1 + norm(a))) {
          msg << "point " << i << " at vertex " << w.id << " has an angle of " << angle
              << " < pi on one side";
          return msg.str();
        }
      }
    }
  }
  return "";
}

// Whether the path passes through mesh vertex v.
inline bool passesThrough(const GeodesicResult& r, int v) {
  for (const PathPoint& p : r.points) {
    if (p.where.kind == SurfacePoint::Kind::Vertex && p.where.id == v) return true;
  }
  return false;
}

// True when `r` is refused the global certificate for a piece of the
// input's surface that the mesh leaves out (a non-manifold edge it cuts, a
// flat triangle it could not keep: lost_surface.h), and the mesh really has
// such pieces. The certificate would then hold for the mesh only.
inline bool leftOutSurfaceExplains(const TriangleMesh& mesh, const GeodesicResult& r) {
  const std::string& why = r.notGloballyShortestReason;
  return (why.find("non-manifold edge between") != std::string::npos &&
          mesh.nonManifoldEdges() > 0) ||
         (why.find("could not be kept as a connection") != std::string::npos &&
          !mesh.lostFaces().empty());
}

// True when `r` is not called locally shortest because it passes a
// non-manifold edge or a flat triangle the mesh could not keep
// (lost_surface.h), and the mesh has such pieces.
inline bool passesCutEdgeExplains(const TriangleMesh& mesh, const GeodesicResult& r) {
  return (mesh.nonManifoldEdges() > 0 &&
          r.notShortestReason.find("which the mesh treats as a cut") != std::string::npos) ||
         (!mesh.lostFaces().empty() &&
          r.notShortestReason.find("could not be kept as a connection: over the input's") !=
              std::string::npos);
}

}  // namespace testing
}  // namespace geodesic
