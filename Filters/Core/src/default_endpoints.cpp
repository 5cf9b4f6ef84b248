#include "geodesic/default_endpoints.h"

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
  result.component = 0;
  for (int c = 1; c < static_cast<int>(area.size()); ++c) {
    if (area[c] > area[result.component]) result.component = c;
  }
  result.componentArea = area[result.component];

  // Only vertices that a face uses: an isolated vertex is its own component.
  auto farthestFrom = [&mesh, &result](int from) {
    int best = from;
    double bestDistance = -1.0;
    for (int v = 0; v < mesh.numVertices(); ++v) {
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
