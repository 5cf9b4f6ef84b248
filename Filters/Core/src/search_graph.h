// The graph the initial-path search (edge_path.h) runs on, built once per
// mesh and then only read: the mesh vertices renumbered in Morton (Z-order)
// order of their positions, each with its positions and its arcs (the edges
// of the mesh, then the links across faces) in one contiguous array.
//
// Why: the A* search is memory-bound. In the mesh's own numbering the
// neighbours of a vertex lie anywhere in memory, so every relaxed arc misses
// the cache for the neighbour's position, its search state and its adjacency.
// In Morton order vertices close in space are close in memory, and one
// vertex's arcs (targets and weights) are read in one go. The landmark
// distances of both graphs (landmark_bounds.h) are part of it: the search's
// lower bounds around curved surfaces.
//
// The graph is immutable once built: several searches (one per thread, each
// with its own scratch state) may share one through a
// std::shared_ptr<const SearchGraph>.
#pragma once

#include <algorithm>
#include <cstddef>
#include <memory>
#include <vector>

#include "geodesic/triangle_mesh.h"
#include "geodesic/vec3.h"
#include "landmark_bounds.h"

namespace geodesic {

// The link from the vertex at `corner` of face f across the opposite edge to
// the far corner of the face beyond it: the straight line between the two in
// the two faces unfolded. Returns the crossing parameter (along edgeVertices
// order of `edge`), or a negative value when there is no face beyond or the
// unfolded line misses the edge; sets `edge`, the far `vertex` and the link's
// `length`.
double acrossLink(const TriangleMesh& mesh, int f, int corner, int& edge, int& vertex,
                  double& length);
// The straight line from c to d across the segment (a, b), with c and d on
// either side in the two triangles unfolded: its crossing parameter from a
// to b, or a negative value when it misses the segment; sets its `length`.
double unfoldedCrossing(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                        double& length);

class SearchGraph {
 public:
  // One arc of the search graph; `length` is a search weight only (float, to
  // keep arcs small): lengths the search reports are recomputed in double.
  struct Arc {
    int to;  // search id of the head
    float length;
  };

  // Meshes of fewer vertices get no landmarks: their whole search settles a
  // few hundred vertices, and the straight-line bound alone keeps the
  // tie-breaking of equally long edge paths that Global.AroundAHoleTheShorterSide
  // (a 289-vertex grid) depends on.
  static constexpr int kLandmarksFrom = 1000;

  // `threads`: 1 builds on the calling thread alone; otherwise the two
  // graphs' landmarks are built on two threads when there are two cores.
  explicit SearchGraph(const TriangleMesh& mesh, int threads = 0);

  int numVertices() const { return static_cast<int>(meshId_.size()); }
  // Vertex numbering: search id <-> mesh id.
  int searchId(int meshVertex) const { return searchId_[meshVertex]; }
  int meshId(int searchVertex) const { return meshId_[searchVertex]; }
  const Vec3& position(int s) const { return positions_[s]; }

  // Arcs of s: [arcBegin, acrossBegin) along mesh edges, then
  // [acrossBegin, arcEnd) across faces.
  int arcBegin(int s) const { return arcBegin_[s]; }
  int acrossBegin(int s) const { return acrossBegin_[s]; }
  int arcEnd(int s) const { return arcBegin_[s + 1]; }
  const Arc& arc(int a) const { return arcs_[a]; }
  // The vertex whose arcs hold arc a (a binary search: for tracing a path back).
  int arcTail(int a) const {
    return static_cast<int>(std::upper_bound(arcBegin_.begin(), arcBegin_.end(), a) -
                            arcBegin_.begin()) - 1;
  }
  // Asks the processor to fetch the arcs of s (two cache lines: about 12 of
  // 8 bytes across faces, 6 along edges). A search calls it when it queues
  // s: they are read when s is popped, usually long after, and are then in
  // cache (the initial-path search 15% faster, the landmarks' Dijkstra
  // searches 25-30%). No-op where the compiler has no such hint (MSVC).
  void prefetchArcs(int s) const {
#if defined(__GNUC__) || defined(__clang__)
    const char* arcs = reinterpret_cast<const char*>(&arcs_[arcBegin_[s]]);
    __builtin_prefetch(arcs);
    __builtin_prefetch(arcs + 64);
#else
    (void)s;
#endif
  }

  // Lower bounds of distances in the graph with the links across faces, or
  // in the edge graph.
  const LandmarkBounds& landmarks(bool acrossFaces) const {
    return acrossFaces ? acrossLandmarks_ : edgeLandmarks_;
  }

  // Heap memory of the graph, in bytes.
  std::size_t memoryBytes() const;

 private:
  std::vector<int> searchId_, meshId_;
  std::vector<Vec3> positions_;
  std::vector<int> arcBegin_;     // numVertices() + 1 entries
  std::vector<int> acrossBegin_;  // numVertices() entries
  std::vector<Arc> arcs_;
  LandmarkBounds acrossLandmarks_, edgeLandmarks_;
};

}  // namespace geodesic
