#include "geodesic/geodesic_solver.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <sstream>
#include <utility>

#include "edge_path.h"
#include "exact_geodesic.h"
#include "flip_out.h"
#include "lost_surface.h"
#include "geodesic/closest_point.h"
#include "parallel_starts.h"
#include "path_relaxer.h"

namespace geodesic {
namespace {
// Typical edge lengths between a leg's ends from which its two starts run on
// two threads when it may use them (GeodesicOptions::legThreads): below, the
// hand-over costs about what it saves. The worker is kept and spins between
// legs, and a start it has not begun is taken back (parallel_starts.h), so
// that is short: on spot (30 reference pairs, 7-35 typical edges apart) 6
// gave the lowest median, 0.12-0.15 ms against 0.16-0.23 on one thread.
constexpr double kEdgesForThread = 6;
// Starts of fewer points are relaxed without flips: their relaxation is
// short (on 30 random pairs of spot, the bunny and Nefertiti the median time
// was within noise with or without flipping the edge start), and the flips'
// copy of the faces around a path that sweeps much of a small mesh would be
// most of the solver's memory (spot, flipping every edge start: 305 instead
// of 269 bytes per triangle).
constexpr int kFlipStartFrom = 64;
// The flip-outs are capped (each shortens the path, so they end; the cap
// bounds the time on any input): a flip-out moves the path past about one
// vertex, and the relaxation goes on from wherever the flips stopped.
constexpr long kFlipOutsPerVertex = 4;

// The median length of up to 1,025 edges spread over the mesh.
double typicalEdgeLength(const TriangleMesh& mesh) {
  const int n = mesh.numEdges();
  if (n == 0) return 0;
  std::vector<double> lengths;
  const int step = std::max(1, n / 1024);
  for (int e = 0; e < n; e += step) {
    const auto& ev = mesh.edgeVertices(e);
    lengths.push_back(distance(mesh.position(ev[0]), mesh.position(ev[1])));
  }
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  return lengths[lengths.size() / 2];
}

// Coincident positions are one point only within a common face: the two
// copies of a duplicated (unwelded) point lie on different sides of a seam,
// and the path between them goes around.
bool sameSurfacePoint(const TriangleMesh& mesh, const SurfacePoint& a, const SurfacePoint& b) {
  return distance(positionOf(mesh, a), positionOf(mesh, b)) <= 0 && shareFace(mesh, a, b);
}
}  // namespace

struct GeodesicSolver::Workspace {
  Workspace(const TriangleMesh& mesh, std::shared_ptr<const SearchGraph> graph)
      : search(mesh, std::move(graph)),
        relaxer(mesh),
        otherRelaxer(mesh),
        flipOut(mesh),
        otherFlipOut(mesh),
        exact(mesh),
        typicalEdge(typicalEdgeLength(mesh)) {}
  EdgePathSearch search;
  // The across-face start's search and relaxation when both starts run at
  // once; the search is made on first use and shares the graph.
  std::unique_ptr<EdgePathSearch> otherSearch;
  PathRelaxer relaxer;
  PathRelaxer otherRelaxer;
  FlipOutShortener flipOut, otherFlipOut;  // the edge start's, the across-face start's
  ExactGeodesicSearch exact;
  std::unique_ptr<ClosestPointLocator> locator;  // built on the first projection
  std::vector<SurfacePoint> leg, otherLeg;
  double typicalEdge;
  StartWorker worker;  // last: stopped before what its jobs use goes
};

GeodesicSolver::GeodesicSolver(const TriangleMesh& mesh) : GeodesicSolver(mesh, nullptr) {}

GeodesicSolver::GeodesicSolver(const TriangleMesh& mesh,
                               std::shared_ptr<const SearchGraph> searchGraph)
    : mesh_(mesh), work_(std::make_unique<Workspace>(mesh, std::move(searchGraph))) {}

std::shared_ptr<const SearchGraph> GeodesicSolver::searchGraph(int threads) {
  return work_->search.graph(threads);
}

GeodesicSolver::~GeodesicSolver() = default;

std::size_t GeodesicSolver::memoryBytes() const {
  // The second search shares the graph: only its scratch memory counts.
  const std::size_t otherSearch = work_->otherSearch ? work_->otherSearch->scratchBytes() : 0;
  return work_->search.memoryBytes() + otherSearch + work_->exact.memoryBytes() +
         work_->relaxer.memoryBytes() + work_->otherRelaxer.memoryBytes() +
         work_->flipOut.memoryBytes() + work_->otherFlipOut.memoryBytes() +
         (work_->leg.capacity() + work_->otherLeg.capacity()) * sizeof(SurfacePoint);
}

Status GeodesicSolver::validate(const SurfacePoint& p) const {
  if (mesh_.numFaces() == 0) {
    return Status::error(StatusCode::InvalidEndpoint,
                         "the mesh has no triangles (it is empty, or building it failed)");
  }
  std::ostringstream msg;
  switch (p.kind) {
    case SurfacePoint::Kind::Vertex:
      if (p.id < 0 || p.id >= mesh_.numVertices()) {
        msg << "vertex id " << p.id << " is out of range: the mesh has " << mesh_.numVertices()
            << " points (valid ids are 0.." << mesh_.numVertices() - 1 << ")";
      } else if (mesh_.vertexFace(p.id) == TriangleMesh::kNone) {
        msg << "vertex " << p.id
            << " is not used by any (non-degenerate) triangle, so it is not on the surface";
      }
      break;
    case SurfacePoint::Kind::Edge:
      if (p.id < 0 || p.id >= mesh_.numEdges()) {
        msg << "edge id " << p.id << " is out of range (the mesh has " << mesh_.numEdges()
            << " edges)";
      } else if (!(p.edgeT() >= 0 && p.edgeT() <= 1)) {
        msg << "edge parameter " << p.edgeT() << " must lie in [0, 1]";
      }
      break;
    case SurfacePoint::Kind::Face: {
      const double sum = p.coords[0] + p.coords[1] + p.coords[2];
      if (p.id < 0 || p.id >= mesh_.numFaces()) {
        msg << "face id " << p.id << " is out of range (the mesh has " << mesh_.numFaces()
            << " faces)";
      } else if (!(std::fabs(sum - 1) < 1e-9) || !(p.coords[0] >= -1e-12) ||
                 !(p.coords[1] >= -1e-12) || !(p.coords[2] >= -1e-12)) {
        msg << "barycentric weights (" << p.coords[0] << ", " << p.coords[1] << ", "
            << p.coords[2] << ") must be non-negative and sum to 1";
      }
      break;
    }
  }
  const std::string text = msg.str();
  return text.empty() ? Status::success() : Status::error(StatusCode::InvalidEndpoint, text);
}

Status GeodesicSolver::projectToSurface(const Vec3& x, SurfacePoint& point, double* dist) {
  if (!isFinite(x)) {
    return Status::error(StatusCode::InvalidEndpoint,
                         "the point to project has a NaN or infinite coordinate");
  }
  if (!work_->locator) work_->locator = std::make_unique<ClosestPointLocator>(mesh_);
  SurfacePoint closest;
  if (!work_->locator->closestPoint(x, closest, dist)) {
    return Status::error(StatusCode::InvalidMesh, "the mesh has no faces to project onto");
  }
  point = simplify(mesh_, closest);
  return Status::success();
}

Status GeodesicSolver::pathStops(const std::vector<SurfacePoint>& waypoints,
                                 const GeodesicOptions& options,
                                 std::vector<SurfacePoint>& stops) const {
  stops.clear();
  if (waypoints.size() < 2) {
    return Status::error(StatusCode::InvalidEndpoint,
                         "a path needs at least two points (a start and an end)");
  }
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    Status s = validate(waypoints[i]);
    if (!s.ok()) {
      s.message = "point " + std::to_string(i) + ": " + s.message;
      stops.clear();
      return s;
    }
    // A waypoint repeated (as PyVista's loops over all pairs of a point set
    // give start == end) adds no leg: a path between one point and itself
    // is that point.
    const SurfacePoint stop = simplify(mesh_, waypoints[i]);
    if (stops.empty() || !sameSurfacePoint(mesh_, stops.back(), stop)) stops.push_back(stop);
  }
  if (options.closedLoop) {
    if (stops.size() > 1 && sameSurfacePoint(mesh_, stops.back(), stops.front())) stops.pop_back();
    if (stops.size() < 2) {
      stops.clear();
      return Status::error(StatusCode::InvalidEndpoint,
                           "a closed loop needs at least two distinct points; all " +
                               std::to_string(waypoints.size()) +
                               " waypoints are the same surface point");
    }
    stops.push_back(stops.front());
  } else if (stops.size() == 1) {
    // Every waypoint is one point: one leg from it to itself, which
    // computeLeg returns as that single point.
    stops.push_back(stops.front());
  }
  return Status::success();
}

