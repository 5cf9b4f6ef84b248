#include "path_relaxer.h"

#include "edge_faces.h"

#include <algorithm>

namespace geodesic {
namespace {

// Runs of at least this many points keep their unfolded portals for the next
// straightening (SleeveStraightener's records); a shorter one is unfolded
// again, which costs about what keeping it would, and keeps the scratch
// memory of short paths small.
constexpr std::size_t kRecordedRun = 128;

bool samePoint(const SurfacePoint& a, const SurfacePoint& b) {
  if (a.kind != b.kind || a.id != b.id) return false;
  return a.kind == SurfacePoint::Kind::Vertex || a.coords == b.coords;
}

// Index k (0..2) of edge e in face f, or -1.
int edgeIndexIn(const TriangleMesh& mesh, int f, int e) {
  for (int k = 0; k < 3; ++k) {
    if (mesh.faceEdge(f, k) == e) return k;
  }
  return -1;
}

// The edge of face f at vertex `apex` that is not `spoke`.
int otherSpoke(const TriangleMesh& mesh, int f, int apex, int spoke) {
  const int c = mesh.cornerOf(f, apex);
  const int e1 = mesh.faceEdge(f, c), e2 = mesh.faceEdge(f, (c + 2) % 3);
  return e1 == spoke ? e2 : e1;
}

// Drops repeated points and every interior edge point whose two neighbours
// share a face: the straight segment inside that face is never longer. This
// covers runs along one edge and "bounces" (a face entered and left through
// the same point's edge, as left when a fan replacement ends at a vertex of
// the next crossed edge), which the run straightening cannot unfold and the
// vertex test never sees. The stamp of a merged point is the newer one, and
// the neighbours of a dropped point inherit its stamp (they are joined anew).
// Only triples holding a point stamped `since` or later are tested: every
// other triple was already adjacent, and kept, when the path was last cleaned
// (points that become neighbours always get a new stamp), and the test is the
// bulk of a pass's work on a long path that changed in one place.
void removeDegenerate(const TriangleMesh& mesh, std::vector<PathRelaxer::Node>& path, int since) {
  std::size_t out = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    PathRelaxer::Node p = path[i];
    // path[out - 1] is interior when out >= 2: the first point stays.
    while (out > 1 && path[out - 1].point.kind == SurfacePoint::Kind::Edge &&
           (p.stamp >= since || path[out - 1].stamp >= since || path[out - 2].stamp >= since) &&
           shareFace(mesh, path[out - 2].point, p.point)) {
      const int stamp = std::max(path[out - 1].stamp, p.stamp);
      --out;
      path[out - 1].stamp = std::max(path[out - 1].stamp, stamp);
      p.stamp = stamp;
    }
    if (out > 0 && samePoint(path[out - 1].point, p.point)) {
      path[out - 1].stamp = std::max(path[out - 1].stamp, p.stamp);
      if (i + 1 == path.size()) path[out - 1].point = p.point;  // keep the fixed last point
      continue;
    }
    path[out++] = p;
  }
  path.resize(out);
}

}  // namespace

PathRelaxer::PathRelaxer(const TriangleMesh& mesh) : mesh_(mesh), sleeve_(mesh) {}

double PathRelaxer::length(const TriangleMesh& mesh, const std::vector<SurfacePoint>& path) {
  double total = 0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    total += distance(positionOf(mesh, path[i - 1]), positionOf(mesh, path[i]));
  }
  return total;
}

std::size_t PathRelaxer::memoryBytes() const {
  std::size_t ints = runEdges_.capacity() + runRecords_.capacity() + outRecords_.capacity() +
                     keptRecords_.capacity() + spokes_[0].capacity() + spokes_[1].capacity();
  std::size_t points = runPoints_.capacity() + runOut_.capacity() + fanPaths_[0].capacity() +
                       fanPaths_[1].capacity();
  return sleeve_.memoryBytes() +
         (nodes_.capacity() + next_.capacity() + scratch_.capacity()) * sizeof(Node) +
         ints * sizeof(int) + points * sizeof(SurfacePoint) +
         starts_.capacity() * sizeof(starts_[0]);
}

bool PathRelaxer::locate(int apex, const SurfacePoint& p, Location& where) const {
  where = Location();
  switch (p.kind) {
    case SurfacePoint::Kind::Vertex:
      where.onSpoke = true;
      where.spoke = mesh_.findEdge(apex, p.id);
      return where.spoke != TriangleMesh::kNone;
    case SurfacePoint::Kind::Edge: {
      const auto& ev = mesh_.edgeVertices(p.id);
      if (ev[0] == apex || ev[1] == apex) {
        where.onSpoke = true;
        where.spoke = p.id;
        return true;
      }
      return anyFaceOfEdge(mesh_, p.id, [&](int f) {
        where.face = f;
        return mesh_.cornerOf(f, apex) >= 0;
      });
    }
    case SurfacePoint::Kind::Face:
      where.face = p.id;
      return mesh_.cornerOf(p.id, apex) >= 0;
  }
  return false;
}

