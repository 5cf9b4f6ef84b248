// Topology of a triangle mesh built once from flat arrays and shared by every
// query: edges, face adjacency across edges, vertex adjacency for the edge
// graph, connected components.
//
// Non-manifold edges (three or more faces) are treated as cuts: every face
// keeps the edge as a boundary edge, so a path may run along the edge but not
// cross it. Vertices whose faces form several fans ("wedges", as at a
// non-manifold hourglass vertex or where cuts meet) are handled fan by fan.
// Orientation does not matter: fans are walked through shared edges.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "geodesic/status.h"
#include "geodesic/vec3.h"

namespace geodesic {

class TriangleMesh {
 public:
  static constexpr int kNone = -1;
  // The scales build() takes: no used point's coordinate beyond
  // kLargestCoordinate in magnitude, and a box of the used points at least
  // kSmallestExtent across (or none: every triangle then is degenerate).
  // Outside, the path's arithmetic overflows or underflows.
  static constexpr double kLargestCoordinate = 1e30;
  static constexpr double kSmallestExtent = 1e-30;

  // Builds the topology. `points` holds 3 doubles per vertex, `triangles`
  // 3 vertex indices per face. Unreferenced points are allowed (they are
  // isolated vertices). Degenerate faces (zero area or repeated vertices)
  // are counted in droppedFaces(): a face with a repeated vertex is dropped,
  // a flat one (three distinct vertices on a line) is replaced by its edges,
  // the faces across them split at its vertices so that the surface stays
  // joined there (flatFacesJoined(); flat_triangles.h), and what could not
  // be kept so is listed in lostFaces(); a face with the same three vertices
  // as another is dropped and counted there too (duplicateFaces()). The
  // call fails with a message
  // naming the element on out-of-range indices or non-finite coordinates of a
  // referenced point, and on a mesh outside the scales above.
  //
  // `order` says how the mesh numbers its vertices. AsGiven: vertex i is
  // input point i. Spatial: in Morton order of their positions (vertices close
  // in space close in memory; the relaxation and the searches read the
  // neighbours of the vertices they visit, and on a large mesh numbered as
  // it was made, scanned or subdivided, those reads miss the cache), and the
  // faces in the order of their smallest vertex; inputVertex() and
  // meshVertex() translate. Messages always name input points. The front
  // ends (front_end.h) build Spatial meshes and translate the ids their users
  // give and get.
  enum class VertexOrder { AsGiven, Spatial };
  static Status build(const std::vector<double>& points, const std::vector<std::int64_t>& triangles,
                      TriangleMesh& mesh, VertexOrder order = VertexOrder::AsGiven);

  int numVertices() const { return static_cast<int>(positions_.size()); }
  int numFaces() const { return static_cast<int>(faces_.size()); }
  int numEdges() const { return static_cast<int>(edgeVertices_.size()); }
  // Input triangle index of face f (faces can be dropped, so ids may differ).
  std::int64_t inputTriangle(int f) const { return inputTriangle_[f]; }
  // Input point of vertex v, and the vertex of input point i (0 <= i <
  // numVertices()): the same id unless built in VertexOrder::Spatial.
  std::int64_t inputVertex(int v) const { return inputVertex_.empty() ? v : inputVertex_[v]; }
  int meshVertex(std::int64_t i) const {
    return meshVertex_.empty() ? static_cast<int>(i) : meshVertex_[static_cast<std::size_t>(i)];
  }
  // The order it was built in: Spatial also when the input was in that order
  // already (inputVertex() is then the identity).
  VertexOrder vertexOrder() const { return vertexOrder_; }
  int droppedFaces() const { return droppedFaces_; }
  // Input triangles dropped as copies of another (the same three points).
  int duplicateFaces() const { return duplicateFaces_; }
  // Flat input triangles replaced by their edges.
  int flatFacesJoined() const { return flatFacesJoined_; }
  // Flat triangles of the input (or flat pieces of its faces split at them)
  // that the mesh could not keep, and triangles with a repeated corner whose
  // segment no kept face has as an edge: the surface may be cut open there,
  // so a path near one cannot be certified globally shortest.
  struct LostFace {
    std::int64_t inputTriangle;
    std::array<Vec3, 3> corners;
  };
  const std::vector<LostFace>& lostFaces() const { return lostFaces_; }
  // The non-manifold edges (three or more faces), cut: a surface path could
  // cross from one sheet to another inside one, which the mesh does not
  // follow.
  const std::vector<int>& nonManifoldEdgeList() const { return nonManifoldEdgeList_; }
  int nonManifoldEdges() const { return nonManifoldEdges_; }
  int boundaryEdges() const { return boundaryEdges_; }

