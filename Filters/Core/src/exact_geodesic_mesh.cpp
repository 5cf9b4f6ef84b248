// What the exact search (exact_geodesic.h) computes once per mesh: which
// vertices are pseudo-sources (Mitchell-Mount-Papadimitriou: where shortest
// paths can bend), the edge lengths, and each face's corners in the frames
// of its edges; and where a saddle reached by a straight ray emits (its
// shadow).
#include <cmath>

#include "exact_geodesic.h"
#include "unfolding.h"

namespace geodesic {
namespace {

using unfolding::placeAbove;
using unfolding::Vec2;

constexpr double kTwoPi = 6.283185307179586;
// A vertex whose angle sum exceeds 2 pi by more than this is a saddle. Below
// it the shadow behind the vertex is narrower than 1e-11 rad: the distances
// found there are longer than exact by at most 1e-11 of their length.
constexpr double kSaddleExcess = 1e-11;

}  // namespace

void ExactGeodesicSearch::prepareMesh() {
  const int n = mesh_.numVertices();
  pseudoSource_.assign(n, 0);
  std::vector<double> angle(n, 0.0);
  std::vector<int> boundaryEdges(n, 0);
  for (int f = 0; f < mesh_.numFaces(); ++f) {
    const auto& fv = mesh_.faceVertices(f);
    for (int k = 0; k < 3; ++k) {
      const Vec3& p = mesh_.position(fv[k]);
      const Vec3 a = mesh_.position(fv[(k + 1) % 3]) - p;
      const Vec3 b = mesh_.position(fv[(k + 2) % 3]) - p;
      angle[fv[k]] += std::atan2(norm(cross(a, b)), dot(a, b));
      const int e = mesh_.faceEdge(f, k);
      if (!mesh_.isCutEdge(e)) continue;
      if (mesh_.edgeFaces(e)[1] == TriangleMesh::kNone) {  // a boundary edge (one face)
        ++boundaryEdges[fv[k]];
        ++boundaryEdges[fv[(k + 1) % 3]];
      } else {  // non-manifold: the sheets meet only along it
        pseudoSource_[fv[k]] = kOtherPseudoSource;
        pseudoSource_[fv[(k + 1) % 3]] = kOtherPseudoSource;
      }
    }
  }
  for (int v = 0; v < n; ++v) {
    if (pseudoSource_[v] || mesh_.vertexFace(v) == TriangleMesh::kNone) continue;
    const int incident = mesh_.incidentEnd(v) - mesh_.incidentBegin(v);
    if (boundaryEdges[v] != 0 && boundaryEdges[v] != 2) {
      pseudoSource_[v] = kOtherPseudoSource;  // several open fans meet here
      continue;
    }
    // Walk v's fan from a face on the boundary (or any face when there is
    // none) until it closes or ends at the boundary again; fewer faces than
    // incident means several fans meet at v (a path can pass between them).
    int start = mesh_.vertexFace(v), entered = TriangleMesh::kNone;
    if (boundaryEdges[v] == 2) {
      for (int i = mesh_.incidentBegin(v); i < mesh_.incidentEnd(v) && entered < 0; ++i) {
        const int f = mesh_.incidentFace(i), c = mesh_.cornerOf(f, v);
        for (int k : {c, (c + 2) % 3}) {
          if (mesh_.faceAcross(f, k) == TriangleMesh::kNone) {
            start = f;
            entered = mesh_.faceEdge(f, k);
          }
        }
      }
    }
    int f = start, count = 0;
    do {
      ++count;
      const int c = mesh_.cornerOf(f, v);
      const int k = mesh_.faceEdge(f, c) != entered ? c : (c + 2) % 3;
      entered = mesh_.faceEdge(f, k);
      f = mesh_.faceAcross(f, k);
    } while (f != TriangleMesh::kNone && f != start && count <= incident);
    if (count != incident) {
      pseudoSource_[v] = kOtherPseudoSource;
    } else if (boundaryEdges[v] == 2) {
      // A boundary vertex bends shortest paths only where the surface turns
      // around it by more than pi (a reflex corner); at or below pi no
      // shortest path passes through it (rays beside it reach everything).
      if (angle[v] > M_PI + kSaddleExcess) pseudoSource_[v] = kOtherPseudoSource;
    } else if (angle[v] > kTwoPi + kSaddleExcess) {
      pseudoSource_[v] = kSaddle;
    }
  }
  edgeLength_.resize(mesh_.numEdges());
  for (int e = 0; e < mesh_.numEdges(); ++e) {
    const auto& ev = mesh_.edgeVertices(e);
    edgeLength_[e] = distance(mesh_.position(ev[0]), mesh_.position(ev[1]));
  }
  apexInFrame_.resize(3 * std::size_t(mesh_.numFaces()));
  for (int f = 0; f < mesh_.numFaces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int e = mesh_.faceEdge(f, k);
      const auto& ev = mesh_.edgeVertices(e);
      const Vec3& apex = mesh_.position(mesh_.faceVertices(f)[(k + 2) % 3]);
      const Vec2 a = placeAbove(apex, mesh_.position(ev[0]), mesh_.position(ev[1]), edgeLength_[e]);
      apexInFrame_[3 * std::size_t(f) + k] = {a.x, a.y};
    }
  }
  prepared_ = true;
}

bool ExactGeodesicSearch::emitShadow(int v, double d) {
  // Copies: emitting adds windows (windows_ may reallocate) and distances.
  const Origin origin = vertexOrigin_[v];
  if (pseudoSource_[v] != kSaddle || !origin.straight || origin.window < 0) return false;
  const Window w = windows_[origin.window];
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

}  // namespace geodesic
