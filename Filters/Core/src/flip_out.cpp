#include "flip_out.h"

#include <algorithm>

#include "path_relaxer.h"
#include "scratch_room.h"

namespace geodesic {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Joints within this of pi (radians) are left to the relaxation's test.
constexpr double kAngleSlack = 1e-9;
constexpr double kStays = 10;  // the angle given a joint that stays (above any)
// How many flip-outs between two calls of the caller's keepGoing.
constexpr int kCheckEvery = 256;

}  // namespace

bool FlipOutShortener::laterJoint(const Joint& a, const Joint& b) { return a.angle > b.angle; }

std::size_t FlipOutShortener::memoryBytes() const {
  return triangulation_.memoryBytes() + segments_.capacity() * sizeof(Segment) +
         waiting_.capacity() * sizeof(Joint) + across_.capacity() * sizeof(Across) +
         (onPath_.capacity() + wedge_.capacity() + replacement_.capacity()) * sizeof(int) +
         (crossings_.capacity() + result_.capacity()) * sizeof(SurfacePoint);
}

double FlipOutShortener::jointAngle(int s, bool& onLeft) {
  IntrinsicTriangulation& tri = triangulation_;
  const int in = segments_[s].halfedge, out = segments_[segments_[s].next].halfedge;
  const int b = tri.head(in);
  if (!tri.prepare(b)) {
    failed_ = true;
    return kStays;
  }
  const int back = tri.twin(in);  // b -> a
  if (back == out) return kStays;
  // The angle counterclockwise from `from` to `to` around b, or kStays when
  // the sweep meets the mesh boundary (that side is not the surface's).
  auto sweep = [&](int from, int to) {
    double angle = 0;
    for (int g = from, guard = 0; g != to; g = tri.ccw(g)) {
      if (!tri.hasFace(g) || ++guard > tri.numHalfedges()) return kStays;
      angle += tri.cornerAngle(g);
    }
    return angle;
  };
  // The path's left runs counterclockwise from out (b -> c) to back.
  const double left = sweep(out, back);
  const double right = tri.interior(b) ? tri.coneAngle(b) - left : sweep(back, out);
  onLeft = left <= right;
  return onLeft ? left : right;
}

void FlipOutShortener::push(int s) {
  if (s == TriangleMesh::kNone || segments_[s].next == TriangleMesh::kNone) return;
  bool onLeft = false;
  const double angle = jointAngle(s, onLeft);
  if (!(angle < kPi - kAngleSlack)) return;
  const int b = triangulation_.head(segments_[s].halfedge);
  waiting_.push_back({angle, s, segments_[s].next, triangulation_.fanVersion(b), onLeft});
  if (order_ == JointOrder::SmallestAngleFirst) {
    std::push_heap(waiting_.begin(), waiting_.end(), laterJoint);
  }
}

bool FlipOutShortener::popJoint(Joint& joint) {
  if (order_ == JointOrder::SmallestAngleFirst) {
    if (waiting_.empty()) return false;
    std::pop_heap(waiting_.begin(), waiting_.end(), laterJoint);
    joint = waiting_.back();
    waiting_.pop_back();
    return true;
  }
  if (queueHead_ == waiting_.size()) return false;
  joint = waiting_[queueHead_++];
  // The queue's taken front is dropped once it is half of it: the memory
  // stays within twice the joints waiting.
  if (queueHead_ >= 1024 && 2 * queueHead_ >= waiting_.size()) {
    waiting_.erase(waiting_.begin(), waiting_.begin() + static_cast<std::ptrdiff_t>(queueHead_));
    queueHead_ = 0;
  }
  return true;
}

void FlipOutShortener::countNewEdges() {
  const int edges = triangulation_.numEdges();
  if (static_cast<int>(onPath_.size()) < edges) {
    reserveRoom(onPath_, edges);
    onPath_.resize(edges, 0);
  }
}