bool PathRelaxer::sweep(int apex, int start, int exit, const Location& next,
                        std::vector<int>& spokes) const {
  spokes.clear();
  int face = start, spoke = exit;
  for (int guard = 0; guard <= mesh_.numFaces(); ++guard) {
    if (next.onSpoke && next.spoke == spoke) return true;
    spokes.push_back(spoke);
    const int k = edgeIndexIn(mesh_, face, spoke);
    const int across = k < 0 ? TriangleMesh::kNone : mesh_.faceAcross(face, k);
    if (across == TriangleMesh::kNone || across == start) return false;
    if (!next.onSpoke && next.face == across) return true;
    spoke = otherSpoke(mesh_, across, apex, spoke);
    face = across;
  }
  return false;
}

bool PathRelaxer::bypassVertex(const SurfacePoint& prev, int apex, const SurfacePoint& next,
                               std::vector<SurfacePoint>& replacement) {
  replacement.clear();
  Location from, to;
  if (!locate(apex, prev, from) || !locate(apex, next, to)) return false;
  const Vec3 p0 = positionOf(mesh_, prev), p1 = positionOf(mesh_, next), a = mesh_.position(apex);
  const double current = distance(p0, a) + distance(a, p1);
  // Gains below this are rounding noise, not a shorter path.
  const double minGain = 1e-12 * current;
  if (shareFace(mesh_, prev, next)) {  // the one-triangle case
    return distance(p0, p1) < current - minGain;
  }
  // The sides: leave the neighbour's face (or each face of its spoke: three
  // or more at a non-manifold spoke, one per sheet) through the spoke that
  // does not hold it.
  starts_.clear();
  if (from.onSpoke) {
    anyFaceOfEdge(mesh_, from.spoke, [&](int f) {
      starts_.push_back({f, otherSpoke(mesh_, f, apex, from.spoke)});
      return false;
    });
  } else {
    const int c = mesh_.cornerOf(from.face, apex);
    starts_.push_back({from.face, mesh_.faceEdge(from.face, c)});
    starts_.push_back({from.face, mesh_.faceEdge(from.face, (c + 2) % 3)});
  }
  double best = current - minGain;
  int bestSide = -1;  // the slot of spokes_ and fanPaths_ holding the best side
  for (const std::array<int, 2>& start : starts_) {
    const int side = bestSide == 0 ? 1 : 0;  // a slot not holding the best side
    if (!sweep(apex, start[0], start[1], to, spokes_[side])) continue;
    double length;
    if (sleeve_.straighten(prev, spokes_[side], next, fanPaths_[side])) {
      length = sleeve_.straightLength();
    } else if (!fanByMinimizer(apex, prev, next, spokes_[side], fanPaths_[side], length)) {
      continue;
    }
    if (length < best) {  // false for NaN (degenerate fan triangles)
      best = length;
      bestSide = side;
    }
  }
  if (bestSide < 0) return false;
  replacement.swap(fanPaths_[bestSide]);
  return true;
}

bool PathRelaxer::fanByMinimizer(int apex, const SurfacePoint& prev, const SurfacePoint& next,
                                 const std::vector<int>& spokes, std::vector<SurfacePoint>& path,
                                 double& length) {
  path.clear();
  fan_.apex = mesh_.position(apex);
  fan_.p0 = positionOf(mesh_, prev);
  fan_.p1 = positionOf(mesh_, next);
  fan_.spokes.clear();
  for (int e : spokes) {
    const auto& ev = mesh_.edgeVertices(e);
    fan_.spokes.push_back(mesh_.position(ev[0] == apex ? ev[1] : ev[0]));
  }
  const FanSolution sol = minimizeFan(fan_, fanOptions_);
  if (!sol.shortened) return false;
  length = sol.length;
  for (std::size_t i = 0; i < spokes.size(); ++i) {
    const int e = spokes[i];
    const auto& ev = mesh_.edgeVertices(e);
    const double t = sol.t[i];
    SurfacePoint q;
    if (t <= 0) {
      q = SurfacePoint::atVertex(apex);
    } else if (t >= 1) {
      q = SurfacePoint::atVertex(ev[0] == apex ? ev[1] : ev[0]);
    } else {
      q = SurfacePoint::onEdge(e, ev[0] == apex ? t : 1 - t);
    }
    if (path.empty() || !samePoint(path.back(), q)) path.push_back(q);
  }
  return true;
}

