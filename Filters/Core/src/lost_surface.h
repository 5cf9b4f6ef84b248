// What the mesh leaves out of the input's surface, and whether a path could
// use it: the exact search proves a path shortest on the mesh it was built
// on, so where that mesh is not the whole input surface (a flat triangle
// that could not be kept, a non-manifold edge the mesh cuts), the proof
// holds for the input only if no shorter path could pass there.
//
// A path from s to t through a point x has length at least |s - x| +
// |x - t|: no path of length L leaves the ellipsoid |s - x| + |x - t| <= L.
// So a left-out piece X matters only if dist(s, X) + dist(t, X) <= L.
#pragma once

#include <string>
#include <vector>

#include "geodesic/surface_point.h"
#include "geodesic/triangle_mesh.h"
#include "geodesic/vec3.h"

namespace geodesic {

// Why a path of `length` between `from` and `to` on `mesh` cannot be
// certified for the input's surface ("" when every left-out piece lies
// beyond the ellipsoid, also with a margin for rounding).
std::string leftOutSurfaceWithinReach(const TriangleMesh& mesh, const Vec3& from, const Vec3& to,
                                      double length);

// Why a leg that passes a non-manifold edge (an interior point on one, or
// at one of its ends) or touches a flat triangle the mesh could not keep
// cannot be called locally shortest for the input's surface ("" when it
// passes none): the mesh cuts the surface there, so the leg may bend where,
// over the input's surface, it could slide across and be shortened.
std::string legPassesCutEdge(const TriangleMesh& mesh, const std::vector<SurfacePoint>& leg);

}  // namespace geodesic
