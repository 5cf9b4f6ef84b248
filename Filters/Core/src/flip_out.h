// Shortening a start path by edge flips: FlipOut (Sharp and Crane, "You Can
// Find Geodesic Paths in Triangle Meshes by Just Flipping Edges", ACM Trans.
// Graph. 39(6), 2020, Section 4), on an intrinsic triangulation of the faces
// around the path (intrinsic_triangulation.h).
//
// Why: Eberly's passes (path_relaxer.h) move a path across one ring of
// vertices where the straightened path touches a vertex, and each pass
// straightens the whole path again, all its points moving: a path far from
// its geodesic (the shortest edge path on a regular terrain) takes thousands
// of passes, each as long as the path. Here the path is a chain of intrinsic
// edges between vertices, each one straight by construction, and moving it
// past a vertex costs the flips around that vertex.
//
// A joint (path vertex) whose angle on one side is below pi is flipped out:
// the edges inside that wedge are flipped while one can be (its far end's
// angle on the wedge's side below pi), and the two path edges at the joint
// give way to the wedge's outer edges, which are shorter (the paper's
// Section 4.2). Local geodesics from one start can differ with the order in
// which joints are taken (JointOrder), and the order decides which one is
// reached.
// At a vertex of the mesh boundary (or a cut) only the side inside the
// surface can be flipped out; a joint where both sides meet the boundary
// (a vertex joining several fans) stays. The result is traced over the mesh,
// and the relaxation then tests and straightens it like any start path: the
// claim "locally shortest" remains its test's.
//
// Both starts are shortened this way: the shortest edge path, and the path
// across faces, whose links across an edge (between the two vertices
// opposite it) are the intrinsic edges that flipping that edge makes.
#pragma once

#include <functional>
#include <vector>

#include "geodesic/surface_point.h"
#include "geodesic/triangle_mesh.h"
#include "intrinsic_triangulation.h"

namespace geodesic {

// The order in which joints are flipped out.
enum class JointOrder {
  // As they come along the path, joints made by a flip-out after those
  // waiting: the order of the relaxation's passes, and where the flips
  // reach the geodesic the relaxation reaches from the same start more often
  // (on the edge starts of the benchmark pairs of the bunny, Nefertiti and
  // the bunny subdivided to 1M and 4M triangles, 90 of 100 pairs, against 73
  // of 100 smallest angle first), in fewer flips (the grid-800 terrain's
  // corner to corner path: 157 instead of 190 ms).
  AlongThePath,
  // Smallest angle first (the paper's order). On the start across faces,
  // already close to its geodesic, it changed the result as often as the
  // order along the path, shorter as often as longer, where the order along
  // the path came out longer 9 of 13 times (the pairs within 1e-6 of exact:
  // 16 against 14 of 30 on the bunny, 7 against 6 of 20 on the 4M bunny).
  SmallestAngleFirst,
};

struct FlipOutReport {
  bool shortened = false;  // `path` was replaced
  int flipOuts = 0;        // joints flipped out
  int flips = 0;
  int faces = 0;  // mesh faces copied
};

class FlipOutShortener {
 public:
  explicit FlipOutShortener(const TriangleMesh& mesh) : mesh_(mesh), triangulation_(mesh) {}

  // `path` as EdgePathSearch returns it: its points from the first vertex to
  // the last are vertices joined by mesh edges or by links across an edge
  // (vertex, point on the edge, vertex: the two vertices opposite that edge,
  // as the search across faces gives them); the end points before and after
  // them stay as they are. On success the points between the first
  // and the last vertex are replaced by the shortened path's vertices and the
  // mesh edges it crosses, a path no longer over the mesh than `path`;
  // otherwise (faces that cannot be oriented, a trace that meets a mesh
  // vertex or comes out longer, `keepGoing` returning false) `path` is left
  // as it was. At most `maxFlipOuts` joints are flipped out (the path is then
  // shorter, not yet straight); `keepGoing` (may be empty) is asked every
  // few hundred.
  FlipOutReport shorten(std::vector<SurfacePoint>& path, long maxFlipOuts, JointOrder order,
                        const std::function<bool()>& keepGoing);

  std::size_t memoryBytes() const;

 private:
  struct Segment {
    int halfedge;
    int prev, next;  // segment ids, or kNone at the path's ends
    bool alive;
  };
  struct Joint {
    double angle;   // the smaller side's
    int segment;    // the joint follows this segment
    int next;       // ... and precedes this one (stale when that changed)
    int version;    // the joint vertex's fan version when measured
    bool onLeft;    // the smaller side is the path's left
  };
  static bool laterJoint(const Joint& a, const Joint& b);  // the heap's order
  // The next joint of waiting_: a heap (SmallestAngleFirst) or a queue from
  // queueHead_ (AlongThePath).
  bool popJoint(Joint& joint);
  // The smaller angle at the joint after segment s (its vertex prepared),
  // on a side inside the surface; large when the joint stays (both sides
  // meet the boundary, or the path turns back).
  double jointAngle(int s, bool& onLeft);
  void push(int s);
  // Flips out the joint after segment s; false when it stays.
  bool flipOutJoint(int s, bool onLeft);
  // Extends onPath_ (with zeros) to the edges that preparing vertices made:
  // before it is read for a joint whose vertex was just prepared, and after
  // each flip.
  void countNewEdges();

  struct Across {
    int segment, c, d, xy;  // segment's link c -> d crosses the edge of xy
  };
  const TriangleMesh& mesh_;
  IntrinsicTriangulation triangulation_;
  std::vector<Segment> segments_;
  std::vector<Across> across_;
  int first_ = -1;
  std::vector<int> onPath_;  // per intrinsic edge id: path segments on it
  JointOrder order_ = JointOrder::AlongThePath;
  std::vector<Joint> waiting_;  // the joints to flip out (see popJoint)
  std::size_t queueHead_ = 0;
  std::vector<int> wedge_, replacement_;
  std::vector<SurfacePoint> crossings_, result_;
  bool failed_ = false;
};

}  // namespace geodesic