void PathRelaxer::straightenRuns(std::vector<Node>& path, int since, int stamp) {
  scratch_.clear();
  scratch_.push_back(path[0]);
  const std::size_t n = path.size();
  for (std::size_t i = 0; i + 1 < n;) {
    std::size_t j = i + 1;
    bool moved = path[i].stamp >= since;
    while (j + 1 < n && path[j].point.kind == SurfacePoint::Kind::Edge) {
      moved = moved || path[j].stamp >= since;
      ++j;
    }
    moved = moved || path[j].stamp >= since;
    // A run none of whose points moved since it was last straightened is straight.
    if (j > i + 1 && moved) {
      runEdges_.clear();
      runPoints_.clear();
      runRecords_.clear();
      for (std::size_t r = i + 1; r < j; ++r) {
        runEdges_.push_back(path[r].point.id);
        runPoints_.push_back(path[r].point);
        runRecords_.push_back(path[r].record);
      }
      // A short run is unfolded again at little cost: its portals are not kept.
      const bool recorded = j - i - 1 >= kRecordedRun;
      bool accepted = false;
      if (sleeve_.straighten(path[i].point, runEdges_, path[j].point, runOut_, runRecords_.data(),
                             recorded ? &outRecords_ : nullptr) &&
          // Unchanged: keep the old stamps (and skip the lengths).
          !(runOut_.size() == runPoints_.size() &&
            std::equal(runOut_.begin(), runOut_.end(), runPoints_.begin(), samePoint))) {
        // Both in the unfolded strip: never lengthen, even by rounding.
        accepted = sleeve_.straightLength() <= sleeve_.unfoldedLength(runPoints_.data());
      }
      if (accepted) {
        for (std::size_t r = 0; r < runOut_.size(); ++r) {
          scratch_.push_back({runOut_[r], stamp, recorded ? outRecords_[r] : TriangleMesh::kNone});
        }
      } else {
        scratch_.insert(scratch_.end(), path.begin() + i + 1, path.begin() + j);
      }
    } else {
      scratch_.insert(scratch_.end(), path.begin() + i + 1, path.begin() + j);
    }
    scratch_.push_back(path[j]);
    i = j;
  }
  path.swap(scratch_);
}

RelaxationReport PathRelaxer::relax(std::vector<SurfacePoint>& points, int maxPasses,
                                    double lengthTolerance, const FanOptions& fanOptions,
                                    const std::function<bool(int)>& progress) {
  fanOptions_ = fanOptions;
  RelaxationReport report;
  // Stamps: the step in which a point last appeared or moved. Pass p has two
  // steps: straightening (stamp 2p) and bypassing (2p + 1); the start path
  // counts as the bypassing step of pass 0. A vertex whose neighbours and
  // itself did not change since it passed the test passes it again, and a run
  // that no bypass touched since it was straightened is still straight, so
  // each step only revisits what changed since it last ran.
  nodes_.clear();
  sleeve_.clearRecords();
  for (const SurfacePoint& p : points) nodes_.push_back({p, 1});
  removeDegenerate(mesh_, nodes_, 0);
  double previous = length(mesh_, points);
  std::vector<SurfacePoint> replacement;
  for (int pass = 1; pass <= maxPasses; ++pass) {
    report.passes = pass;
    const int straightened = 2 * pass, bypassedStamp = 2 * pass + 1;
    // Drop the unfolded portals no path point refers to any more.
    if (sleeve_.recordCount() > 4 * nodes_.size() + 64) {
      keptRecords_.clear();
      for (Node& node : nodes_) {
        if (node.record == TriangleMesh::kNone) continue;
        keptRecords_.push_back(node.record);
        node.record = static_cast<int>(keptRecords_.size()) - 1;
      }
      sleeve_.keepRecords(keptRecords_);
    }
    // Straighten the runs the previous bypassing step changed (all in pass 1).
    straightenRuns(nodes_, straightened - 1, straightened);
    removeDegenerate(mesh_, nodes_, straightened);
    // Test the vertices that changed in the previous pass or in this one.
    const int since = straightened - 2;
    bool bypassed = false;
    next_.clear();
    next_.push_back(nodes_[0]);
    for (std::size_t i = 1; i + 1 < nodes_.size(); ++i) {
      const Node& p = nodes_[i];
      const bool changed =
          next_.back().stamp >= since || p.stamp >= since || nodes_[i + 1].stamp >= since;
      if (changed && p.point.kind == SurfacePoint::Kind::Vertex &&
          bypassVertex(next_.back().point, p.point.id, nodes_[i + 1].point, replacement)) {
        // The neighbours now belong to a new run (even when the replacement is
        // empty), so they count as changed too.
        next_.back().stamp = bypassedStamp;
        nodes_[i + 1].stamp = bypassedStamp;
        for (const SurfacePoint& q : replacement) next_.push_back({q, bypassedStamp});
        bypassed = true;
      } else {
        next_.push_back(p);
      }
    }
    next_.push_back(nodes_.back());
    nodes_.swap(next_);
    removeDegenerate(mesh_, nodes_, bypassedStamp);
    if (!bypassed) {
      report.converged = true;
      break;
    }
    if (lengthTolerance > 0) {
      points.clear();
      for (const Node& node : nodes_) points.push_back(node.point);
      const double current = length(mesh_, points);
      if (previous - current < lengthTolerance * current) break;
      previous = current;
    }
    if (progress && !progress(pass)) {
      report.cancelled = true;
      break;
    }
  }
  if (!report.converged) {  // the last pass bypassed vertices: straighten once more
    straightenRuns(nodes_, 2 * report.passes + 1, 2 * report.passes + 2);
    removeDegenerate(mesh_, nodes_, 2 * report.passes + 2);
  }
  points.clear();
  for (const Node& node : nodes_) points.push_back(node.point);
  return report;
}

}  // namespace geodesic
