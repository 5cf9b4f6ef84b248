// The relaxation passes of Eberly's Section 5 on one leg of a path.
//
// Each pass first straightens every run of edge-interior points between two
// fixed points (sleeve_straightener.h), then visits every interior path
// vertex and tries to bypass it: through a common face directly (the
// one-triangle case), or through the fan of triangles on either side,
// keeping the shorter side. A side's length is the convex function of
// Eberly's Sections 3-4; like a run's, its exact minimum over the parameter
// box is the shortest path in the unfolded fan, so the funnel of the run
// straightening computes it in O(spokes), with no iteration to converge on
// needle triangles. Eberly's minimizer (fan_minimizer.h) is the fallback for
// a fan the unfolding cannot lay out. A pass that bypasses no vertex ends the
// relaxation: the path is then locally shortest.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "geodesic/fan_minimizer.h"
#include "geodesic/surface_point.h"
#include "geodesic/triangle_mesh.h"
#include "sleeve_straightener.h"

namespace geodesic {

struct RelaxationReport {
  int passes = 0;
  bool converged = false;  // a pass bypassed no vertex
  bool cancelled = false;
};

class PathRelaxer {
 public:
  explicit PathRelaxer(const TriangleMesh& mesh);

  // Relaxes `path` in place; its first and last points stay fixed.
  // `progress` (may be empty) receives the pass count and may cancel.
  RelaxationReport relax(std::vector<SurfacePoint>& path, int maxPasses, double lengthTolerance,
                         const FanOptions& fanOptions, const std::function<bool(int)>& progress);

  static double length(const TriangleMesh& mesh, const std::vector<SurfacePoint>& path);

  // Scratch memory, as allocated (it grows with the longest path relaxed).
  std::size_t memoryBytes() const;

 private:
  // Where a path neighbour lies as seen from vertex `apex`: inside one of its
  // faces, or on one of its edges (a spoke).
  struct Location {
    bool onSpoke = false;
    int face = TriangleMesh::kNone;   // when inside a face
    int spoke = TriangleMesh::kNone;  // when on a spoke
  };
  bool locate(int apex, const SurfacePoint& p, Location& where) const;
  // Spokes swept from `prev` to `next` leaving face `start` through its
  // spoke `exit`; false when a boundary or cut edge blocks this side.
  bool sweep(int apex, int start, int exit, const Location& next, std::vector<int>& spokes) const;
  // Replacement points for the vertex between prev and next; false if the
  // vertex stays.
  bool bypassVertex(const SurfacePoint& prev, int apex, const SurfacePoint& next,
                    std::vector<SurfacePoint>& replacement);
  // The fan side through Eberly's minimizer (fan_minimizer.h), for a fan the
  // strip unfolding cannot lay out; false when it does not shorten the path.
  bool fanByMinimizer(int apex, const SurfacePoint& prev, const SurfacePoint& next,
                      const std::vector<int>& spokes, std::vector<SurfacePoint>& path,
                      double& length);

 public:
  // A path point and the step (see relax) in which it last appeared or moved.
  struct Node {
    SurfacePoint point;
    int stamp;
    // The unfolded portal this edge point was made at (SleeveStraightener's
    // records), or kNone.
    int record = TriangleMesh::kNone;
  };

 private:
  // Straightens the runs holding a point stamped `since` or later; the new
  // points get `stamp`.
  void straightenRuns(std::vector<Node>& path, int since, int stamp);

  const TriangleMesh& mesh_;
  SleeveStraightener sleeve_;
  FanOptions fanOptions_;
  std::vector<Node> nodes_, next_, scratch_;
  std::vector<SurfacePoint> runPoints_, runOut_;
  std::vector<int> runEdges_, runRecords_, outRecords_, keptRecords_, spokes_[2];
  std::vector<SurfacePoint> fanPaths_[2];  // each side's replacement points
  std::vector<std::array<int, 2>> starts_;  // (face, exit spoke) of each side of a vertex
  FanProblem fan_;
};

}  // namespace geodesic