  const Vec3& position(int v) const { return positions_[v]; }
  const std::array<int, 3>& faceVertices(int f) const { return faces_[f]; }
  // Edge k of face f joins faceVertices(f)[k] and faceVertices(f)[(k+1)%3].
  int faceEdge(int f, int k) const { return faceEdges_[3 * f + k]; }
  // Face across edge k of face f, or kNone at a boundary or non-manifold edge.
  int faceAcross(int f, int k) const { return faceAcross_[3 * f + k]; }
  const std::array<int, 2>& edgeVertices(int e) const { return edgeVertices_[e]; }
  // The (up to) two faces of a manifold edge; for a non-manifold edge the
  // first two faces found, and isCutEdge(e) is true.
  const std::array<int, 2>& edgeFaces(int e) const { return edgeFaces_[e]; }
  bool isCutEdge(int e) const { return edgeFaces_[e][1] == kNone || edgeCut_[e]; }

  // Neighbours of v in the edge graph: [begin, end) into neighbor()/neighborEdge().
  int neighborBegin(int v) const { return adjacencyOffsets_[v]; }
  int neighborEnd(int v) const { return adjacencyOffsets_[v + 1]; }
  int neighbor(int i) const { return adjacency_[i]; }
  int neighborEdge(int i) const { return adjacencyEdges_[i]; }
  // Faces incident to v: [begin, end) into incidentFace(); one face incident
  // to v, or kNone for an isolated vertex.
  int incidentBegin(int v) const { return incidentOffsets_[v]; }
  int incidentEnd(int v) const { return incidentOffsets_[v + 1]; }
  int incidentFace(int i) const { return incidentFaces_[i]; }
  int vertexFace(int v) const {
    return incidentBegin(v) < incidentEnd(v) ? incidentFaces_[incidentBegin(v)] : kNone;
  }

  // Edge joining u and v, or kNone.
  int findEdge(int u, int v) const;
  // Corner index (0..2) of vertex v in face f, or -1. Inline: the
  // relaxation asks it for every path point it moves.
  int cornerOf(int f, int v) const {
    const auto& fv = faces_[f];
    return fv[0] == v ? 0 : (fv[1] == v ? 1 : (fv[2] == v ? 2 : -1));
  }
  // Connected component of vertex v (isolated vertices get their own).
  int component(int v) const { return component_[v]; }
  int numComponents() const { return numComponents_; }
  // Length of the longest edge (scale for tolerances).
  double longestEdge() const { return longestEdge_; }
  // Approximate heap memory held by the topology, in bytes.
  std::size_t memoryBytes() const;

 private:
  // VertexOrder::Spatial, in two steps after the faces' validation: the
  // Morton order of the input points (false, and nothing changed, when they
  // are in it already), then the kept faces (verdict 0; `origin`: their
  // input triangles, null for the identity) renamed and sorted by their
  // smallest vertex, and the positions renumbered (the edges are made after,
  // in the new order).
  bool chooseSpatialOrder();
  // On a mesh with non-manifold edges: builds it again without faces that
  // repeat another's vertices, if there are any.
  Status dropDuplicateFaces(const std::vector<double>& points, VertexOrder order);
  void placeFacesSpatially(const std::vector<std::int64_t>& triangles, const int* origin,
                           const std::vector<std::uint8_t>& verdict, std::vector<int>& start);

  std::vector<Vec3> positions_;
  std::vector<std::array<int, 3>> faces_;
  std::vector<int> inputTriangle_;  // int: build() takes at most INT_MAX / 4 triangles
  std::vector<int> inputVertex_, meshVertex_;  // empty: vertex i is input point i
  std::vector<int> faceEdges_;
  std::vector<int> faceAcross_;
  std::vector<std::array<int, 2>> edgeVertices_;
  std::vector<std::array<int, 2>> edgeFaces_;
  std::vector<std::uint8_t> edgeCut_;
  std::vector<int> adjacencyOffsets_;
  std::vector<int> adjacency_;
  std::vector<int> adjacencyEdges_;
  std::vector<int> incidentOffsets_;
  std::vector<int> incidentFaces_;
  std::vector<int> component_;
  int numComponents_ = 0;
  VertexOrder vertexOrder_ = VertexOrder::AsGiven;
  int droppedFaces_ = 0;
  int flatFacesJoined_ = 0;
  int duplicateFaces_ = 0;
  std::vector<LostFace> lostFaces_;
  std::vector<int> nonManifoldEdgeList_;
  int nonManifoldEdges_ = 0;
  int boundaryEdges_ = 0;
  double longestEdge_ = 0;
};

}  // namespace geodesic
