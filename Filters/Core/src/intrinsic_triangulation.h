// An intrinsic triangulation of the faces around a path, with edge flips and
// signposts: Sharp, Soliman and Crane, "Navigating Intrinsic Triangulations",
// ACM Trans. Graph. 38(4), 2019 (edge lengths, flips, and the signpost
// angles by which an intrinsic edge is traced over the mesh).
//
// The triangulation holds the mesh faces that the work on it has needed so
// far: a vertex is prepared (all its mesh faces copied in, its signposts set)
// before its fan is read or changed, so that a query pays for the part of the
// mesh it touches, not for the mesh. The faces are copied from the shared,
// read-only TriangleMesh into arrays of this object, oriented consistently as
// they come (the mesh keeps no orientation). An edge starts as a mesh edge
// and becomes, by flips, a geodesic segment between two vertices across
// several mesh faces; its length is known exactly (the law of cosines in the
// two faces it is flipped in), and its direction at each end is kept as a
// signpost: the angle, counterclockwise around the vertex, from the vertex's
// first mesh edge. Tracing follows that direction straight across the mesh
// faces, unfolded one after the other, and gives the mesh edges it crosses.
//
// A vertex is interior when its mesh faces form one closed fan, whose
// corners sum to its cone angle; the fans of the others (on the mesh boundary
// or a cut, or joining several fans) end at ghosts, which are never flipped.
// A halfedge with no face on its side (the boundary, or a face not yet
// copied) has a ghost twin; copying the face makes the ghost that face's
// halfedge, so halfedge ids never change. Halfedges are made in pairs, so
// the twin of h is h ^ 1 and an edge's id is h / 2.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "geodesic/surface_point.h"
#include "geodesic/triangle_mesh.h"

namespace geodesic {

class IntrinsicTriangulation {
 public:
  explicit IntrinsicTriangulation(const TriangleMesh& mesh) : mesh_(mesh) {}

  // Empties the triangulation (the per-mesh ids are kept; they are allocated
  // on the first clear() or addVertex()).
  void clear();
  // The local vertex of a mesh vertex, added (unprepared) if new.
  int addVertex(int meshVertex);
  // Copies v's mesh faces in and sets its signposts, once. False when the
  // faces cannot be oriented consistently (a Moebius strip among them); the
  // triangulation must then not be used.
  bool prepare(int v);
  int meshVertex(int v) const { return meshVertexOf_[v]; }
  // For a prepared vertex.
  bool interior(int v) const { return interior_[v] != 0; }
  double coneAngle(int v) const { return cone_[v]; }

  int tail(int h) const { return he_[h].tail; }
  int head(int h) const { return he_[h ^ 1].tail; }
  int next(int h) const { return he_[h].next; }
  int prev(int h) const { return he_[he_[h].next].next; }
  int twin(int h) const { return h ^ 1; }
  bool hasFace(int h) const { return he_[h].next >= 0; }
  double length(int h) const { return he_[h].length; }
  // An edge's id (0 .. numEdges() - 1).
  int edge(int h) const { return h >> 1; }
  // Whether the edge is still the mesh edge it started as.
  bool original(int h) const { return flipped_[edge(h)] == 0; }
  // The interior angle at tail(h) of h's face.
  double cornerAngle(int h) const {
    const double c = corner_[h];
    return c >= 0 ? c : computeCorner(h);
  }
  // Whether the corners at the tails of h1 and h2 sum to less than pi - slack
  // (and more than slack): by the sine of the sum, from the lengths, without
  // the angles unless they are known already.
  bool cornersBelowPi(int h1, int h2, double slack) const;
  // The next halfedge counterclockwise around tail(h) (h must have a face).
  int ccw(int h) const { return prev(h) ^ 1; }
  // The halfedge from prepared vertex u to w before any flip, or kNone.
  int halfedgeBetween(int u, int w) const;

  // Flips the edge of h (both faces must exist), preparing its four
  // vertices first; false when its faces do not form a convex quadrilateral
  // (the new edge would leave them) or preparing failed. `convex`: the
  // caller has tested the corners at both ends of h already (a flip-out's
  // wedge does, the test being most of a flip's work).
  bool flip(int h, bool convex = false);
  int flips() const { return flips_; }
  // Incremented whenever a flip changes v's fan.
  int fanVersion(int v) const { return fanVersion_[v]; }

  // The mesh edges the intrinsic edge h crosses, from tail(h) to head(h), as
  // edge points (none for an original edge). False when the trace meets a
  // mesh vertex on its way, leaves the copied faces or does not arrive at
  // head(h) within rounding.
  bool trace(int h, std::vector<SurfacePoint>& crossings) const;

  int numFaces() const { return static_cast<int>(meshFace_.size()); }
  int numHalfedges() const { return static_cast<int>(he_.size()); }
  int numEdges() const { return static_cast<int>(flipped_.size()); }
  std::size_t memoryBytes() const;

