#include "edge_path.h"

#include <algorithm>
#include <limits>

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

EdgePathSearch::EdgePathSearch(const TriangleMesh& mesh)
    : mesh_(mesh),
      state_(mesh.numVertices(), VertexState{0, 0, 0, TriangleMesh::kNone, TriangleMesh::kNone, 0, 0}) {}

void EdgePathSearch::links(const SurfacePoint& p, std::vector<Link>& out) const {
  out.clear();
  const Vec3 x = positionOf(mesh_, p);
  auto add = [&](int v) {
    for (const Link& l : out) {
      if (l.vertex == v) return;
    }
    out.push_back({v, distance(x, mesh_.position(v))});
  };
  switch (p.kind) {
    case SurfacePoint::Kind::Vertex:
      out.push_back({p.id, 0.0});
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

double EdgePathSearch::acrossLink(int f, int corner, int& edge, int& vertex,
                                  double& length) const {
  const int k = (corner + 1) % 3;  // the edge opposite the corner
  const int g = mesh_.faceAcross(f, k);
  if (g == TriangleMesh::kNone) return -1;
  const auto& fv = mesh_.faceVertices(f);
  const int a = fv[k], b = fv[(k + 1) % 3];
  const auto& gv = mesh_.faceVertices(g);
  vertex = gv[0] != a && gv[0] != b ? gv[0] : (gv[1] != a && gv[1] != b ? gv[1] : gv[2]);
  edge = mesh_.faceEdge(f, k);
  // Unfold: a at the origin, b on the x axis, c above, d below.
  const Vec3 A = mesh_.position(a), ab = mesh_.position(b) - A;
  const double lab = norm(ab);
  const Vec3 c = mesh_.position(fv[corner]) - A, d = mesh_.position(vertex) - A;
  const double cx = dot(c, ab) / lab, cy = norm(cross(ab, c)) / lab;
  const double dx = dot(d, ab) / lab, dy = norm(cross(ab, d)) / lab;
  if (!(cy + dy > 0)) return -1;
  const double x = cx + (dx - cx) * cy / (cy + dy);
  const double t = x / lab;
  if (!(t > 1e-9 && t < 1 - 1e-9)) return -1;
  length = std::sqrt((dx - cx) * (dx - cx) + (cy + dy) * (cy + dy));
  return mesh_.edgeVertices(edge)[0] == a ? t : 1 - t;
}

std::size_t EdgePathSearch::memoryBytes() const {
  return state_.capacity() * sizeof(VertexState) + acrossVertex_.capacity() * sizeof(int) +
         acrossLength_.capacity() * sizeof(float) + heap_.capacity() * sizeof(HeapEntry);
}

void EdgePathSearch::buildAcrossLinks() {
  const int n = mesh_.incidentEnd(mesh_.numVertices() - 1);
  acrossVertex_.assign(n, TriangleMesh::kNone);
  acrossLength_.assign(n, 0.0f);
  // Slot of the incidence (v, f) in v's list of faces.
  auto slot = [&](int v, int f) {
    int i = mesh_.incidentBegin(v);
    while (mesh_.incidentFace(i) != f) ++i;
    return i;
  };
  // A link joins the two corners opposite an interior edge, in both
  // directions: compute it once per edge, from the face with the lower id.
  for (int f = 0; f < mesh_.numFaces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int g = mesh_.faceAcross(f, k);
      if (g == TriangleMesh::kNone || g < f) continue;
      const int corner = (k + 2) % 3;  // opposite edge k
      int edge, w;
      double length;
      if (acrossLink(f, corner, edge, w, length) < 0) continue;
      const int c = mesh_.faceVertices(f)[corner];
      const int i = slot(c, f), j = slot(w, g);
      acrossVertex_[i] = w;
      acrossVertex_[j] = c;
      acrossLength_[i] = acrossLength_[j] = static_cast<float>(length);
    }
  }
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
  if (acrossFaces && acrossVertex_.empty()) buildAcrossLinks();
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
      st = {std::numeric_limits<double>::infinity(), distance(mesh_.position(v), targetPos),
            std::numeric_limits<double>::infinity(), TriangleMesh::kNone, TriangleMesh::kNone,
            generation_, 0};
    }
    return st;
  };
  for (const Link& l : targetLinks_) touch(l.vertex).targetCost = l.cost;
  heap_.clear();
  auto push = [&](int v, VertexState& st, double d, int parent, int via) {
    st.dist = d;
    st.parent = parent;
    st.via = via;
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
    if (du + su.targetCost < best) {
      best = du + su.targetCost;
      bestVertex = u;
    }
    const Vec3 pu = mesh_.position(u);
    for (int i = mesh_.neighborBegin(u); i < mesh_.neighborEnd(u); ++i) {
      const int w = mesh_.neighbor(i);
      VertexState& sw = touch(w);
      if (sw.closed == generation_) continue;
      const double dw = du + distance(pu, mesh_.position(w));
      if (dw < sw.dist) push(w, sw, dw, u, TriangleMesh::kNone);
    }
    if (!acrossFaces) continue;
    for (int i = mesh_.incidentBegin(u); i < mesh_.incidentEnd(u); ++i) {
      const int w = acrossVertex_[i];
      if (w == TriangleMesh::kNone) continue;
      VertexState& sw = touch(w);
      if (sw.closed == generation_) continue;
      const double dw = du + acrossLength_[i];
      // The face on u's side of the crossed edge.
      if (dw < sw.dist) push(w, sw, dw, u, mesh_.incidentFace(i));
    }
  }
  if (bestVertex == TriangleMesh::kNone) {
    return Status::error(StatusCode::Disconnected,
                         "no edge path joins the two end points (they are separated by cut "
                         "or non-manifold edges)");
  }
  std::vector<int> vertices;
  for (int v = bestVertex; v != TriangleMesh::kNone; v = state_[v].parent) vertices.push_back(v);
  std::reverse(vertices.begin(), vertices.end());
  if (!(source.kind == SurfacePoint::Kind::Vertex && source.id == vertices.front())) {
    path.push_back(source);
  }
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const int v = vertices[i];
    const int f = state_[v].via;
    if (i > 0 && f != TriangleMesh::kNone) {
      int edge, w;
      double linkLength;
      const double t = acrossLink(f, mesh_.cornerOf(f, vertices[i - 1]), edge, w, linkLength);
      path.push_back(SurfacePoint::onEdge(edge, t));
    }
    path.push_back(SurfacePoint::atVertex(v));
  }
  if (!(target.kind == SurfacePoint::Kind::Vertex && target.id == vertices.back())) {
    path.push_back(target);
  }
  length = best;
  return Status::success();
}

}  // namespace geodesic
