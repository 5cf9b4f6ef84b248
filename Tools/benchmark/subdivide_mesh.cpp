// Midpoint (1 -> 4) subdivision of an OBJ triangle mesh, to make the
// benchmark's meshes of millions of triangles from the real ones.
//
//   subdivide_mesh input.obj output.obj [levels]
//
// Each triangle (a, b, c) becomes (a, m_ab, m_ca), (m_ab, b, m_bc),
// (m_ca, m_bc, c), (m_ab, m_bc, m_ca) with the edge midpoints m. The new
// triangles are coplanar with the old one, so the surface (and every geodesic
// distance on it) is unchanged. Original points keep their ids (unreferenced
// ones included) and midpoints are appended, so a vertex id of the input
// names the same point in the output: reference lengths between input
// vertices stay valid on the subdivided mesh.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "mesh_io.h"

namespace {

using Ids = std::vector<std::int64_t>;

void subdivideOnce(std::vector<double>& points, Ids& triangles) {
  const std::int64_t numPoints = static_cast<std::int64_t>(points.size() / 3);
  const std::size_t numTriangles = triangles.size() / 3;
  // Undirected edges as sorted (min, max) keys; the midpoint of the edge at
  // rank r in the sorted unique list gets id numPoints + r.
  std::vector<std::pair<std::int64_t, std::int64_t>> edges;
  edges.reserve(3 * numTriangles);
  for (std::size_t t = 0; t < numTriangles; ++t) {
    for (int k = 0; k < 3; ++k) {
      const std::int64_t u = triangles[3 * t + k], v = triangles[3 * t + (k + 1) % 3];
      edges.emplace_back(std::min(u, v), std::max(u, v));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  auto midpointId = [&](std::int64_t u, std::int64_t v) {
    const std::pair<std::int64_t, std::int64_t> key(std::min(u, v), std::max(u, v));
    const auto it = std::lower_bound(edges.begin(), edges.end(), key);
    return numPoints + static_cast<std::int64_t>(it - edges.begin());
  };
  points.reserve(points.size() + 3 * edges.size());
  for (const auto& e : edges) {
    for (int c = 0; c < 3; ++c) {
      points.push_back(0.5 * (points[3 * e.first + c] + points[3 * e.second + c]));
    }
  }
  Ids out;
  out.reserve(4 * triangles.size());
  for (std::size_t t = 0; t < numTriangles; ++t) {
    const std::int64_t a = triangles[3 * t], b = triangles[3 * t + 1], c = triangles[3 * t + 2];
    const std::int64_t ab = midpointId(a, b), bc = midpointId(b, c), ca = midpointId(c, a);
    out.insert(out.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
  }
  triangles.swap(out);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: %s input.obj output.obj [levels (default 1)]\n", argv[0]);
    return 2;
  }
  const int levels = argc == 4 ? std::atoi(argv[3]) : 1;
  if (levels < 1 || levels > 6) {
    std::fprintf(stderr, "subdivide_mesh: levels must be 1..6, got '%s'\n", argv[3]);
    return 2;
  }
  std::vector<double> points;
  Ids triangles;
  std::string error;
  if (!geodesic::bench::readObj(argv[1], points, triangles, error)) {
    std::fprintf(stderr, "subdivide_mesh: %s\n", error.c_str());
    return 1;
  }
  for (std::int64_t id : triangles) {
    if (id < 0 || id >= static_cast<std::int64_t>(points.size() / 3)) {
      std::fprintf(stderr, "subdivide_mesh: %s has a face index out of range\n", argv[1]);
      return 1;
    }
  }
  for (int level = 0; level < levels; ++level) subdivideOnce(points, triangles);
  if (!geodesic::bench::writeObj(argv[2], points, triangles, error)) {
    std::fprintf(stderr, "subdivide_mesh: %s\n", error.c_str());
    return 1;
  }
  std::printf("subdivide_mesh: %s -> %s: %zu points, %zu triangles\n", argv[1], argv[2],
              points.size() / 3, triangles.size() / 3);
  return 0;
}
