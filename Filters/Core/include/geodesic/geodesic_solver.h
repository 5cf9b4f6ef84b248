// Locally shortest geodesic paths between surface points of a triangle mesh.
//
// Citation: David Eberly, "Geodesics on Triangle Meshes", Geometric Tools,
// 2008 (Section 5, "The General Case"). The end points are inserted into the
// mesh (virtually: a face point connects to its 3 corners, an edge point to
// the 4 vertices of its two faces; the caller's mesh is never copied), the
// shortest edge path is found (A* with the Euclidean heuristic), and the path
// is relaxed until no vertex on it can be bypassed:
//  - at a path vertex, the fan of triangles on each side is minimized
//    (the convex function of Sections 3-4, whose minimum is the shortest
//    path in the unfolded fan) and the shorter side replaces the vertex;
//  - runs of edge-interior points between two vertices are straightened
//    jointly: the length of such a run is the convex function of Section 2
//    and 4 summed over a strip of triangles, whose exact minimizer is the
//    shortest path in the unfolded strip (sleeve_straightener.h).
// Passes repeat until no vertex moves (then every interior vertex has an
// angle >= pi on both sides: the path is locally shortest) or a cap is hit.
//
// Global mode (GeodesicOptions::global): the relaxed path's length then
// bounds an exact window propagation (exact_geodesic.h) that either proves no
// shorter path exists or finds the shortest one, which the relaxation then
// polishes; the result says whether each leg is certified globally shortest.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "geodesic/fan_minimizer.h"
#include "geodesic/status.h"
#include "geodesic/surface_point.h"
#include "geodesic/triangle_mesh.h"

namespace geodesic {

inline FanOptions relaxationFanOptions() {
  FanOptions o;
  o.bisectionIterations = 40;
  o.maxCoordinateSweeps = 0;
  o.gradientEpsilon = 1e-9;
  return o;
}

enum class StartPath { Edges, AcrossFaces, BestOfBoth };

struct GeodesicOptions {
  // Relaxation passes at most (each pass visits every path point).
  int maxIterations = 10000;
  // Stop early when a pass shortens the path by less than this fraction of
  // its length (0: run until no vertex can be bypassed).
  double lengthTolerance = 0;
  // Close the path: after the last waypoint, return to the first.
  bool closedLoop = false;
  // false: return the initial shortest edge path without relaxation.
  bool relax = true;
  // Where the relaxation starts: the shortest edge path, the shortest path in
  // the edge graph refined by links across pairs of faces (edge_path.h), or
  // both, keeping the shorter result (local geodesics from different starts
  // can differ; the best of both is more often the global one).
  StartPath start = StartPath::BestOfBoth;
  // Shorten a long start path (either start) by edge flips before relaxing
  // it (FlipOut on an intrinsic triangulation of the faces around it,
  // flip_out.h): the relaxation then has little left to do where, from the
  // start alone, it would take hundreds or thousands of passes (a path far
  // from its geodesic, as the shortest edge path on a regular terrain). The
  // relaxation still tests the result, so the path is locally shortest
  // either way; the local geodesic found can differ. false: the relaxation
  // alone.
  bool flipStarts = true;
  // Threads one leg may use. With 2 or more and the best of both starts, the
  // two starts are searched and relaxed at the same time, on the calling
  // thread and one more (for ends at least 6 typical edge lengths apart):
  // the same result, to the last bit, as on one thread, in about the time of
  // the slower start (the progress callback still runs on the calling thread
  // only). When the other thread has not begun its start by the time the
  // calling thread is done with its own (a core slow to wake, or both threads
  // on one core), the calling thread runs it too, as on one thread.
  // computePaths (batch_paths.h) sets it from its own thread
  // count when it has more threads than legs.
  int legThreads = 1;
  // Eberly's fan minimizer, for the rare fan at a path vertex that cannot be
  // unfolded (the relaxation otherwise solves each fan exactly by unfolding
  // it). It only has to find the side and the fan vertices the path passes;
  // the run straightening that follows places the points exactly. So a few
  // coordinate sweeps suffice here.
  FanOptions fan = relaxationFanOptions();
  // Make each leg the globally shortest path (exact window propagation pruned
  // by the local geodesic's length) and certify it; false: the local
  // geodesic only (faster). Needs relax.
  bool global = false;
  // Windows the exact search may create per leg (0: automatic, about 64 per
  // face up to 40 million); a leg that needs more is not certified.
  std::int64_t globalWindowLimit = 0;
  // Called with a fraction in [0, 1] during long work; return false to cancel.
  std::function<bool(double)> progress;
};

struct PathPoint {
  SurfacePoint where;  // vertex, edge + t, or face + barycentric
  Vec3 position;
};

struct GeodesicResult {
  Status status;                  // not ok: points is empty
  std::vector<PathPoint> points;  // the polyline; consecutive points share a face
  std::vector<int> legStarts;     // index in points of the first point of each leg
  double length = 0;              // total length of the polyline
  double initialLength = 0;       // length of the initial edge path
  int iterations = 0;             // relaxation passes used (summed over legs)
  // True when every interior path vertex passed the locally-shortest test
  // (no fan on either side shortens the path) and the path passes no
  // non-manifold edge (the mesh cuts it; over the input's surface the path
  // might slide across: lost_surface.h). Waypoints are not tested.
  bool locallyShortest = false;
  std::string notShortestReason;  // why locallyShortest is false, if it is
  // Global mode: true when the search proved, for every leg, that no surface
  // path between its ends is shorter (to 1e-9 relative: rounding).
  bool globallyShortest = false;
  std::string notGloballyShortestReason;  // why globallyShortest is false
  std::int64_t globalWindows = 0;         // windows the exact search created
  // 2 when a leg computed its two starts at once (GeodesicOptions::legThreads);
  // 1 when it ran them in turn, also when its second start was taken back.
  int relaxationThreads = 1;
};

// The read-only graph the initial-path search runs on (vertices in spatial
// order with their arcs), built once per mesh; opaque here, shareable.
class SearchGraph;

// One leg of a path: what computePath computes between two consecutive stops
// before it joins the legs. The legs of a path do not depend on each other, so
// computePaths (batch_paths.h) computes them on several threads and joins them
// as computePath does, to the same bits.
struct PathLeg {
  Status status;                     // not ok: the whole path fails with it
  std::vector<SurfacePoint> points;  // from the leg's start to its end
  double initialLength = 0;          // length of its initial edge path
  int iterations = 0;                // relaxation passes of the leg
  bool converged = true;             // as GeodesicResult::locallyShortest, for the leg
  std::string notShortestReason;     // why not converged, if it is not
  bool certified = false;            // global mode: proven globally shortest
  std::string notGloballyShortestReason;  // why not certified (global mode)
  std::int64_t globalWindows = 0;
  int relaxationThreads = 1;  // 2: its two starts were computed at once
};

class GeodesicSolver {
 public:
  // The mesh must outlive the solver. The solver keeps scratch memory so that
  // repeated queries do not allocate per vertex.
  explicit GeodesicSolver(const TriangleMesh& mesh);
  // A solver that shares the read-only search graph of another solver on the
  // same mesh (from its searchGraph()), e.g. one solver per thread: the graph
  // is immutable, each solver keeps its own scratch memory.
  GeodesicSolver(const TriangleMesh& mesh, std::shared_ptr<const SearchGraph> searchGraph);
  ~GeodesicSolver();
  GeodesicSolver(const GeodesicSolver&) = delete;
  GeodesicSolver& operator=(const GeodesicSolver&) = delete;