PathLeg GeodesicSolver::computeLeg(const std::vector<SurfacePoint>& stops, int legIndex,
                                   const GeodesicOptions& options,
                                   const std::function<bool(double)>& progress) {
  PathLeg result;
  result.certified = options.global && options.relax;
  auto fail = [&](Status status) {
    result = PathLeg();
    result.status = std::move(status);
    return result;
  };
  auto cancelled = [&] {
    return fail(Status::error(StatusCode::NotConverged, "cancelled by the caller"));
  };
  const SurfacePoint& from = stops[legIndex];
  const SurfacePoint& to = stops[legIndex + 1];
  // Progress within the leg: in the global mode its relaxation takes the
  // first fifth and the exact search the rest.
  const double relaxShare = options.global && options.relax ? 0.2 : 1.0;
  // A leg from a point to itself (pathStops gives one only when every
  // waypoint is that point) is the point: length 0, shortest by any measure,
  // so certified as a relaxed path would be.
  if (sameSurfacePoint(mesh_, from, to)) {
    result.points.assign(1, from);
    return result;
  }
  std::vector<SurfacePoint>& leg = work_->leg;
  std::vector<SurfacePoint>& other = work_->otherLeg;
  // The starts (GeodesicOptions::start): the shortest edge path, always
  // searched (its length is the result's initialLength), and the path across
  // faces. Each is searched and relaxed alone, so that the two can run on two
  // threads and give the same bits as in turn.
  const bool edgeStart = !options.relax || options.start != StartPath::AcrossFaces;
  const bool acrossStart = options.relax && options.start != StartPath::Edges;
  const bool bothStarts = edgeStart && acrossStart;
  std::function<bool(int)> onPass;
  if (progress) {
    onPass = [&](int pass) {
      const double within = 1.0 - 1.0 / (1.0 + 0.1 * pass);  // unknown total: approach 1
      return progress(relaxShare * within);
    };
  }
  Status edgeStatus, acrossStatus;
  RelaxationReport report, otherReport;
  // One start: its search, then (when `relaxIt`) its relaxation, which polls
  // `cancel` at each pass. Only the calling thread's start reports progress.
  auto runStart = [&](EdgePathSearch& search, PathRelaxer& relaxer, FlipOutShortener& flipOut,
                      bool acrossFaces, bool relaxIt, bool reportsProgress,
                      std::vector<SurfacePoint>& path, double& initialLength, Status& status,
                      RelaxationReport& relaxation, std::atomic<bool>& cancel) {
    status = search.shortestPath(from, to, path, initialLength, acrossFaces);
    if (!status.ok()) {
      cancel = true;
      return;
    }
    if (!relaxIt) return;
    if (options.flipStarts && static_cast<int>(path.size()) >= kFlipStartFrom) {
      // The flips poll `cancel` (and report progress) as the passes do; a
      // cancelled or failed shortening leaves the start path as it was.
      // JointOrder (flip_out.h): the order along the path keeps the edge
      // start's result the relaxation's more often; the start across faces
      // kept more pairs within 1e-6 of exact smallest angle first.
      const JointOrder order =
          acrossFaces ? JointOrder::SmallestAngleFirst : JointOrder::AlongThePath;
      flipOut.shorten(path, kFlipOutsPerVertex * mesh_.numVertices() + 1024, order, [&] {
        if (cancel.load()) return false;
        if (reportsProgress && onPass && !onPass(0)) cancel = true;
        return !cancel.load();
      });
    }
    // Cancelled (or the other start failed) before relaxing: never a result.
    if (cancel) {
      relaxation.cancelled = true;
      return;
    }
    relaxation = relaxer.relax(path, options.maxIterations, options.lengthTolerance, options.fan,
                               [&](int pass) {
                                 if (cancel.load()) return false;
                                 if (reportsProgress && onPass && !onPass(pass)) cancel = true;
                                 return !cancel.load();
                               });
    if (relaxation.cancelled) cancel = true;
  };
  // The edge start runs on the calling thread.
  auto edgeJob = [&](std::atomic<bool>& cancel) {
    runStart(work_->search, work_->relaxer, work_->flipOut, false, options.relax && edgeStart,
             true, leg, result.initialLength, edgeStatus, report, cancel);
  };
  double unusedLength = 0;
  auto acrossJob = [&](EdgePathSearch& search, PathRelaxer& relaxer, FlipOutShortener& flipOut,
                       bool reportsProgress, std::atomic<bool>& cancel) {
    runStart(search, relaxer, flipOut, true, true, reportsProgress, other, unusedLength,
             acrossStatus, otherReport, cancel);
  };
  StartsRun run = StartsRun::NoThread;
  if (bothStarts && options.legThreads >= 2 &&
      distance(positionOf(mesh_, from), positionOf(mesh_, to)) >=
          kEdgesForThread * work_->typicalEdge) {
    if (!work_->otherSearch) {
      work_->otherSearch = std::make_unique<EdgePathSearch>(mesh_, work_->search.graph());
    }
    run = work_->worker.runBothAtOnce(
        [&](std::atomic<bool>& cancel, bool) { edgeJob(cancel); },
        // Taken back by the calling thread, it reports progress as in turn.
        [&](std::atomic<bool>& cancel, bool onCallingThread) {
          acrossJob(*work_->otherSearch, work_->otherRelaxer, work_->otherFlipOut, onCallingThread,
                    cancel);
        },
        [&] { return !progress || progress(relaxShare * 0.5); });
  }
  if (run == StartsRun::AtOnce) {
    result.relaxationThreads = 2;
  } else if (run == StartsRun::NoThread) {
    std::atomic<bool> cancel{false};
    edgeJob(cancel);
    if (acrossStart && !cancel) {
      acrossJob(work_->search, work_->relaxer, work_->flipOut, true, cancel);
    }
  }
  result.iterations += report.passes + otherReport.passes;
  for (Status* status : {&edgeStatus, &acrossStatus}) {
    if (!status->ok()) {
      status->message = "leg " + std::to_string(legIndex) + ": " + status->message;
      return fail(*status);
    }
  }
  if (options.relax) {
    // Keep the shorter local geodesic.
    if (acrossStart && !report.cancelled &&
        (!edgeStart || otherReport.cancelled ||
         PathRelaxer::length(mesh_, other) < PathRelaxer::length(mesh_, leg))) {
      leg.swap(other);
      report = otherReport;
    }
    if (report.cancelled) return cancelled();
    if (!report.converged) {
      result.converged = false;
      result.notShortestReason =
          options.lengthTolerance > 0
              ? "stopped by the length tolerance before every vertex passed the test"
              : "the iteration cap was reached; raise the maximum number of iterations";
    }
  }
  if (options.global && options.relax) {
    // The exact search, bounded by the relaxed leg; replaces the leg by a
    // shorter path when there is one.
    ExactSearchOptions exactOptions;
    exactOptions.windowLimit = options.globalWindowLimit;
    if (progress) {
      exactOptions.progress = [&](double within) {
        return progress(relaxShare + (1 - relaxShare) * within);
      };
    }
    const ExactSearchResult exact = work_->exact.shortestPath(
        from, to, PathRelaxer::length(mesh_, leg), exactOptions);
    result.globalWindows += exact.windows;
    if (exact.cancelled) return cancelled();
    if (exact.improved) {
      // The traced path is exact up to rounding in its crossings; the
      // relaxation snaps crossings next to vertices and confirms it is
      // locally shortest (it never lengthens a path).
      leg = exact.path;
      const RelaxationReport polish =
          work_->relaxer.relax(leg, options.maxIterations, 0, options.fan, {});
      result.iterations += polish.passes;
      if (!polish.converged) {
        result.converged = false;
        result.notShortestReason =
            "the iteration cap was reached; raise the maximum number of iterations";
      }
    }
    const double length = PathRelaxer::length(mesh_, leg);
    if (!exact.certified) {
      result.certified = false;
      result.notGloballyShortestReason = "leg " + std::to_string(legIndex) + ": " + exact.reason;
    } else if (!(length <= exact.lowerBound * (1 + 1e-9))) {
      result.certified = false;
      result.notGloballyShortestReason =
          "leg " + std::to_string(legIndex) +
          ": the traced path is longer than the proven bound by more than rounding";
    } else {
      // Proven on the mesh; true of the input's surface unless a piece the
      // mesh leaves out lies within reach of a shorter path.
      const std::string leftOut =
          leftOutSurfaceWithinReach(mesh_, positionOf(mesh_, from), positionOf(mesh_, to), length);
      if (!leftOut.empty()) {
        result.certified = false;
        result.notGloballyShortestReason = "leg " + std::to_string(legIndex) + ": " + leftOut;
      }
    }
  }
  result.points = leg;
  return result;
}

