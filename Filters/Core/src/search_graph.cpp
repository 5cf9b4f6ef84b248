// Construction of the search graph: Morton renumbering (spatial_order.h), then the arcs of
// each vertex (mesh edges, then links across faces) in one array, then the
// landmark distances.
#include "search_graph.h"

#include "core_threads.h"
#include "spatial_order.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <system_error>
#include <thread>
#include <utility>

namespace geodesic {
namespace {

// Landmarks per graph. On the bunny-1M pairs (search alone, median per pair)
// 2 and 2 take 68 ms to 24, 2 and 3 to 22.6, 4 and 4 to 19; each costs 0.07
// (edges) to 0.09 s (across faces) per million triangles at setup, doubled
// when the other core is busy, and setup is to stay under 1 s per million.
constexpr int kAcrossLandmarks = 2;
constexpr int kEdgeLandmarks = 2;

}  // namespace

double unfoldedCrossing(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                        double& length) {
  // Unfold: a at the origin, b on the x axis, c above, d below.
  const Vec3 ab = b - a;
  const double lab = norm(ab);
  const Vec3 ac = c - a, ad = d - a;
  const double cx = dot(ac, ab) / lab, cy = norm(cross(ab, ac)) / lab;
  const double dx = dot(ad, ab) / lab, dy = norm(cross(ab, ad)) / lab;
  if (!(cy + dy > 0)) return -1;
  const double x = cx + (dx - cx) * cy / (cy + dy);
  const double t = x / lab;
  if (!(t > 1e-9 && t < 1 - 1e-9)) return -1;
  length = std::sqrt((dx - cx) * (dx - cx) + (cy + dy) * (cy + dy));
  return t;
}

double acrossLink(const TriangleMesh& mesh, int f, int corner, int& edge, int& vertex,
                  double& length) {
  const int k = (corner + 1) % 3;  // the edge opposite the corner
  const int g = mesh.faceAcross(f, k);
  if (g == TriangleMesh::kNone) return -1;
  const auto& fv = mesh.faceVertices(f);
  const int a = fv[k], b = fv[(k + 1) % 3];
  const auto& gv = mesh.faceVertices(g);
  vertex = gv[0] != a && gv[0] != b ? gv[0] : (gv[1] != a && gv[1] != b ? gv[1] : gv[2]);
  edge = mesh.faceEdge(f, k);
  const double t = unfoldedCrossing(mesh.position(a), mesh.position(b),
                                    mesh.position(fv[corner]), mesh.position(vertex), length);
  if (t < 0) return -1;
  return mesh.edgeVertices(edge)[0] == a ? t : 1 - t;
}

SearchGraph::SearchGraph(const TriangleMesh& mesh, int threads) {
  const int n = mesh.numVertices();
  // A mesh built in spatial order is in this order already (the same
  // function of the same positions): not sorted again.
  if (mesh.vertexOrder() == TriangleMesh::VertexOrder::Spatial) {
    meshId_.resize(n);
    std::iota(meshId_.begin(), meshId_.end(), 0);
  } else if (n > 0) {
    meshId_ = mortonOrder(&mesh.position(0), n);
  }
  searchId_.resize(n);
  positions_.resize(n);
  for (int s = 0; s < n; ++s) {
    searchId_[meshId_[s]] = s;
    positions_[s] = mesh.position(meshId_[s]);
  }
  // Room for every possible arc first (a vertex has at most one link across
  // each of its faces), the links filled in face order, then compacted: one
  // pass over the faces instead of one to count and one to fill.
  arcBegin_.assign(n + 1, 0);
  acrossBegin_.resize(n);
  for (int s = 0; s < n; ++s) {
    const int v = meshId_[s];
    arcBegin_[s + 1] = arcBegin_[s] + (mesh.neighborEnd(v) - mesh.neighborBegin(v)) +
                       (mesh.incidentEnd(v) - mesh.incidentBegin(v));
  }
  arcs_.resize(arcBegin_[n]);
  std::vector<int> fill(n);
  for (int s = 0; s < n; ++s) {
    const int v = meshId_[s];
    int a = arcBegin_[s];
    for (int i = mesh.neighborBegin(v); i < mesh.neighborEnd(v); ++i) {
      const int w = searchId_[mesh.neighbor(i)];
      arcs_[a++] = {w, static_cast<float>(distance(positions_[s], positions_[w]))};
    }
    acrossBegin_[s] = fill[s] = a;
  }
  // A link joins the two corners opposite an interior edge, in both
  // directions: computed once per edge, from the face with the lower id.
  for (int f = 0; f < mesh.numFaces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int g = mesh.faceAcross(f, k);
      if (g == TriangleMesh::kNone || g < f) continue;
      // What acrossLink(mesh, f, corner) computes, without the edge (not
      // needed here): the search positions are the mesh's, in Morton order.
      const auto& fv = mesh.faceVertices(f);
      const int a = fv[k], b = fv[(k + 1) % 3], c = fv[(k + 2) % 3];  // c opposite edge k
      const auto& gv = mesh.faceVertices(g);
      const int w = gv[0] != a && gv[0] != b ? gv[0] : (gv[1] != a && gv[1] != b ? gv[1] : gv[2]);
      const int sa = searchId_[a], sb = searchId_[b], sc = searchId_[c], sw = searchId_[w];
      double length;
      if (unfoldedCrossing(positions_[sa], positions_[sb], positions_[sc], positions_[sw],
                           length) < 0) {
        continue;
      }
      const float weight = static_cast<float>(length);
      arcs_[fill[sc]++] = {sw, weight};
      arcs_[fill[sw]++] = {sc, weight};
    }
  }
  int out = 0;
  for (int s = 0; s < n; ++s) {
    const int begin = arcBegin_[s], plainEnd = acrossBegin_[s];
    arcBegin_[s] = out;
    for (int a = begin; a < plainEnd; ++a) arcs_[out++] = arcs_[a];
    acrossBegin_[s] = out;
    for (int a = plainEnd; a < fill[s]; ++a) arcs_[out++] = arcs_[a];
  }
  arcBegin_[n] = out;
  arcs_.resize(out);
  // The room left is the links that do not unfold (a non-convex quad) and
  // the boundary's: 0.2% of it on bunny-4M. Shrinking would copy every arc
  // to fresh pages, whose first touch costs here about 15 times the writes
  // themselves (0.4-0.6 s of bunny-4M's setup to give back 0.5 MB), so only
  // a room worth that is given back.
  if (arcs_.capacity() - arcs_.size() > arcs_.capacity() / 16) arcs_.shrink_to_fit();
  // Small meshes get none: their searches take well under a millisecond
  // (and keep the tie-breaking of the straight-line heuristic, on which the
  // shortest edge paths of the tests' regular grids depend).
  if (n < kLandmarksFrom) return;
  // The landmarks' full Dijkstra searches are most of the graph's build
  // time: the two graphs' on two threads when there are two cores and the
  // caller allows it. Without a thread (one allowed, one core, or none to be
  // had) they run one after the other; the thread is joined however this
  // function is left.
  auto buildAcross = [&] { acrossLandmarks_ = LandmarkBounds(*this, mesh, true, kAcrossLandmarks); };
  struct JoinedThread {
    std::thread thread;
    ~JoinedThread() {
      if (thread.joinable()) thread.join();
    }
  } across;
  if (threads != 1 && std::thread::hardware_concurrency() > 1) {
    try {
      across.thread = startThread(buildAcross);
    } catch (const std::system_error&) {
    }
  }
  if (!across.thread.joinable()) buildAcross();
  edgeLandmarks_ = LandmarkBounds(*this, mesh, false, kEdgeLandmarks);
}

std::size_t SearchGraph::memoryBytes() const {
  return (searchId_.capacity() + meshId_.capacity() + arcBegin_.capacity() +
          acrossBegin_.capacity()) *
             sizeof(int) +
         positions_.capacity() * sizeof(Vec3) + arcs_.capacity() * sizeof(Arc) +
         acrossLandmarks_.memoryBytes() + edgeLandmarks_.memoryBytes();
}

}  // namespace geodesic