  const TriangleMesh& mesh() const { return mesh_; }

  // Path through the waypoints in order (at least two; with closedLoop, at
  // least two distinct points and the path returns to the first). A waypoint
  // that is the same surface point as the one before it is skipped; when all
  // are one point, the path is that single point (length 0, certified).
  GeodesicResult computePath(const std::vector<SurfacePoint>& waypoints,
                             const GeodesicOptions& options = {});

  // computePath in its three steps, for running the legs of a path on several
  // solvers (batch_paths.h); computePath is exactly these steps in order.
  // pathStops validates the waypoints and returns the stops: the waypoints
  // simplified, consecutive repeats dropped, with the first again at the end
  // of a closed loop; leg i runs from stops[i] to stops[i + 1]. Waypoints
  // that are all one point give two equal stops, a leg of that one point.
  Status pathStops(const std::vector<SurfacePoint>& waypoints, const GeodesicOptions& options,
                   std::vector<SurfacePoint>& stops) const;
  // Leg `legIndex` of the stops. `progress` (may be empty; options.progress
  // is not used) receives the fraction of the leg done and may cancel it.
  PathLeg computeLeg(const std::vector<SurfacePoint>& stops, int legIndex,
                     const GeodesicOptions& options,
                     const std::function<bool(double)>& progress = {});
  // The path of all the legs, in order: the first failed leg's status, or the
  // legs joined at their shared stops with their counts summed.
  GeodesicResult joinLegs(const std::vector<PathLeg>& legs, const GeodesicOptions& options) const;

  // Closest surface point to x (simplified to vertex/edge/face kind).
  Status projectToSurface(const Vec3& x, SurfacePoint& point, double* distance = nullptr);

  // The solver's search graph, built now if no query built it yet (so that
  // solvers made from it do not build their own). Safe to share across
  // threads; building it is not: call this before starting them. `threads`:
  // 1 builds it on the calling thread alone; otherwise (and when a query
  // builds it) a second thread builds half of its landmarks when there are
  // two cores.
  std::shared_ptr<const SearchGraph> searchGraph(int threads = 0);

  // Heap memory of the solver's own workspace (not counting the mesh; a
  // shared search graph counts in each solver that shares it).
  std::size_t memoryBytes() const;

  // Validates a surface point supplied by a caller (ids in range, weights finite).
  Status validate(const SurfacePoint& point) const;

 private:
  struct Workspace;
  const TriangleMesh& mesh_;
  std::unique_ptr<Workspace> work_;
};

}  // namespace geodesic
