#include "geodesic/surface_point.h"

#include <algorithm>

#include "edge_faces.h"

namespace geodesic {

SurfacePoint simplify(const TriangleMesh& mesh, const SurfacePoint& p, double eps) {
  if (p.kind == SurfacePoint::Kind::Edge) {
    const auto& ev = mesh.edgeVertices(p.id);
    if (p.edgeT() <= eps) return SurfacePoint::atVertex(ev[0]);
    if (p.edgeT() >= 1 - eps) return SurfacePoint::atVertex(ev[1]);
    return p;
  }
  if (p.kind != SurfacePoint::Kind::Face) return p;
  const auto& fv = mesh.faceVertices(p.id);
  std::array<double, 3> b = p.coords;
  for (double& w : b) w = std::max(0.0, w);
  const double sum = b[0] + b[1] + b[2];
  for (double& w : b) w /= sum;
  int nonZero = 0, last = 0;
  for (int k = 0; k < 3; ++k) {
    if (b[k] > eps) {
      ++nonZero;
      last = k;
    }
  }
  if (nonZero <= 1) return SurfacePoint::atVertex(fv[last]);
  if (nonZero == 3) return SurfacePoint::inFace(p.id, b[0], b[1], b[2]);
  // On edge k (from corner k to corner k+1) where the opposite weight is zero.
  for (int k = 0; k < 3; ++k) {
    const int opposite = (k + 2) % 3;
    if (b[opposite] > eps) continue;
    const int e = mesh.faceEdge(p.id, k);
    // A point on a cut (non-manifold) edge keeps its face: the edge alone
    // does not say on which sheet it lies.
    if (hasFurtherSheets(mesh, e)) {
      return SurfacePoint::inFace(p.id, b[0], b[1], b[2]);
    }
    const double towardNext = b[(k + 1) % 3] / (b[k] + b[(k + 1) % 3]);
    const bool forward = mesh.edgeVertices(e)[0] == fv[k];
    return SurfacePoint::onEdge(e, forward ? towardNext : 1 - towardNext);
  }
  return p;
}

bool shareFace(const TriangleMesh& mesh, const SurfacePoint& a, const SurfacePoint& b, int* face) {
  if (a.kind == SurfacePoint::Kind::Vertex && b.kind == SurfacePoint::Kind::Vertex) {
    if (a.id == b.id) {
      if (face) *face = mesh.vertexFace(a.id);
      return mesh.vertexFace(a.id) != TriangleMesh::kNone;
    }
    const int e = mesh.findEdge(a.id, b.id);
    if (e == TriangleMesh::kNone) return false;
    if (face) *face = mesh.edgeFaces(e)[0];
    return true;
  }
  if (a.kind == SurfacePoint::Kind::Edge && b.kind == SurfacePoint::Kind::Edge) {
    // The common case of the relaxation's clean-up, by the two face lists
    // alone: a face of a's list that is in b's holds both.
    const auto& fa = mesh.edgeFaces(a.id);
    const auto& fb = mesh.edgeFaces(b.id);
    for (int f : fa) {
      if (f != TriangleMesh::kNone && (f == fb[0] || f == fb[1])) {
        if (face) *face = f;
        return true;
      }
    }
    // Two faces at most per edge, unless one is non-manifold: then its other
    // sheets are searched below.
    if (!hasFurtherSheets(mesh, a.id) && !hasFurtherSheets(mesh, b.id)) return false;
  }
  const SurfacePoint& p = (a.kind == SurfacePoint::Kind::Vertex) ? b : a;
  const SurfacePoint& q = (a.kind == SurfacePoint::Kind::Vertex) ? a : b;
  auto holdsQ = [&](int f) {
    if (!faceContains(mesh, f, q)) return false;
    if (face) *face = f;
    return true;
  };
  if (p.kind == SurfacePoint::Kind::Face) return holdsQ(p.id);
  return anyFaceOfEdge(mesh, p.id, holdsQ);  // every sheet of a non-manifold edge
}

std::array<double, 3> barycentricIn(const TriangleMesh& mesh, const SurfacePoint& p, int f) {
  const auto& fv = mesh.faceVertices(f);
  std::array<double, 3> b{{0, 0, 0}};
  switch (p.kind) {
    case SurfacePoint::Kind::Vertex:
      b[std::max(0, mesh.cornerOf(f, p.id))] = 1;
      return b;
    case SurfacePoint::Kind::Edge: {
      const auto& ev = mesh.edgeVertices(p.id);
      const int c0 = mesh.cornerOf(f, ev[0]), c1 = mesh.cornerOf(f, ev[1]);
      if (c0 >= 0 && c1 >= 0) {
        b[c0] = 1 - p.edgeT();
        b[c1] = p.edgeT();
        return b;
      }
      break;
    }
    case SurfacePoint::Kind::Face:
      if (p.id == f) return p.coords;
      break;
  }
  // Not in the closure of f: least-squares barycentric of the position.
  const Vec3 x = positionOf(mesh, p);
  const Vec3 a = mesh.position(fv[0]), e1 = mesh.position(fv[1]) - a,
             e2 = mesh.position(fv[2]) - a, d = x - a;
  const double d11 = dot(e1, e1), d12 = dot(e1, e2), d22 = dot(e2, e2);
  const double r1 = dot(d, e1), r2 = dot(d, e2), det = d11 * d22 - d12 * d12;
  const double u = (d22 * r1 - d12 * r2) / det, v = (d11 * r2 - d12 * r1) / det;
  return {{1 - u - v, u, v}};
}

}  // namespace geodesic