 private:
  struct Point2 {
    double x, y;
  };
  // The third corner of a triangle laid out on its side from (0, 0) to
  // (base, 0), above it, from the corner's distances to the two ends.
  static Point2 layOut(double base, double fromStart, double fromEnd) {
    const double along = (fromStart * fromStart - fromEnd * fromEnd + base * base) / (2 * base);
    return {along, std::sqrt(std::max(0.0, fromStart * fromStart - along * along))};
  }
  // The halfedges of the copied faces across mesh face f's edges (by its
  // edge order k; kNone where none is copied); false when there is none.
  bool copiedNeighbours(int f, int across[3]) const;
  // Whether mesh face f must be reversed to agree with its first copied
  // neighbour (false when it has none).
  bool orientationFor(int f, const int across[3]) const;
  // Copies mesh face f in, joined to its copied neighbours `across`;
  // `reversed`: its corners in the order 0, 2, 1.
  bool addFace(int f, bool reversed, const int across[3]);
  int newHalfedge();
  // Room for more local vertices, halfedges, faces: all arrays of one kind
  // at once, by a quarter (scratch_room.h).
  void growVertices();
  void growHalfedges();
  void growFaces();
  void setCorners(int h);  // marks the corner angles of h's face unknown
  double computeCorner(int h) const;
  // The original halfedge around prepared vertex v whose face holds the
  // direction at signpost `angle`, and the angle within that face.
  bool originalSector(int v, double angle, int& h, double& within) const;
  double originalCorner(int h) const;
  // The signpost of h: set when h is copied; after a flip found when first
  // needed (for tracing), from the nearest known one counterclockwise, and
  // NaN when none is known around the vertex.
  double signpostOf(int h) const;

  const TriangleMesh& mesh_;
  // Per mesh vertex and face: the local id, valid when the local element
  // names it back (allocated on the first use; never cleared).
  std::vector<int> vertexLocal_, faceLocal_;
  bool hasVertex(int meshVertex) const {
    const int v = vertexLocal_[meshVertex];
    return v < static_cast<int>(meshVertexOf_.size()) && meshVertexOf_[v] == meshVertex;
  }
  bool hasMeshFace(int meshFace) const {
    const int f = faceLocal_[meshFace];
    return f < static_cast<int>(meshFace_.size()) && meshFace_[f] == meshFace;
  }
  bool failed_ = false;

  // Per local vertex.
  std::vector<int> meshVertexOf_;
  std::vector<char> prepared_, interior_;
  std::vector<double> cone_;
  std::vector<int> fanVersion_;
  // Halfedges leaving the vertex whose signpost is known: never 0 (a flip
  // taking the last one away passes it on first), so signpostOf finds one.
  mutable std::vector<int> knownSignposts_;
  std::vector<int> outBegin_, outCount_;  // into outPool_: original halfedges, counterclockwise
  std::vector<int> outPool_;
  std::vector<double> outSignpost_;  // their signposts as copied
  // Per local face: its mesh face, the halfedge on each of its mesh edges
  // (by the mesh's edge order k, 3 f + k), and whether its corners were
  // copied in the order 0, 2, 1.
  std::vector<int> meshFace_, faceHalfedge_;
  std::vector<char> reversed_;
  // Per halfedge, current triangulation (next < 0: a ghost, which has no
  // face; a face's halfedges keep one through flips).
  struct Halfedge {
    int tail, next;
    double length;
    mutable double signpost;  // NaN: not known yet (signpostOf)
  };
  std::vector<Halfedge> he_;
  // Computed when first read (negative: not yet): most corners of the faces
  // that flips make are never read.
  mutable std::vector<double> corner_;
  std::vector<char> flipped_;  // per edge id
  int flips_ = 0;
  // Per halfedge, where it was copied (for tracing): 3 f + k for edge k of
  // local face f, kNone for a ghost. Its original next halfedge, tail and
  // mesh edge follow from the face (the length is the mesh edge's, the
  // signpost kept in outSignpost_).
  std::vector<int> copiedAt_;
  int originalNext(int h) const {
    const int at = copiedAt_[h];
    if (at < 0) return TriangleMesh::kNone;
    const int f = at / 3, k = at % 3;
    return faceHalfedge_[3 * f + (reversed_[f] ? (k + 2) % 3 : (k + 1) % 3)];
  }
  // For a face halfedge (not a ghost).
  int originalEdge(int h) const {
    const int at = copiedAt_[h];
    return mesh_.faceEdge(meshFace_[at / 3], at % 3);
  }
  int originalTail(int h) const {
    const int at = copiedAt_[h];
    const int f = at / 3, k = at % 3;
    // Mesh edge k joins corners k and k + 1: reversed, it runs k + 1 -> k.
    return vertexLocal_[mesh_.faceVertices(meshFace_[f])[reversed_[f] ? (k + 1) % 3 : k]];
  }
  double originalLength(int h) const {
    const auto& ev = mesh_.edgeVertices(originalEdge(h));
    return distance(mesh_.position(ev[0]), mesh_.position(ev[1]));
  }
};

}  // namespace geodesic
