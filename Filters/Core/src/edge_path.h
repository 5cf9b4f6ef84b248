// Initial path: the shortest path through mesh edges between two surface
// points (Eberly, Section 5), with the end points inserted virtually: a face
// point is joined to the 3 corners of its face (the 1->3 split), an edge point
// to the 2 ends of its edge and the 2 opposite corners (the 2->4 split).
// A* search with the Euclidean distance to the target as heuristic (it never
// overestimates an edge path, so the result is the Dijkstra path).
//
// Optionally the graph also joins the two vertices opposite each interior
// edge when the straight line between them, in the two faces unfolded, crosses
// that edge (a path <c, point on edge, d> of the surface). This finer graph
// starts the relaxation closer to the geodesic, which more often ends in the
// globally shortest class of paths.
#pragma once

#include <cstdint>
#include <vector>

#include "geodesic/status.h"
#include "geodesic/surface_point.h"
#include "geodesic/triangle_mesh.h"

namespace geodesic {

class EdgePathSearch {
 public:
  explicit EdgePathSearch(const TriangleMesh& mesh);

  // On success `path` is [source, v_1, ..., v_m, target] (the source or target
  // appears once when it is itself a vertex) and `length` its length. Points
  // sharing a face give the direct segment [source, target].
  Status shortestPath(const SurfacePoint& source, const SurfacePoint& target,
                      std::vector<SurfacePoint>& path, double& length, bool acrossFaces = false);

  // Heap memory held by the search (per-vertex arrays and cross links).
  std::size_t memoryBytes() const;

  // Number of vertices settled by the last search (for benchmarks).
  int settledVertices() const { return settled_; }

 private:
  struct Link {
    int vertex;
    double cost;
  };
  // Mesh vertices a surface point is virtually joined to, with segment lengths.
  void links(const SurfacePoint& p, std::vector<Link>& out) const;

  const TriangleMesh& mesh_;
  // Search state of one vertex, packed so that visiting a vertex touches one
  // cache line (the search is memory-bound on large meshes).
  struct VertexState {
    double dist;        // tentative distance from the source
    double heuristic;   // Euclidean distance to the target, computed once
    double targetCost;  // length of the virtual link to the target, or infinity
    int parent;         // previous vertex on the path, or kNone
    int via;            // face crossed from the parent (across links), or kNone
    std::uint32_t stamp;   // generation in which the fields above were set
    std::uint32_t closed;  // generation in which the vertex was settled
  };
  std::vector<VertexState> state_;
  // Crossing parameter (along edgeVertices order) of the link from the
  // vertex at `corner` of face f over the opposite edge, or a negative value
  // when the unfolded line misses the edge; `length` receives its length.
  double acrossLink(int f, int corner, int& edge, int& vertex, double& length) const;
  // The links across faces, one per vertex-face incidence (aligned with
  // TriangleMesh::incidentFace), built on the first query that needs them.
  void buildAcrossLinks();
  std::vector<int> acrossVertex_;    // kNone where the unfolded line misses the edge
  std::vector<float> acrossLength_;  // search weight only; lengths are recomputed
  std::uint32_t generation_ = 0;
  int settled_ = 0;
  struct HeapEntry {
    double key;
    int vertex;
    bool operator<(const HeapEntry& o) const { return key > o.key; }
  };
  std::vector<HeapEntry> heap_;
  std::vector<Link> sourceLinks_, targetLinks_;
};

// Mesh vertex nearest to a surface point among those it touches (for
// component checks).
int anyVertexOf(const TriangleMesh& mesh, const SurfacePoint& p);

}  // namespace geodesic
