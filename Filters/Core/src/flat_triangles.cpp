// Flat triangles replaced by their edges (flat_triangles.h): a mesh repair
// in the spirit of Botsch et al., "Polygon Mesh Processing" (2010), ch. 8,
// where degenerate "caps" are removed by splitting the edge they lie on.
#include "flat_triangles.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>
#include <unordered_set>
#include <utility>

#include "union_find.h"

namespace geodesic {
namespace {

constexpr auto edgeKey = FlatTriangleRepair::edgeKey;

}  // namespace

FlatTriangleRepair replaceFlatTriangles(const std::vector<Vec3>& positions,
                                        const std::vector<std::int64_t>& triangles,
                                        const std::vector<std::int64_t>& flat) {
  const int numFlat = static_cast<int>(flat.size());
  // Clusters: flat triangles joined through shared edges.
  std::vector<int> parent(numFlat);
  std::iota(parent.begin(), parent.end(), 0);
  {
    std::unordered_map<std::uint64_t, int> firstFlatOfEdge;
    for (int i = 0; i < numFlat; ++i) {
      const std::int64_t* t = &triangles[3 * flat[i]];
      for (int k = 0; k < 3; ++k) {
        auto inserted = firstFlatOfEdge.emplace(edgeKey(t[k], t[(k + 1) % 3]), i);
        if (!inserted.second) joinSets(parent, i, inserted.first->second);
      }
    }
  }
  std::unordered_map<int, std::vector<int>> members;  // cluster root -> its flat triangles
  for (int i = 0; i < numFlat; ++i) members[findRoot(parent, i)].push_back(i);

  // The corners inside each edge of a resolved cluster, in order from the
  // edge's smaller id to its larger.
  FlatTriangleRepair out;
  std::unordered_map<std::uint64_t, std::vector<std::int64_t>>& inside = out.cornersInside;
  std::vector<std::uint8_t> resolved(numFlat, 0);
  for (const auto& cluster : members) {
    std::vector<std::int64_t> corners;
    std::vector<std::pair<std::int64_t, std::int64_t>> edges;
    for (int i : cluster.second) {
      const std::int64_t* t = &triangles[3 * flat[i]];
      for (int k = 0; k < 3; ++k) {
        corners.push_back(t[k]);
        edges.emplace_back(std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]));
      }
    }
    std::sort(corners.begin(), corners.end());
    corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
    if (static_cast<int>(corners.size()) > kLargestFlatCluster) continue;
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    // The cluster's size sets how far from an edge a corner still counts as
    // on it: the degeneracy test lets a corner be 1e-12 of a triangle's
    // longest edge off its line, and a stack of slivers adds up.
    double longest = 0;
    for (const auto& e : edges) longest = std::max(longest, distance(positions[e.first], positions[e.second]));
    const double offLine = 1e-10 * longest;
    // Where the coordinates' rounding step is not far below that, which
    // corner lies on which edge is rounding noise (a mesh 1e4 times its size
    // from the origin, with caps at 1e-14): not resolved, the cluster is
    // left out, and certificates near it are withheld.
    double magnitude = 0;
    for (std::int64_t c : corners) {
      magnitude = std::max({magnitude, std::fabs(positions[c].x), std::fabs(positions[c].y),
                            std::fabs(positions[c].z)});
    }
    if (!(offLine > 64 * std::numeric_limits<double>::epsilon() * magnitude)) continue;
    std::vector<std::pair<std::uint64_t, std::vector<std::int64_t>>> onEdges;
    for (const auto& e : edges) {
      const Vec3 &a = positions[e.first], &b = positions[e.second];
      const Vec3 ab = b - a;
      const double length2 = norm2(ab);
      if (!(length2 > 0)) continue;
      std::vector<std::pair<double, std::int64_t>> along;
      for (std::int64_t c : corners) {
        if (c == e.first || c == e.second) continue;
        const double t = dot(positions[c] - a, ab) / length2;
        if (!(t > 0 && t < 1)) continue;
        if (distance(positions[c], a + ab * t) > offLine) continue;
        along.emplace_back(t, c);
      }
      if (along.empty()) continue;
      std::sort(along.begin(), along.end());
      onEdges.emplace_back(edgeKey(e.first, e.second), std::vector<std::int64_t>());
      for (const auto& p : along) onEdges.back().second.push_back(p.second);
    }
    // Resolved only if every flat triangle's middle corner was found inside
    // its longest edge: else its faces would not be joined.
    bool joined = true;
    for (int i : cluster.second) {
      const std::int64_t* t = &triangles[3 * flat[i]];
      int longestK = 0;
      double longestLength = -1;
      for (int k = 0; k < 3; ++k) {
        const double l = distance(positions[t[k]], positions[t[(k + 1) % 3]]);
        if (l > longestLength) longestLength = l, longestK = k;
      }
      const std::uint64_t key = edgeKey(t[longestK], t[(longestK + 1) % 3]);
      const std::int64_t middle = t[(longestK + 2) % 3];
      bool found = false;
      for (const auto& entry : onEdges) {
        if (entry.first == key) {
          found = std::find(entry.second.begin(), entry.second.end(), middle) != entry.second.end();
        }
      }
      joined = joined && found;
    }
    if (!joined) continue;
    for (auto& entry : onEdges) inside[entry.first] = std::move(entry.second);
    for (int i : cluster.second) resolved[i] = 1;
    out.resolved += static_cast<int>(cluster.second.size());
  }

  std::vector<std::uint8_t> isResolvedFlat(triangles.size() / 3, 0);
  for (int i = 0; i < numFlat; ++i) isResolvedFlat[flat[i]] = resolved[i];
  out.triangles.reserve(triangles.size() + 6 * inside.size());
  out.origin.reserve(triangles.size() / 3 + 2 * inside.size());
  // Each face: split along its first edge with corners inside, then its
  // pieces along their remaining such edges (at most three in all: the
  // pieces' new edges end at the opposite corner, off the line, and the
  // pieces of the split edge hold no corner inside).
  std::vector<std::array<std::int64_t, 3>> work;
  for (std::size_t t = 0; t < triangles.size() / 3; ++t) {
    if (isResolvedFlat[t]) continue;
    const std::int64_t* corners = &triangles[3 * t];
    if (corners[0] == corners[1] || corners[1] == corners[2] || corners[2] == corners[0]) {
      out.triangles.insert(out.triangles.end(), corners, corners + 3);
      out.origin.push_back(static_cast<int>(t));
      continue;
    }
    work.assign(1, {corners[0], corners[1], corners[2]});
    bool split = false;
    int splits = 0;  // a bound that no real input reaches, against loops
    while (!work.empty()) {
      const std::array<std::int64_t, 3> f = work.back();
      work.pop_back();
      int k = 0;
      const std::vector<std::int64_t>* points = nullptr;
      for (; k < 3 && !points && splits < 3 * kLargestFlatCluster; ++k) {
        if (f[k] == f[(k + 1) % 3]) continue;
        auto found = inside.find(edgeKey(f[k], f[(k + 1) % 3]));
        if (found != inside.end()) points = &found->second;
      }
      if (!points) {
        out.triangles.insert(out.triangles.end(), f.begin(), f.end());
        out.origin.push_back(static_cast<int>(t));
        continue;
      }
      --k;
      split = true;
      ++splits;
      const std::int64_t from = f[k], to = f[(k + 1) % 3], apex = f[(k + 2) % 3];
      std::vector<std::int64_t> chain;  // from, the corners inside, to
      chain.push_back(from);
      if (from < to) {
        chain.insert(chain.end(), points->begin(), points->end());
      } else {
        chain.insert(chain.end(), points->rbegin(), points->rend());
      }
      chain.push_back(to);
      // The pieces keep the face's orientation: (from, to, apex) becomes
      // (chain[i], chain[i + 1], apex).
      for (std::size_t i = 0; i + 1 < chain.size(); ++i) work.push_back({chain[i], chain[i + 1], apex});
    }
    out.splitFaces += split;
  }

  // A flat triangle joins what its three edges touch, its corners' faces
  // included (a face may meet the segment at a corner only, or along edges
  // of its own that no flat triangle shares). So it counts as replaced only
  // if every edge of it, cut at the corners inside, is now a chain of edges
  // of faces; otherwise it goes back into the list, for the builder to drop
  // as degenerate and list as lost (the global mode then takes its
  // certificates away near it).
  std::unordered_set<std::int64_t> cornersOfResolved;
  for (int i = 0; i < numFlat; ++i) {
    if (resolved[i]) cornersOfResolved.insert(&triangles[3 * flat[i]], &triangles[3 * flat[i]] + 3);
  }
  std::unordered_set<std::uint64_t> faceEdges;  // those between two such corners
  for (std::size_t t = 0; t < out.triangles.size(); t += 3) {
    for (int k = 0; k < 3; ++k) {
      const std::int64_t a = out.triangles[t + k], b = out.triangles[t + (k + 1) % 3];
      if (a != b && cornersOfResolved.count(a) && cornersOfResolved.count(b)) {
        faceEdges.insert(edgeKey(a, b));
      }
    }
  }
  for (int i = 0; i < numFlat; ++i) {
    if (!resolved[i]) continue;
    const std::int64_t* t = &triangles[3 * flat[i]];
    bool chained = true;
    for (int k = 0; k < 3 && chained; ++k) {
      const std::int64_t a = std::min(t[k], t[(k + 1) % 3]), b = std::max(t[k], t[(k + 1) % 3]);
      std::vector<std::int64_t> chain = {a};
      if (const std::vector<std::int64_t>* inner = out.cornersInsideEdge(a, b)) {
        chain.insert(chain.end(), inner->begin(), inner->end());
      }
      chain.push_back(b);
      for (std::size_t j = 0; j + 1 < chain.size() && chained; ++j) {
        chained = faceEdges.count(edgeKey(chain[j], chain[j + 1])) > 0;
      }
    }
    if (chained) continue;
    out.triangles.insert(out.triangles.end(), t, t + 3);
    out.origin.push_back(static_cast<int>(flat[i]));
    --out.resolved;
  }
  return out;
}

}  // namespace geodesic
