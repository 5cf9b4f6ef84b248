// Joint minimization of a run of edge-interior path points.
//
// Between two fixed path points S and T, a run of path points M_i lies on
// edges E_1..E_k crossed in order through a strip ("sleeve") of triangles
// F_0..F_k. Its length sum |M_{i+1} - M_i| is the convex function of
// Eberly's Sections 2 and 4 (one point per edge, each moving along its
// edge; the Hessian is tridiagonal and positive definite, Section 4.2). The
// strip is developable, so the function equals the length of a planar
// polyline once the strip is unfolded, and its exact minimum over the box
// t_i in [0, 1] is the shortest path inside the unfolded strip: the funnel
// algorithm (Lee and Preparata 1984) computes it in O(k). Where the minimum
// clamps a parameter to 0 or 1, the path passes through a strip vertex; that
// vertex is returned as a vertex point for the fan test of Sections 3-4.
//
// This replaces k independent two-triangle minimizations (Section 2), which
// converge like Gauss-Seidel iterations, by their common fixed point.
#pragma once

#include <vector>

#include "geodesic/surface_point.h"
#include "geodesic/triangle_mesh.h"

namespace geodesic {

class SleeveStraightener {
 public:
  explicit SleeveStraightener(const TriangleMesh& mesh) : mesh_(mesh) {}

  // `edges` are the crossed edges in order. On success `out` holds the new
  // interior points (edge points and vertices, without S and T) and true is
  // returned; false means the strip is inconsistent (nothing is changed).
  //
  // Records (optional): with `outRecords`, the unfolded portals are kept, and
  // outRecords[i] names the record of out[i] (kNone for a vertex). Passing a
  // later run its points' records (`records[i]` for edges[i], or kNone) lets
  // the unfolding place a stretch of portals that were consecutive in one
  // earlier unfolding by one rigid motion of that unfolding, instead of
  // triangle by triangle: the relaxation re-straightens a long run after a
  // few vertices along it were bypassed, and the rest of its strip is the
  // same. The placements agree to rounding.
  bool straighten(const SurfacePoint& s, const std::vector<int>& edges, const SurfacePoint& t,
                  std::vector<SurfacePoint>& out, const int* records = nullptr,
                  std::vector<int>* outRecords = nullptr);
  std::size_t recordCount() const { return recordCount_; }
  // Keeps the records `keep` (in that order; the i-th kept is then record i)
  // and drops the rest.
  void keepRecords(const std::vector<int>& keep);
  void clearRecords() {
    recordCount_ = 0;
    frames_ = 0;  // no record names an earlier frame any more
  }
  // Scratch and records, as allocated.
  std::size_t memoryBytes() const {
    return (records_.capacity() + scratch_.capacity()) * sizeof(Portal) +
           faces_.capacity() * sizeof(int) + corners_.capacity() * sizeof(Corner) +
           continues_.capacity();
  }

  // After a successful straighten(): the length of its result, measured in the
  // unfolded strip (the polyline through the funnel's corners).
  double straightLength() const { return straightLength_; }
  // After a successful straighten() with k > 0 edges: the length in the same
  // unfolded strip of the run it was given, `interior` holding one point on
  // each of the k edges in order. Comparing the two in one plane compares like
  // with like, and reads no mesh data.
  double unfoldedLength(const SurfacePoint* interior) const;

 private:
  struct Point2 {
    double x, y;
  };
  struct Portal {
    Point2 left, right;          // unfolded end points, left/right of the travel direction
    int leftVertex, rightVertex;  // mesh vertex ids
    // Unfolded copies of a vertex: the same vertex met again after the strip
    // turned around it lies elsewhere in the plane and gets a new instance.
    int leftInstance, rightInstance;
    bool leftIsFirst;  // leftVertex is edgeVertices(edge)[0]: edge parameters run left to right
    // For reuse as a record: the corner ahead, and which unfolding (frame) and
    // portal of it this is. An instance made at portal i is numbered 3 + i.
    Point2 ahead;
    int aheadVertex;
    int edge, frame, index;
  };
  bool unfold(const SurfacePoint& s, const std::vector<int>& edges, const SurfacePoint& t,
              const int* records);
  // Whether portal i continues the record of portal i - 1 (i >= 1).
  bool continues(const std::vector<int>& edges, const int* records, int i) const;

  const TriangleMesh& mesh_;
  std::vector<int> faces_;
  // The current unfolding's portals: in scratch_, or, when they are to be kept,
  // at the end of records_ (written there, not copied).
  std::vector<Portal> scratch_;
  Portal* portals_ = nullptr;
  int portalCount_ = 0;
  Point2 start_{0, 0}, end_{0, 0};
  struct Corner {
    Point2 p;
    int instance;  // vertex instance, or the ids of S and T
    int portal;  // index into the funnel's portal list
  };
  std::vector<Corner> corners_;
  double straightLength_ = 0;
  std::vector<char> continues_;
  // records_[0, recordCount_) are the records; the vector only grows, so that
  // its portals are not zeroed or moved again at each straightening.
  std::vector<Portal> records_;
  std::size_t recordCount_ = 0;
  int frames_ = 0;
};

}  // namespace geodesic
