#include "edge_path.h"

#include <algorithm>
#include <limits>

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
      dist_(mesh.numVertices()),
      parent_(mesh.numVertices()),
      parentVia_(mesh.numVertices()),
      stamp_(mesh.numVertices(), 0),
      closedStamp_(mesh.numVertices(), 0),
      targetCost_(mesh.numVertices()) {}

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
    case SurfacePoint::Kind::Edge:
      for (int f : mesh_.edgeFaces(p.id)) {
        if (f == TriangleMesh::kNone) continue;
        for (int v : mesh_.faceVertices(f)) add(v);
      }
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
  return dist_.capacity() * sizeof(double) + targetCost_.capacity() * sizeof(double) +
         (parent_.capacity() + parentVia_.capacity() + acrossVertex_.capacity()) * sizeof(int) +
         (stamp_.capacity() + closedStamp_.capacity()) * sizeof(std::uint32_t) +
         acrossLength_.capacity() * sizeof(float) + heap_.capacity() * sizeof(HeapEntry);
}

void EdgePathSearch::buildAcrossLinks() {
  const int n = mesh_.incidentEnd(mesh_.numVertices() - 1);
  acrossVertex_.assign(n, TriangleMesh::kNone);
  acrossLength_.assign(n, 0.0f);
  for (int v = 0; v < mesh_.numVertices(); ++v) {
    for (int i = mesh_.incidentBegin(v); i < mesh_.incidentEnd(v); ++i) {
      const int f = mesh_.incidentFace(i);
      int edge, w;
      double length;
      if (acrossLink(f, mesh_.cornerOf(f, v), edge, w, length) >= 0) {
        acrossVertex_[i] = w;
        acrossLength_[i] = static_cast<float>(length);
      }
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
    std::fill(stamp_.begin(), stamp_.end(), 0);
    std::fill(closedStamp_.begin(), closedStamp_.end(), 0);
    generation_ = 1;
  }
  links(source, sourceLinks_);
  links(target, targetLinks_);
  // targetCost_ marks the vertices joined to the target, valid when the
  // vertex is stamped; vertices seen only as target links start at infinity.
  auto touch = [&](int v) {
    if (!seen(v)) {
      stamp_[v] = generation_;
      dist_[v] = std::numeric_limits<double>::infinity();
      targetCost_[v] = std::numeric_limits<double>::infinity();
      parent_[v] = TriangleMesh::kNone;
      parentVia_[v] = TriangleMesh::kNone;
    }
  };
  for (const Link& l : targetLinks_) {
    touch(l.vertex);
    targetCost_[l.vertex] = l.cost;
  }
  heap_.clear();
  auto heuristic = [&](int v) { return distance(mesh_.position(v), targetPos); };
  for (const Link& l : sourceLinks_) {
    touch(l.vertex);
    if (l.cost < dist_[l.vertex]) {
      dist_[l.vertex] = l.cost;
      heap_.push_back({l.cost + heuristic(l.vertex), l.vertex});
      std::push_heap(heap_.begin(), heap_.end());
    }
  }
  double best = std::numeric_limits<double>::infinity();
  int bestVertex = TriangleMesh::kNone;
  while (!heap_.empty()) {
    const HeapEntry top = heap_.front();
    std::pop_heap(heap_.begin(), heap_.end());
    heap_.pop_back();
    if (top.key >= best) break;
    const int u = top.vertex;
    if (closedStamp_[u] == generation_) continue;
    closedStamp_[u] = generation_;
    ++settled_;
    const double du = dist_[u];
    if (du + targetCost_[u] < best) {
      best = du + targetCost_[u];
      bestVertex = u;
    }
    for (int i = mesh_.neighborBegin(u); i < mesh_.neighborEnd(u); ++i) {
      const int w = mesh_.neighbor(i);
      touch(w);
      if (closedStamp_[w] == generation_) continue;
      const double dw = du + distance(mesh_.position(u), mesh_.position(w));
      if (dw < dist_[w]) {
        dist_[w] = dw;
        parent_[w] = u;
        parentVia_[w] = TriangleMesh::kNone;
        heap_.push_back({dw + heuristic(w), w});
        std::push_heap(heap_.begin(), heap_.end());
      }
    }
    if (!acrossFaces) continue;
    for (int i = mesh_.incidentBegin(u); i < mesh_.incidentEnd(u); ++i) {
      const int w = acrossVertex_[i];
      if (w == TriangleMesh::kNone) continue;
      touch(w);
      if (closedStamp_[w] == generation_) continue;
      const double dw = du + acrossLength_[i];
      if (dw < dist_[w]) {
        dist_[w] = dw;
        parent_[w] = u;
        parentVia_[w] = mesh_.incidentFace(i);  // the face on u's side
        heap_.push_back({dw + heuristic(w), w});
        std::push_heap(heap_.begin(), heap_.end());
      }
    }
  }
  if (bestVertex == TriangleMesh::kNone) {
    return Status::error(StatusCode::Disconnected,
                         "no edge path joins the two end points (they are separated by cut "
                         "or non-manifold edges)");
  }
  std::vector<int> vertices;
  for (int v = bestVertex; v != TriangleMesh::kNone; v = parent_[v]) vertices.push_back(v);
  std::reverse(vertices.begin(), vertices.end());
  if (!(source.kind == SurfacePoint::Kind::Vertex && source.id == vertices.front())) {
    path.push_back(source);
  }
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const int v = vertices[i];
    const int f = parentVia_[v];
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
