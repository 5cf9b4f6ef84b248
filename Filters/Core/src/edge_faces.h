// Every face of an edge, also at a non-manifold edge: the mesh stores two
// faces per edge, so those of a cut edge with three or more are found again
// among the faces around its first vertex. Internal to the core.
#pragma once

#include "geodesic/triangle_mesh.h"

namespace geodesic {

// Whether edge e has faces beyond the two the mesh stores for it (a
// non-manifold edge; a boundary edge is cut too, but has just one).
inline bool hasFurtherSheets(const TriangleMesh& mesh, int e) {
  return mesh.edgeFaces(e)[1] != TriangleMesh::kNone && mesh.isCutEdge(e);
}

// Calls pred(f) for the faces holding edge e until it returns true; returns
// whether it did. A point inside a non-manifold edge lies on all its sheets.
template <class Pred>
bool anyFaceOfEdge(const TriangleMesh& mesh, int e, Pred&& pred) {
  const auto& ef = mesh.edgeFaces(e);
  if (!hasFurtherSheets(mesh, e)) {
    for (int f : ef) {
      if (f != TriangleMesh::kNone && pred(f)) return true;
    }
    return false;
  }
  const int u = mesh.edgeVertices(e)[0];
  for (int i = mesh.incidentBegin(u); i < mesh.incidentEnd(u); ++i) {
    const int f = mesh.incidentFace(i);
    for (int k = 0; k < 3; ++k) {
      if (mesh.faceEdge(f, k) != e) continue;
      if (pred(f)) return true;
      break;
    }
  }
  return false;
}

}  // namespace geodesic
