// A point on the mesh surface: at a vertex, inside an edge, or inside a face.
#pragma once

#include <array>

#include "geodesic/triangle_mesh.h"
#include "geodesic/vec3.h"

namespace geodesic {

struct SurfacePoint {
  enum class Kind { Vertex, Edge, Face };

  Kind kind = Kind::Vertex;
  int id = TriangleMesh::kNone;  // vertex, edge or face id
  // Edge: t in [0,1] from edgeVertices(id)[0] to [1]. Face: barycentric
  // weights of faceVertices(id), summing to 1. Unused for a vertex.
  std::array<double, 3> coords{{0, 0, 0}};

  static SurfacePoint atVertex(int v) { return {Kind::Vertex, v, {{0, 0, 0}}}; }
  static SurfacePoint onEdge(int e, double t) { return {Kind::Edge, e, {{t, 0, 0}}}; }
  static SurfacePoint inFace(int f, double b0, double b1, double b2) {
    return {Kind::Face, f, {{b0, b1, b2}}};
  }
  double edgeT() const { return coords[0]; }
};

// 3D position of a surface point. (This and faceContains are inline: the
// relaxation calls them for every path point of every pass.)
inline Vec3 positionOf(const TriangleMesh& mesh, const SurfacePoint& p) {
  switch (p.kind) {
    case SurfacePoint::Kind::Vertex:
      return mesh.position(p.id);
    case SurfacePoint::Kind::Edge: {
      const auto& ev = mesh.edgeVertices(p.id);
      const double t = p.edgeT();
      return mesh.position(ev[0]) * (1 - t) + mesh.position(ev[1]) * t;
    }
    case SurfacePoint::Kind::Face: {
      const auto& fv = mesh.faceVertices(p.id);
      return mesh.position(fv[0]) * p.coords[0] + mesh.position(fv[1]) * p.coords[1] +
             mesh.position(fv[2]) * p.coords[2];
    }
  }
  return {};
}

// Turns face points with (near) zero weights into edge or vertex points and
// edge points at (near) 0 or 1 into vertex points, so that each point has the
// simplest kind. Points on cut edges stay face points.
SurfacePoint simplify(const TriangleMesh& mesh, const SurfacePoint& p, double eps = 1e-12);

// Whether face f (its closure) holds the point.
inline bool faceContains(const TriangleMesh& mesh, int f, const SurfacePoint& p) {
  switch (p.kind) {
    case SurfacePoint::Kind::Vertex:
      return mesh.cornerOf(f, p.id) >= 0;
    case SurfacePoint::Kind::Edge:
      for (int k = 0; k < 3; ++k) {
        if (mesh.faceEdge(f, k) == p.id) return true;
      }
      return false;
    case SurfacePoint::Kind::Face:
      return f == p.id;
  }
  return false;
}

// Whether two surface points lie in the closure of a common face; if so and
// `face` is not null, stores one such face.
bool shareFace(const TriangleMesh& mesh, const SurfacePoint& a, const SurfacePoint& b,
               int* face = nullptr);

// Barycentric coordinates of p in face f (p must lie in the closure of f).
std::array<double, 3> barycentricIn(const TriangleMesh& mesh, const SurfacePoint& p, int f);

}  // namespace geodesic
