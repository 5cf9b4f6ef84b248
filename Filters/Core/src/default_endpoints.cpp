#include "geodesic/default_endpoints.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace geodesic {

DefaultEndpoints findDefaultEndpoints(const TriangleMesh& mesh) {
  DefaultEndpoints result;
  if (mesh.numFaces() == 0) return result;

  std::vector<double> area(static_cast<std::size_t>(mesh.numComponents()), 0.0);
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const auto& v = mesh.faceVertices(f);
    const Vec3 a = mesh.position(v[0]);
    const double twiceArea = norm(cross(mesh.position(v[1]) - a, mesh.position(v[2]) - a));
    area[mesh.component(v[0])] += 0.5 * twiceArea;
  }
  // Vertices are visited in input order and ties go to the piece whose first
  // input point comes first, so that the same input points are chosen however
  // the mesh numbers its vertices (TriangleMesh::VertexOrder). Areas summed
  // in another face order differ in their last bits: within 1e-12 they tie.
  const int n = mesh.numVertices();
  std::vector<int> firstPoint(area.size(), n);
  for (int i = n - 1; i >= 0; --i) {
    const int v = mesh.meshVertex(i);
    if (mesh.vertexFace(v) != TriangleMesh::kNone) firstPoint[mesh.component(v)] = i;
  }
  result.component = TriangleMesh::kNone;
  for (int c = 0; c < static_cast<int>(area.size()); ++c) {
    if (firstPoint[c] == n) continue;  // an isolated vertex
    if (result.component == TriangleMesh::kNone) {
      result.component = c;
      continue;
    }
    const double best = area[result.component];
    const bool tie = std::abs(area[c] - best) <= 1e-12 * std::max(area[c], best);
    if (tie ? firstPoint[c] < firstPoint[result.component] : area[c] > best) result.component = c;
  }
  result.componentArea = area[result.component];

  // Only vertices that a face uses: an isolated vertex is its own component.
  auto farthestFrom = [&mesh, &result, n](int from) {
    int best = from;
    double bestDistance = -1.0;
    for (int i = 0; i < n; ++i) {
      const int v = mesh.meshVertex(i);
      if (mesh.component(v) != result.component || mesh.vertexFace(v) == TriangleMesh::kNone) {
        continue;
      }
      const double d = from == TriangleMesh::kNone ? 0.0 : distance(mesh.position(from), mesh.position(v));
      if (d > bestDistance) {
        bestDistance = d;
        best = v;
      }
    }
    return best;
  };
  const int first = farthestFrom(TriangleMesh::kNone);  // the piece's first vertex
  result.start = farthestFrom(first);
  result.end = farthestFrom(result.start);
  return result;
}

}  // namespace geodesic