bool FlipOutShortener::flipOutJoint(int s, bool onLeft) {
  IntrinsicTriangulation& tri = triangulation_;
  // Measuring the joint prepared its vertex, which may have copied faces in.
  countNewEdges();
  const int n = segments_[s].next;
  const int in = segments_[s].halfedge, out = segments_[n].halfedge;
  const int back = tri.twin(in);
  // The wedge runs counterclockwise from `from` to `to` around the joint.
  const int from = onLeft ? out : back, to = onLeft ? back : out;
  // Flip the wedge's inner edges while one can be: its far end's angle on
  // the wedge's side below pi (and it is no path edge; the angle at the
  // joint is, the wedge's being below pi). A flip changes the far-end angles
  // of the two spokes beside it only, so the scan steps back one spoke after
  // a flip (a stack, as in a convex hull) and is done when it reaches the
  // wedge's end.
  int before = from;  // the spoke counterclockwise before w
  for (int w = tri.ccw(from); w != to && !failed_;) {
    if (onPath_[tri.edge(w)] == 0 && tri.cornersBelowPi(tri.next(w), tri.twin(w), kAngleSlack) &&
        tri.flip(w, true)) {
      countNewEdges();  // the flip's preparing copied faces in
      w = before;  // w left the fan: back to the spoke before it
      if (w == from) {
        w = tri.ccw(from);
      } else {
        before = tri.next(tri.twin(before));  // clockwise around the joint
      }
      continue;
    }
    before = w;
    w = tri.ccw(w);
  }
  if (failed_) return false;
  // The wedge's outer edges, in the path's direction (a to c).
  wedge_.clear();
  for (int w = from; w != to; w = tri.ccw(w)) wedge_.push_back(w);
  replacement_.clear();
  if (onLeft) {
    for (auto it = wedge_.rbegin(); it != wedge_.rend(); ++it) {
      replacement_.push_back(tri.twin(tri.next(*it)));
    }
  } else {
    for (int w : wedge_) replacement_.push_back(tri.next(w));
  }
  const double lengthBefore = tri.length(in) + tri.length(out);
  double lengthAfter = 0;
  for (int h : replacement_) lengthAfter += tri.length(h);
  // Shorter in exact arithmetic (the paper's Section 4.2); kept only when
  // shorter in floating point too, so that the flip-outs end.
  if (!(lengthAfter < lengthBefore * (1 - 1e-15))) return false;
  // Splice: segments s and n give way to the replacement.
  const int prev = segments_[s].prev, next = segments_[n].next;
  segments_[s].alive = segments_[n].alive = false;
  --onPath_[tri.edge(in)];
  --onPath_[tri.edge(out)];
  int last = prev;
  reserveRoom(segments_, segments_.size() + replacement_.size());
  for (int h : replacement_) {
    const int id = static_cast<int>(segments_.size());
    segments_.push_back({h, last, TriangleMesh::kNone, true});
    ++onPath_[tri.edge(h)];
    if (last == TriangleMesh::kNone) {
      first_ = id;
    } else {
      segments_[last].next = id;
    }
    last = id;
  }
  segments_[last].next = next;
  if (next != TriangleMesh::kNone) segments_[next].prev = last;
  // The joints that changed: at a, inside the replacement, at c.
  push(prev);
  for (int id = prev == TriangleMesh::kNone ? first_ : segments_[prev].next; id != next;
       id = segments_[id].next) {
    push(id);
  }
  return true;
}