GeodesicResult GeodesicSolver::joinLegs(const std::vector<PathLeg>& legs,
                                        const GeodesicOptions& options) const {
  GeodesicResult result;
  for (const PathLeg& leg : legs) {
    if (!leg.status.ok()) {
      result = GeodesicResult();
      result.status = leg.status;
      return result;
    }
  }
  bool converged = true;
  bool certified = options.global && options.relax;
  if (options.global && !options.relax) {
    result.notGloballyShortestReason = "relaxation disabled: this is the edge path";
  }
  for (std::size_t legIndex = 0; legIndex < legs.size(); ++legIndex) {
    const PathLeg& leg = legs[legIndex];
    result.initialLength += leg.initialLength;
    result.iterations += leg.iterations;
    result.globalWindows += leg.globalWindows;
    result.relaxationThreads = std::max(result.relaxationThreads, leg.relaxationThreads);
    if (!leg.converged) {
      converged = false;
      result.notShortestReason = leg.notShortestReason;
    }
    if (options.global && options.relax && !leg.certified) {
      certified = false;
      result.notGloballyShortestReason = leg.notGloballyShortestReason;
    }
    // Each leg after the first starts at the shared waypoint, which the
    // previous leg already ends with.
    result.legStarts.push_back(
        static_cast<int>(result.points.size()) - (legIndex == 0 ? 0 : 1));
    for (std::size_t i = (legIndex == 0 ? 0 : 1); i < leg.points.size(); ++i) {
      result.points.push_back({leg.points[i], positionOf(mesh_, leg.points[i])});
    }
  }
  for (std::size_t i = 1; i < result.points.size(); ++i) {
    result.length += distance(result.points[i - 1].position, result.points[i].position);
  }
  result.locallyShortest = options.relax && converged;
  result.globallyShortest = certified;
  if (!options.global) result.notGloballyShortestReason = "global mode off: the path is a local geodesic";
  if (!options.relax) result.notShortestReason = "relaxation disabled: this is the edge path";
  return result;
}

