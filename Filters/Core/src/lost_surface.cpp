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

}  // namespace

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
      return "the non-manifold edge between input points " +
             std::to_string(mesh.inputVertex(mesh.edgeVertices(e)[0])) + " and " +
             std::to_string(mesh.inputVertex(mesh.edgeVertices(e)[1])) +
             " is treated as a cut, and a shorter path could cross it from one sheet to another";
    }
  }
  return "";
}

}  // namespace geodesic