FlipOutReport FlipOutShortener::shorten(std::vector<SurfacePoint>& path, long maxFlipOuts,
                                        JointOrder order,
                                        const std::function<bool()>& keepGoing) {
  FlipOutReport report;
  const int count = static_cast<int>(path.size());
  int firstVertex = 0, lastVertex = count - 1;
  while (firstVertex < count && path[firstVertex].kind != SurfacePoint::Kind::Vertex) ++firstVertex;
  while (lastVertex >= 0 && path[lastVertex].kind != SurfacePoint::Kind::Vertex) --lastVertex;
  if (lastVertex - firstVertex < 2) return report;  // no joint to flip out
  IntrinsicTriangulation& tri = triangulation_;
  tri.clear();
  failed_ = false;
  segments_.clear();
  waiting_.clear();
  queueHead_ = 0;
  order_ = order;
  // The segments as halfedges: a mesh edge's found before any flip (the
  // lookup reads the mesh's fans); a link across an edge point (c, point on
  // edge x-y, d, with c and d opposite x-y) is the edge c-d that flipping
  // x-y makes, flipped once every mesh edge is found.
  across_.clear();
  int previous = tri.addVertex(path[firstVertex].id);
  if (!tri.prepare(previous)) return report;
  for (int i = firstVertex + 1; i <= lastVertex; ++i) {
    int h = TriangleMesh::kNone;
    const int id = static_cast<int>(segments_.size());
    if (path[i].kind == SurfacePoint::Kind::Edge && i + 1 <= lastVertex &&
        path[i + 1].kind == SurfacePoint::Kind::Vertex) {
      const auto& xy = mesh_.edgeVertices(path[i].id);
      const int x = tri.addVertex(xy[0]), y = tri.addVertex(xy[1]);
      const int d = tri.addVertex(path[i + 1].id);
      if (!tri.prepare(x) || !tri.prepare(y) || !tri.prepare(d)) return report;
      const int xToY = tri.halfedgeBetween(x, y);
      if (xToY == TriangleMesh::kNone) return report;
      across_.push_back({id, previous, d, xToY});
      previous = d;
      ++i;
    } else if (path[i].kind == SurfacePoint::Kind::Vertex) {
      const int v = tri.addVertex(path[i].id);
      if (!tri.prepare(v)) return report;
      h = tri.halfedgeBetween(previous, v);
      if (h == TriangleMesh::kNone) return report;
      previous = v;
    } else {
      return report;  // neither a mesh edge nor a link across one
    }
    segments_.push_back({h, id - 1, id + 1, true});
  }
  for (const Across& link : across_) {
    // x-y's faces must still be the two the link crosses (an earlier link's
    // flip may have taken one), with c and d opposite x-y.
    const int h = link.xy, t = tri.twin(h);
    if (!tri.original(h) || !tri.hasFace(h) || !tri.hasFace(t)) return report;
    const int apexH = tri.tail(tri.prev(h)), apexT = tri.tail(tri.prev(t));
    if (!((apexH == link.c && apexT == link.d) || (apexH == link.d && apexT == link.c))) {
      return report;
    }
    if (!tri.flip(h)) return report;
    segments_[link.segment].halfedge = tri.tail(h) == link.c ? h : tri.twin(h);
    if (tri.head(segments_[link.segment].halfedge) != link.d) return report;
  }
  // A mesh edge of the path that a link's flip took away: not a path of
  // this triangulation (the links' segments are flipped edges).
  if (!across_.empty()) {
    std::size_t next = 0;
    for (std::size_t id = 0; id < segments_.size(); ++id) {
      if (next < across_.size() && across_[next].segment == static_cast<int>(id)) {
        ++next;
      } else if (!tri.original(segments_[id].halfedge)) {
        return report;
      }
    }
  }
  segments_.back().next = TriangleMesh::kNone;
  first_ = 0;
  onPath_.assign(tri.numEdges(), 0);
  for (const Segment& segment : segments_) ++onPath_[tri.edge(segment.halfedge)];
  for (std::size_t i = 0; i + 1 < segments_.size(); ++i) push(static_cast<int>(i));
  Joint joint;
  bool cancelled = false;
  while (!failed_ && !cancelled && report.flipOuts < maxFlipOuts && popJoint(joint)) {
    const int s = joint.segment;
    if (!segments_[s].alive || segments_[s].next != joint.next) continue;  // replaced since
    if (joint.version != tri.fanVersion(tri.head(segments_[s].halfedge))) {
      push(s);  // its fan changed since it was measured: measure it again
      continue;
    }
    if (flipOutJoint(s, joint.onLeft) && ++report.flipOuts % kCheckEvery == 0 && keepGoing) {
      cancelled = !keepGoing();
    }
  }
  report.flips = tri.flips();
  report.faces = tri.numFaces();
  if (failed_ || cancelled) return report;  // the path stays as it was
  // Trace the chain over the mesh.
  result_.assign(path.begin(), path.begin() + firstVertex + 1);
  for (int s = first_; s != TriangleMesh::kNone; s = segments_[s].next) {
    const int h = segments_[s].halfedge;
    if (!tri.trace(h, crossings_)) return report;
    result_.insert(result_.end(), crossings_.begin(), crossings_.end());
    result_.push_back(SurfacePoint::atVertex(tri.meshVertex(tri.head(h))));
  }
  result_.insert(result_.end(), path.begin() + lastVertex + 1, path.end());
  // The flips shorten the path in intrinsic lengths; traced over the mesh it
  // is checked again: on slivers and near-degenerate faces a flip's new
  // length and the signposts lose digits (the layout of a needle triangle,
  // a corner between a tiny and two long edges), and the traced polyline
  // can come out longer than the start.
  if (!(PathRelaxer::length(mesh_, result_) <= PathRelaxer::length(mesh_, path))) return report;
  path.swap(result_);
  report.shortened = true;
  return report;
}

}  // namespace geodesic
