#include "lost_surface.h"

#include <algorithm>
#include <cmath>

namespace geodesic {
namespace {

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length2 = norm2(ab);
  const double t = length2 > 0 ? std::clamp(dot(p - a, ab) / length2, 0.0, 1.0) : 0.0;
  return distance(p, a + ab * t);
}

// A lower bound on the distance from p to a flat triangle: to its edges,
// less its height over its longest edge (every point of it is that close to
// an edge).
double distanceToFlatTriangle(const Vec3& p, const std::array<Vec3, 3>& c) {
  double nearest = INFINITY, longest = 0;
  for (int k = 0; k < 3; ++k) {
    nearest = std::min(nearest, distanceToSegment(p, c[k], c[(k + 1) % 3]));
    longest = std::max(longest, distance(c[k], c[(k + 1) % 3]));
  }
  const double height = longest > 0 ? norm(cross(c[1] - c[0], c[2] - c[0])) / longest : 0;
  return std::max(0.0, nearest - height);
}

bool isNonManifold(const TriangleMesh& mesh, int e) {
  return mesh.isCutEdge(e) && mesh.edgeFaces(e)[1] != TriangleMesh::kNone;
}

std::string cutEdgeNamed(const TriangleMesh& mesh, int e) {
  return "the non-manifold edge between input points " +
         std::to_string(mesh.inputVertex(mesh.edgeVertices(e)[0])) + " and " +
         std::to_string(mesh.inputVertex(mesh.edgeVertices(e)[1]));
}

}  // namespace

std::string legPassesCutEdge(const TriangleMesh& mesh, const std::vector<SurfacePoint>& leg) {
  if (mesh.nonManifoldEdges() == 0 && mesh.lostFaces().empty()) return "";
  // Touching a left-out flat triangle: within rounding of the mesh's edges.
  const double touching = 1e-9 * mesh.longestEdge();
  for (std::size_t i = 1; i + 1 < leg.size(); ++i) {
    if (!mesh.lostFaces().empty()) {
      const Vec3 p = positionOf(mesh, leg[i]);
      for (const TriangleMesh::LostFace& lost : mesh.lostFaces()) {
        if (distanceToFlatTriangle(p, lost.corners) <= touching) {
          return "it passes input triangle " + std::to_string(lost.inputTriangle) +
                 ", which is flat and could not be kept as a connection: over the input's "
                 "surface it might be shortened across that triangle";
        }
      }
    }
    int cut = TriangleMesh::kNone;
    if (leg[i].kind == SurfacePoint::Kind::Edge && isNonManifold(mesh, leg[i].id)) {
      cut = leg[i].id;
    } else if (leg[i].kind == SurfacePoint::Kind::Vertex) {
      const int v = leg[i].id;
      for (int k = mesh.neighborBegin(v); k < mesh.neighborEnd(v) && cut == TriangleMesh::kNone; ++k) {
        if (isNonManifold(mesh, mesh.neighborEdge(k))) cut = mesh.neighborEdge(k);
      }
    }
    if (cut != TriangleMesh::kNone) {
      return "it passes " + cutEdgeNamed(mesh, cut) +
             ", which the mesh treats as a cut: over the input's surface it might be shortened "
             "across that edge";
    }
  }
  return "";
}

std::string leftOutSurfaceWithinReach(const TriangleMesh& mesh, const Vec3& from, const Vec3& to,
                                      double length) {
  const double reach = length * (1 + 1e-9);
  for (const TriangleMesh::LostFace& lost : mesh.lostFaces()) {
    if (distanceToFlatTriangle(from, lost.corners) + distanceToFlatTriangle(to, lost.corners) <=
        reach) {
      return "input triangle " + std::to_string(lost.inputTriangle) +
             " is flat (no area) and could not be kept as a connection, and a shorter path could "
             "pass where it is";
    }
  }
  for (int e : mesh.nonManifoldEdgeList()) {
    const Vec3& a = mesh.position(mesh.edgeVertices(e)[0]);
    const Vec3& b = mesh.position(mesh.edgeVertices(e)[1]);
    if (distanceToSegment(from, a, b) + distanceToSegment(to, a, b) <= reach) {
      return cutEdgeNamed(mesh, e) +
             " is treated as a cut, and a shorter path could cross it from one sheet to another";
    }
  }
  return "";
}

}  // namespace geodesic
