#include "edge_path.h"

#include <algorithm>
#include <limits>
#include <memory>
#include <utility>

#include "edge_faces.h"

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
    : mesh_(mesh), graph_(std::move(graph)) {}

std::shared_ptr<const SearchGraph> EdgePathSearch::graph() {
  if (!graph_) graph_ = std::make_shared<const SearchGraph>(mesh_);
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
  return state_.capacity() * sizeof(VertexState) + heap_.capacity() * sizeof(HeapEntry) +
         (graph_ ? graph_->memoryBytes() : 0);
}

Status EdgePathSearch::shortestPath(const SurfacePoint& source, const SurfacePoint& target,
                                    std::vector<SurfacePoint>& path, double& length,
                                    bool acrossFaces) {
  path.clear();
  length = 0;
  settled_ = 0;
  const Vec3 targetPos = positionOf(mesh_, target);
  if (shareFace(mesh_, source, target)) {
    path = {source, target};
    length = distance(positionOf(mesh_, source), targetPos);
    return Status::success();
  }
  if (mesh_.component(anyVertexOf(mesh_, source)) != mesh_.component(anyVertexOf(mesh_, target))) {
    return Status::error(StatusCode::Disconnected,
                         "the two end points lie on different connected components of the "
                         "mesh; no path joins them (pick both on the same piece of surface)");
  }
  const SearchGraph& graph = *this->graph();
  if (state_.empty()) {
    state_.assign(graph.numVertices(),
                  VertexState{0, 0, TriangleMesh::kNone, TriangleMesh::kNone, 0, 0});
  }
  if (++generation_ == 0) {  // wrapped: reset the stamps once every 2^32 queries
    for (VertexState& st : state_) st.stamp = st.closed = 0;
    generation_ = 1;
  }
  links(source, sourceLinks_);
  links(target, targetLinks_);
  // Vertices seen for the first time in this search start at infinity.
  auto touch = [&](int v) -> VertexState& {
    VertexState& st = state_[v];
    if (st.stamp != generation_) {
      st = {std::numeric_limits<double>::infinity(), distance(graph.position(v), targetPos),
            TriangleMesh::kNone, TriangleMesh::kNone, generation_, 0};
    }
    return st;
  };
  heap_.clear();
  auto push = [&](int v, VertexState& st, double d, int parent, int parentArc) {
    st.dist = d;
    st.parent = parent;
    st.parentArc = parentArc;
    heap_.push_back({d + st.heuristic, v});
    std::push_heap(heap_.begin(), heap_.end());
  };
  for (const Link& l : sourceLinks_) {
    VertexState& st = touch(l.vertex);
    if (l.cost < st.dist) push(l.vertex, st, l.cost, TriangleMesh::kNone, TriangleMesh::kNone);
  }
  double best = std::numeric_limits<double>::infinity();
  int bestVertex = TriangleMesh::kNone;
  while (!heap_.empty()) {
    const HeapEntry top = heap_.front();
    std::pop_heap(heap_.begin(), heap_.end());
    heap_.pop_back();
    if (top.key >= best) break;
    const int u = top.vertex;
    VertexState& su = state_[u];
    if (su.closed == generation_) continue;
    su.closed = generation_;
    ++settled_;
    const double du = su.dist;
    // The few vertices joined to the target are checked here rather than
    // flagged in every vertex's state (which then fits in 32 bytes).
    for (const Link& l : targetLinks_) {
      if (l.vertex == u && du + l.cost < best) {
        best = du + l.cost;
        bestVertex = u;
      }
    }
    const int end = acrossFaces ? graph.arcEnd(u) : graph.acrossBegin(u);
    for (int a = graph.arcBegin(u); a < end; ++a) {
      const SearchGraph::Arc& arc = graph.arc(a);
      VertexState& sw = touch(arc.to);
      if (sw.closed == generation_) continue;
      const double dw = du + arc.length;
      if (dw < sw.dist) push(arc.to, sw, dw, u, a);
    }
  }
  if (bestVertex == TriangleMesh::kNone) {
    return Status::error(StatusCode::Disconnected,
                         "no edge path joins the two end points (they are separated by cut "
                         "or non-manifold edges)");
  }
  std::vector<int> vertices;  // search ids, target end first
  for (int v = bestVertex; v != TriangleMesh::kNone; v = state_[v].parent) vertices.push_back(v);
  std::reverse(vertices.begin(), vertices.end());
  const int first = graph.meshId(vertices.front()), last = graph.meshId(vertices.back());
  if (!(source.kind == SurfacePoint::Kind::Vertex && source.id == first)) path.push_back(source);
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const int s = vertices[i], v = graph.meshId(s);
    if (i > 0 && state_[s].parentArc >= graph.acrossBegin(vertices[i - 1])) {
      path.push_back(acrossCrossing(graph.meshId(vertices[i - 1]), v));
    }
    path.push_back(SurfacePoint::atVertex(v));
  }
  if (!(target.kind == SurfacePoint::Kind::Vertex && target.id == last)) path.push_back(target);
  // The search summed float weights: the length is that of the polyline,
  // summed from the source as the search did (so, for a path along edges,
  // what a search in double precision would have found).
  Vec3 previous = positionOf(mesh_, path.front());
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec3 next = positionOf(mesh_, path[i]);
    length += distance(previous, next);
    previous = next;
  }
  return Status::success();
}

}  // namespace geodesic
