#include "edge_path.h"

#include <algorithm>
#include <limits>
#include <memory>
#include <utility>

#include "edge_faces.h"
#include "path_relaxer.h"

namespace geodesic {

int anyVertexOf(const TriangleMesh& mesh, const SurfacePoint& p) {
  switch (p.kind) {
    case SurfacePoint::Kind::Vertex:
      return p.id;
    case SurfacePoint::Kind::Edge:
      return mesh.edgeVertices(p.id)[0];
    case SurfacePoint::Kind::Face:
      return mesh.faceVertices(p.id)[0];
  }
  return TriangleMesh::kNone;
}

EdgePathSearch::EdgePathSearch(const TriangleMesh& mesh, std::shared_ptr<const SearchGraph> graph)
    : mesh_(mesh), graph_(std::move(graph)) {
  // A graph made for another mesh (a caller's mistake) would index out of
  // range: not used when its vertex count differs, built anew instead.
  if (graph_ && graph_->numVertices() != mesh.numVertices()) graph_.reset();
}

std::shared_ptr<const SearchGraph> EdgePathSearch::graph(int threads) {
  if (!graph_) graph_ = std::make_shared<const SearchGraph>(mesh_, threads);
  return graph_;
}

void EdgePathSearch::links(const SurfacePoint& p, std::vector<Link>& out) const {
  out.clear();
  const Vec3 x = positionOf(mesh_, p);
  auto add = [&](int v) {
    const int s = graph_->searchId(v);
    for (const Link& l : out) {
      if (l.vertex == s) return;
    }
    out.push_back({s, distance(x, graph_->position(s))});
  };
  switch (p.kind) {
    case SurfacePoint::Kind::Vertex:
      out.push_back({graph_->searchId(p.id), 0.0});
      break;
    case SurfacePoint::Kind::Edge:  // all faces: a point inside a non-manifold edge is on every sheet
      anyFaceOfEdge(mesh_, p.id, [&](int f) {
        for (int v : mesh_.faceVertices(f)) add(v);
        return false;
      });
      break;
    case SurfacePoint::Kind::Face:
      for (int v : mesh_.faceVertices(p.id)) add(v);
      break;
  }
}

SurfacePoint EdgePathSearch::acrossCrossing(int u, int w) const {
  // The graph keeps no faces (they are only needed here, once per path
  // vertex): find the faces whose link joins u and w and take the shortest,
  // the one the search's arc weight came from. Seen from w's side too, should
  // rounding reject the link from u's side (the graph built it from one side).
  SurfacePoint best;
  double bestLength = std::numeric_limits<double>::infinity();
  for (int from : {u, w}) {
    const int to = from == u ? w : u;
    for (int i = mesh_.incidentBegin(from); i < mesh_.incidentEnd(from); ++i) {
      const int f = mesh_.incidentFace(i);
      int edge, vertex;
      double length;
      const double t = acrossLink(mesh_, f, mesh_.cornerOf(f, from), edge, vertex, length);
      if (t >= 0 && vertex == to && length < bestLength) {
        bestLength = length;
        best = SurfacePoint::onEdge(edge, t);
      }
    }
    if (bestLength < std::numeric_limits<double>::infinity()) break;
  }
  return best;
}

std::size_t EdgePathSearch::memoryBytes() const {
  return scratchBytes() + (graph_ ? graph_->memoryBytes() : 0);
}

std::size_t EdgePathSearch::scratchBytes() const {
  return state_.capacity() * sizeof(VertexState) + heap_.capacityBytes();
}

Status EdgePathSearch::prepare(const SurfacePoint& source, const SurfacePoint& target,
                               std::vector<SurfacePoint>& direct, bool& done) {
  direct.clear();
  settled_ = 0;
  done = shareFace(mesh_, source, target);
  if (done) {
    direct = {source, target};
    return Status::success();
  }
  if (mesh_.component(anyVertexOf(mesh_, source)) != mesh_.component(anyVertexOf(mesh_, target))) {
    return Status::error(StatusCode::Disconnected,
                         "the two end points lie on different connected components of the "
                         "mesh; no path joins them (pick both on the same piece of surface)");
  }
  graph();
  if (state_.empty()) {
    state_.assign(graph_->numVertices(),
                  VertexState{0, 0, TriangleMesh::kNone, 0});
  }
  links(source, sourceLinks_);
  links(target, targetLinks_);
  return Status::success();
}

int EdgePathSearch::search(const std::vector<Link>& starts, const std::vector<Link>& goals,
                           const Vec3& goal, bool acrossFaces, double& best) {
  const SearchGraph& graph = *graph_;
  if (++generation_ == 1u << 31) {  // wrapped: reset the stamps once every 2^31 - 1 searches
    for (VertexState& st : state_) st.stamp = 0;
    generation_ = 1;
  }
  const std::uint32_t seen = generation_ << 1, settled = seen | 1;
  // The heuristic of a vertex, fixed when the search first sees it: the
  // larger of the straight line to the goal and the landmarks' bound.
  const LandmarkBounds& landmarks = graph.landmarks(acrossFaces);
  const LandmarkBounds::Goal goalLandmarks = landmarks.goal(goals);
  const bool reopen = !landmarks.empty();
  auto heuristic = [&](int v) {
    return std::max(distance(graph.position(v), goal), landmarks.lowerBound(v, goalLandmarks));
  };
  // Vertices seen for the first time in this search start at infinity.
  auto touch = [&](int v) -> VertexState& {
    VertexState& st = state_[v];
    if ((st.stamp | 1) != settled) {
      st = {std::numeric_limits<double>::infinity(), heuristic(v), TriangleMesh::kNone, seen};
    }
    return st;
  };
  heap_.clear();
  auto push = [&](int v, VertexState& st, double d, int parentArc) {
    st.dist = d;
    st.parentArc = parentArc;
    st.stamp = seen;  // (re)opened: expanded when next popped
    heap_.push(d + st.heuristic, v);
    graph.prefetchArcs(v);
  };
  for (const Link& l : starts) {
    VertexState& st = touch(l.vertex);
    if (l.cost < st.dist) push(l.vertex, st, l.cost, TriangleMesh::kNone);
  }
  best = std::numeric_limits<double>::infinity();
  int bestVertex = TriangleMesh::kNone;
  while (!heap_.empty()) {
    const RadixHeap::Entry top = heap_.pop();
    if (top.key >= best) break;
    const int u = top.vertex;
    VertexState& su = state_[u];
    if (su.stamp == settled) continue;  // a stale entry: expanded already
    su.stamp = settled;
    ++settled_;
    const double du = su.dist;
    // The few vertices joined to the goal are checked here rather than
    // flagged in every vertex's state (which then fits in 24 bytes).
    for (const Link& l : goals) {
      if (l.vertex == u && du + l.cost < best) {
        best = du + l.cost;
        bestVertex = u;
      }
    }
    const int end = acrossFaces ? graph.arcEnd(u) : graph.acrossBegin(u);
    for (int a = graph.arcBegin(u); a < end; ++a) {
      const SearchGraph::Arc& arc = graph.arc(a);
      VertexState& sw = touch(arc.to);
      if (reopen) {
        // The heuristic is admissible but not consistent: the landmarks'
        // bound, by its float rounding. Raised to h(u) - |uw| (still a lower bound), keys
        // never decrease along arcs, as the monotone queue needs; a settled
        // vertex reached again by a shorter path is expanded again.
        sw.heuristic = std::max(sw.heuristic, su.heuristic - arc.length);
      } else if (sw.stamp == settled) {
        continue;
      }
      const double dw = du + arc.length;
      if (dw < sw.dist) push(arc.to, sw, dw, a);
    }
  }
  return bestVertex;
}

void EdgePathSearch::trace(const SurfacePoint& source, const SurfacePoint& target, int last,
                           std::vector<SurfacePoint>& path, double& length) {
  const SearchGraph& graph = *graph_;
  // The chain of parents from the vertex next to the goal; step k (between
  // chain_[k] and chain_[k + 1]) crossed a face when chain_[k] was reached
  // by an across arc of its parent.
  chain_.clear();
  for (int v = last; v != TriangleMesh::kNone;) {
    chain_.push_back(v);
    const int a = state_[v].parentArc;
    v = a == TriangleMesh::kNone ? TriangleMesh::kNone : graph.arcTail(a);
  }
  const std::size_t n = chain_.size();
  auto acrossStep = [&](std::size_t k) {
    return state_[chain_[k]].parentArc >= graph.acrossBegin(chain_[k + 1]);
  };
  // Vertex i of the path from the source (the search ends next to the target).
  auto vertexAt = [&](std::size_t i) { return chain_[n - 1 - i]; };
  auto crossesBefore = [&](std::size_t i) {  // the step from vertex i - 1 to i
    return acrossStep(n - 1 - i);
  };
  path.clear();
  if (!(source.kind == SurfacePoint::Kind::Vertex && source.id == graph.meshId(vertexAt(0)))) {
    path.push_back(source);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const int v = graph.meshId(vertexAt(i));
    if (i > 0 && crossesBefore(i)) {
      path.push_back(acrossCrossing(graph.meshId(vertexAt(i - 1)), v));
    }
    path.push_back(SurfacePoint::atVertex(v));
  }
  if (!(target.kind == SurfacePoint::Kind::Vertex && target.id == graph.meshId(vertexAt(n - 1)))) {
    path.push_back(target);
  }
  // The search summed float weights: the length is that of the polyline,
  // summed from the source as a forward search does (so, for a path along
  // edges, what a search in double precision would have found).
  length = PathRelaxer::length(mesh_, path);
}

Status EdgePathSearch::shortestPath(const SurfacePoint& source, const SurfacePoint& target,
                                    std::vector<SurfacePoint>& path, double& length,
                                    bool acrossFaces) {
  bool done = false;
  Status status = prepare(source, target, path, done);
  if (!status.ok() || done) {
    length = done ? distance(positionOf(mesh_, source), positionOf(mesh_, target)) : 0;
    return status;
  }
  double best;
  const int last =
      search(sourceLinks_, targetLinks_, positionOf(mesh_, target), acrossFaces, best);
  if (last == TriangleMesh::kNone) return noEdgePath();
  trace(source, target, last, path, length);
  return Status::success();
}

Status EdgePathSearch::noEdgePath() {
  return Status::error(StatusCode::Disconnected,
                       "no edge path joins the two end points (they are separated by cut "
                       "or non-manifold edges)");
}

}  // namespace geodesic