GeodesicResult GeodesicSolver::computePath(const std::vector<SurfacePoint>& waypoints,
                                           const GeodesicOptions& options) {
  auto fail = [](Status status) {
    GeodesicResult result;
    result.status = std::move(status);
    return result;
  };
  std::vector<SurfacePoint> stops;
  const Status valid = pathStops(waypoints, options, stops);
  if (!valid.ok()) return fail(valid);
  const int numLegs = static_cast<int>(stops.size()) - 1;
  // Progress: each leg is an equal share; the fractions reported never
  // decrease.
  double reported = 0;
  auto report = [&](int legIndex, double within) {
    reported = std::max(reported, (legIndex + std::min(1.0, within)) / numLegs);
    return options.progress(reported);
  };
  std::vector<PathLeg> legs(numLegs);
  for (int legIndex = 0; legIndex < numLegs; ++legIndex) {
    std::function<bool(double)> progress;
    if (options.progress) {
      progress = [&](double within) { return report(legIndex, within); };
    }
    legs[legIndex] = computeLeg(stops, legIndex, options, progress);
    if (!legs[legIndex].status.ok()) return fail(legs[legIndex].status);
    if (options.progress && !report(legIndex, 1.0)) {
      return fail(Status::error(StatusCode::NotConverged, "cancelled by the caller"));
    }
  }
  return joinLegs(legs, options);
}

}  // namespace geodesic
