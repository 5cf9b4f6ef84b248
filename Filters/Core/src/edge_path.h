// Initial path: the shortest path through mesh edges between two surface
// points (Eberly, Section 5), with the end points inserted virtually: a face
// point is joined to the 3 corners of its face (the 1->3 split), an edge point
// to the 2 ends of its edge and the 2 opposite corners (the 2->4 split).
// A* search with the larger of the Euclidean distance to the target and the
// landmarks' bound (landmark_bounds.h) as heuristic (neither overestimates a
// path of the graph, so the result is the Dijkstra path).
//
// Optionally the graph also joins the two vertices opposite each interior
// edge when the straight line between them, in the two faces unfolded, crosses
// that edge (a path <c, point on edge, d> of the surface). This finer graph
// starts the relaxation closer to the geodesic, which more often ends in the
// globally shortest class of paths.
//
// The search runs on a SearchGraph (search_graph.h: the vertices in spatial
// order, both kinds of arcs), read-only and shareable; the per-query state
// (VertexState, the heap) belongs to each EdgePathSearch.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "geodesic/status.h"
#include "geodesic/surface_point.h"
#include "geodesic/triangle_mesh.h"
#include "radix_heap.h"
#include "search_graph.h"

namespace geodesic {

class EdgePathSearch {
 public:
  // The search graph is built on the first query unless one (of the same
  // mesh) is given: searches on one mesh, e.g. one per thread, can share it.
  explicit EdgePathSearch(const TriangleMesh& mesh,
                          std::shared_ptr<const SearchGraph> graph = nullptr);

  // On success `path` is [source, v_1, ..., v_m, target] (the source or target
  // appears once when it is itself a vertex) and `length` its length (of the
  // polyline, in double precision). Points sharing a face give the direct
  // segment [source, target].
  Status shortestPath(const SurfacePoint& source, const SurfacePoint& target,
                      std::vector<SurfacePoint>& path, double& length, bool acrossFaces = false);

  // The read-only search graph, built now if it was not yet (with up to
  // `threads` threads, SearchGraph's constructor): hand it to other searches
  // of the same mesh.
  std::shared_ptr<const SearchGraph> graph(int threads = 0);

  // Heap memory held by the search: its scratch state and the graph (which
  // may be shared with other searches).
  std::size_t memoryBytes() const;
  // The part of it that is this search's own (not the shared graph).
  std::size_t scratchBytes() const;

  // Number of vertices settled by the last call (for benchmarks).
  int settledVertices() const { return settled_; }

 private:
  struct Link {
    int vertex;  // search id
    double cost;
  };
  // The checks before a search and the end points' links; done: the points
  // share a face, `direct` is the segment joining them.
  Status prepare(const SurfacePoint& source, const SurfacePoint& target,
                 std::vector<SurfacePoint>& direct, bool& done);
  // A* from the `starts` links towards the `goals` links (at `goal`); returns
  // the vertex the best path leaves for the goal (kNone: none) and its length
  // `best`.
  int search(const std::vector<Link>& starts, const std::vector<Link>& goals, const Vec3& goal,
             bool acrossFaces, double& best);
  // The path from source to target through the parents of `last`.
  void trace(const SurfacePoint& source, const SurfacePoint& target, int last,
             std::vector<SurfacePoint>& path, double& length);
  static Status noEdgePath();
  // Graph vertices a surface point is virtually joined to, with segment lengths.
  void links(const SurfacePoint& p, std::vector<Link>& out) const;
  // The crossing of the link across faces from mesh vertex u to w, the
  // shortest such link when several faces join them.
  SurfacePoint acrossCrossing(int u, int w) const;

  const TriangleMesh& mesh_;
  std::shared_ptr<const SearchGraph> graph_;
  // Search state of one vertex (by search id), 24 bytes (the search is
  // memory-bound, and the state is allocated for every vertex).
  struct VertexState {
    double dist;       // tentative distance from the source
    double heuristic;  // Euclidean distance to the target, computed once
    // The arc from the previous vertex on the path (which it tells, and
    // whether the step was along an edge or across faces), or kNone.
    int parentArc;
    // 2 g + 1 when set in generation g and settled, 2 g when set only.
    std::uint32_t stamp;
  };
  std::vector<VertexState> state_;
  std::uint32_t generation_ = 0;  // below 2^31
  int settled_ = 0;
  RadixHeap heap_;
  std::vector<Link> sourceLinks_, targetLinks_;
  std::vector<int> chain_;
};

// Mesh vertex nearest to a surface point among those it touches (for
// component checks).
int anyVertexOf(const TriangleMesh& mesh, const SurfacePoint& p);

}  // namespace geodesic
