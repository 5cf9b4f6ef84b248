#include "sleeve_straightener.h"

#include <algorithm>
#include <cmath>

namespace geodesic {
namespace {

constexpr int kStart = -2;  // instance ids of the run's end points
constexpr int kEnd = -3;
// Portal crossings this close to an end (relative to the portal) are at that vertex.
constexpr double kSnap = 1e-12;

// Not std::hypot, whose care for overflow costs more than the rest of a portal.
double planarDistance(double dx, double dy) { return std::sqrt(dx * dx + dy * dy); }

// Face of edge e (other than `exclude`) whose closure holds p, or kNone.
int faceOfEdgeHolding(const TriangleMesh& mesh, int e, const SurfacePoint& p, int exclude) {
  int found = TriangleMesh::kNone;
  for (int f : mesh.edgeFaces(e)) {
    if (f == TriangleMesh::kNone || !faceContains(mesh, f, p)) continue;
    if (f != exclude) return f;
    found = f;
  }
  return found;
}

int otherFace(const TriangleMesh& mesh, int e, int f) {
  const auto& ef = mesh.edgeFaces(e);
  return ef[0] == f ? ef[1] : (ef[1] == f ? ef[0] : TriangleMesh::kNone);
}

}  // namespace

bool SleeveStraightener::continues(const std::vector<int>& edges, const int* records,
                                   int i) const {
  const int r0 = records[i - 1], r1 = records[i];
  if (r0 < 0 || r1 < 0) return false;
  const Portal& p0 = records_[r0];
  const Portal& p1 = records_[r1];
  return p0.frame == p1.frame && p1.index == p0.index + 1 && p0.edge == edges[i - 1] &&
         p1.edge == edges[i];
}

bool SleeveStraightener::unfold(const SurfacePoint& s, const std::vector<int>& edges,
                                const SurfacePoint& t, const int* records) {
  const int k = static_cast<int>(edges.size());
  // continues_[i]: portal i is placed from its record, by the rigid motion that
  // takes the record of the last portal placed from the mesh (the stretch's
  // first) to that portal. Such a portal's strip triangles are the ones its
  // record was made from: the face between two consecutive edges is the one
  // face they share.
  continues_.assign(k, 0);
  if (records) {
    for (int i = 1; i < k; ++i) continues_[i] = continues(edges, records, i);
  }
  // The faces between crossed edges, where a portal placed from the mesh needs
  // the face ahead, and at both ends.
  faces_.assign(k + 1, TriangleMesh::kNone);
  for (int i = 1; i < k; ++i) {
    if (continues_[i] && continues_[i - 1] && i != 1 && i != k - 1) continue;
    faces_[i] = faceOfEdgeHolding(mesh_, edges[i - 1], SurfacePoint::onEdge(edges[i], 0.5),
                                  TriangleMesh::kNone);
    if (faces_[i] == TriangleMesh::kNone) return false;
  }
  faces_[k] = faceOfEdgeHolding(mesh_, edges[k - 1], t, k > 1 ? faces_[k - 1] : TriangleMesh::kNone);
  if (faces_[k] == TriangleMesh::kNone) return false;
  faces_[0] = otherFace(mesh_, edges[0], faces_[1]);
  if (faces_[0] == TriangleMesh::kNone || !faceContains(mesh_, faces_[0], s)) return false;
  for (int i = 1; i <= k; ++i) {
    if (i < k && continues_[i]) continue;  // checked when its record was made
    if (faces_[i] == faces_[i - 1] || mesh_.isCutEdge(edges[i - 1])) return false;
  }

  // Lay F_0 flat: corner 0 at the origin, corner 1 on the x axis.
  int vid[3], inst[3];
  Point2 pos[3];
  const auto& f0 = mesh_.faceVertices(faces_[0]);
  const Vec3 a = mesh_.position(f0[0]), b = mesh_.position(f0[1]), c = mesh_.position(f0[2]);
  const double ab = distance(a, b);
  const double cx = dot(c - a, b - a) / ab;
  pos[0] = {0, 0};
  pos[1] = {ab, 0};
  pos[2] = {cx, norm(cross(c - a, b - a)) / ab};  // no cancellation on needles
  for (int j = 0; j < 3; ++j) {
    vid[j] = f0[j];
    inst[j] = j;
  }
  {
    const auto bs = barycentricIn(mesh_, s, faces_[0]);
    start_ = {bs[0] * pos[0].x + bs[1] * pos[1].x + bs[2] * pos[2].x,
              bs[0] * pos[0].y + bs[1] * pos[1].y + bs[2] * pos[2].y};
  }
  ++frames_;
  // The rigid motion of the current stretch: x -> q0 + M (x - p0).
  Point2 p0{0, 0}, q0{0, 0};
  double m00 = 1, m01 = 0, m10 = 0, m11 = 1;
  bool mirrored = false;
  int first = 0;  // the stretch's first portal
  auto move = [&](Point2 x) {
    const double dx = x.x - p0.x, dy = x.y - p0.y;
    return Point2{q0.x + m00 * dx + m01 * dy, q0.y + m10 * dx + m11 * dy};
  };
  for (int i = 0; i < k; ++i) {
    Portal& portal = portals_[i];
    if (continues_[i]) {
      const Portal& old = records_[records[i]];
      const Portal& start = records_[records[first]];
      if (i == first + 1) {
        // Which way the stretch's first portal lies in its record's plane and in
        // this one: the same vertex on the traveller's left, or mirrored (an
        // unfolding that began on a face of the other orientation).
        const Portal& now = portals_[first];
        Point2 o0, o1;
        if (start.leftVertex == now.leftVertex && start.rightVertex == now.rightVertex) {
          mirrored = false;
          o0 = start.left;
          o1 = start.right;
        } else if (start.leftVertex == now.rightVertex && start.rightVertex == now.leftVertex) {
          mirrored = true;
          o0 = start.right;
          o1 = start.left;
        } else {
          return unfold(s, edges, t, nullptr);
        }
        const double ox = o1.x - o0.x, oy = o1.y - o0.y;
        const double nx = now.right.x - now.left.x, ny = now.right.y - now.left.y;
        const double oo = ox * ox + oy * oy;
        if (!(oo > 0)) return unfold(s, edges, t, nullptr);
        if (!mirrored) {  // the rotation taking o to n
          const double cs = (ox * nx + oy * ny) / oo, sn = (ox * ny - oy * nx) / oo;
          m00 = cs, m01 = -sn, m10 = sn, m11 = cs;
        } else {  // the reflection taking o to n
          const double ra = (ox * nx - oy * ny) / oo, rb = (oy * nx + ox * ny) / oo;
          m00 = ra, m01 = rb, m10 = rb, m11 = -ra;
        }
        p0 = o0;
        q0 = now.left;
      }
      // Instances: one made in the stretch is renumbered by its portal; one from
      // before is an end of the stretch's first portal.
      auto instance = [&](int vertex, int old) {
        if (old >= 3 + start.index) return old - start.index + first;
        const Portal& now = portals_[first];
        return vertex == now.leftVertex ? now.leftInstance
                                        : (vertex == now.rightVertex ? now.rightInstance : -1);
      };
      const Point2 l = move(old.left), r = move(old.right);
      if (!mirrored) {
        portal = {l, r, old.leftVertex, old.rightVertex, instance(old.leftVertex, old.leftInstance),
                  instance(old.rightVertex, old.rightInstance), old.leftIsFirst, move(old.ahead),
                  old.aheadVertex, edges[i], frames_, i};
      } else {
        portal = {r, l, old.rightVertex, old.leftVertex, instance(old.rightVertex, old.rightInstance),
                  instance(old.leftVertex, old.leftInstance), !old.leftIsFirst, move(old.ahead),
                  old.aheadVertex, edges[i], frames_, i};
      }
      if (portal.leftInstance < 0 || portal.rightInstance < 0) return unfold(s, edges, t, nullptr);
      if (i + 1 == k || !continues_[i + 1]) {  // the triangle ahead, for what follows
        vid[0] = portal.leftVertex, vid[1] = portal.rightVertex, vid[2] = portal.aheadVertex;
        inst[0] = portal.leftInstance, inst[1] = portal.rightInstance, inst[2] = 3 + i;
        pos[0] = portal.left, pos[1] = portal.right, pos[2] = portal.ahead;
      }
      continue;
    }
    first = i;
    const auto& ev = mesh_.edgeVertices(edges[i]);
    int ju = -1, jv = -1;
    for (int j = 0; j < 3; ++j) {
      if (vid[j] == ev[0]) ju = j;
      if (vid[j] == ev[1]) jv = j;
    }
    if (ju < 0 || jv < 0) return false;
    const int jw = 3 - ju - jv;  // corner behind the portal
    // (faces_[i + 1] is known: only a face between two portals placed from
    // records is skipped above.)
    int ahead = -1;
    for (int v : mesh_.faceVertices(faces_[i + 1])) {
      if (v != ev[0] && v != ev[1]) ahead = v;
    }
    if (ahead < 0) return false;
    // Place the corner ahead on the far side of the portal, from 3D lengths:
    // W = U + a (V - U) + b n with n the unit normal to the portal, so in the
    // plane pw = pu + a w + side b' perp(w), w = pv - pu, where a and b' are
    // the 3D dot and cross products over |V - U|^2. One square root (the
    // cross product's norm) and one division per portal: the placements form
    // a chain, and its latency is the unfolding's cost.
    const Point2 pu = pos[ju], pv = pos[jv];
    const Vec3 U = mesh_.position(ev[0]), V = mesh_.position(ev[1]), W = mesh_.position(ahead);
    const Vec3 uv = V - U, uw = W - U;
    const double inv = 1.0 / dot(uv, uv);
    const double along = dot(uw, uv) * inv;
    // From the cross product: sqrt(|W - U|^2 - along^2) cancels on needle triangles and
    // loses half the digits of the height.
    const double across = norm(cross(uw, uv)) * inv;
    const double wx = pv.x - pu.x, wy = pv.y - pu.y;
    // Side of the corner behind, relative to the directed line u -> v; (wy, -wx)
    // points to the right. Go to the side opposite the corner behind.
    const double behind = wx * (pos[jw].y - pu.y) - wy * (pos[jw].x - pu.x);
    const double side = behind >= 0 ? across : -across;
    const Point2 pw = {pu.x + along * wx + side * wy, pu.y + along * wy - side * wx};
    // Crossing u -> v from its right (the corner behind) to its left (the corner
    // ahead), u is on the traveller's left. Chosen by index, not by a branch on
    // the coordinates: the strip turns left or right as the mesh has it.
    const bool uLeft = behind < 0 && across > 0;
    const int jl = uLeft ? ju : jv, jr = uLeft ? jv : ju;
    portal = {pos[jl], pos[jr], vid[jl], vid[jr], inst[jl], inst[jr], uLeft, pw, ahead,
              edges[i], frames_, i};
    vid[jw] = ahead;
    inst[jw] = 3 + i;
    pos[jw] = pw;
  }
  const auto bt = barycentricIn(mesh_, t, faces_[k]);
  const auto& fk = mesh_.faceVertices(faces_[k]);
  end_ = {0, 0};
  for (int corner = 0; corner < 3; ++corner) {
    for (int j = 0; j < 3; ++j) {
      if (vid[j] == fk[corner]) {
        end_.x += bt[corner] * pos[j].x;
        end_.y += bt[corner] * pos[j].y;
      }
    }
  }
  return true;
}

void SleeveStraightener::keepRecords(const std::vector<int>& keep) {
  // In place when the kept records are in order (each moves down, over one
  // that is dropped or already moved); otherwise through a copy that is freed
  // again. Either way the store keeps its size, so that it is not grown again
  // after each collection, and no second one is kept.
  if (std::is_sorted(keep.begin(), keep.end())) {
    for (std::size_t i = 0; i < keep.size(); ++i) records_[i] = records_[keep[i]];
  } else {
    std::vector<Portal> kept(keep.size());
    for (std::size_t i = 0; i < keep.size(); ++i) kept[i] = records_[keep[i]];
    std::copy(kept.begin(), kept.end(), records_.begin());
  }
  recordCount_ = keep.size();
}

bool SleeveStraightener::straighten(const SurfacePoint& s, const std::vector<int>& edges,
                                    const SurfacePoint& t, std::vector<SurfacePoint>& out,
                                    const int* records, std::vector<int>* outRecords) {
  out.clear();
  if (outRecords) outRecords->clear();
  const int k = static_cast<int>(edges.size());
  if (k == 0) {
    straightLength_ = distance(positionOf(mesh_, s), positionOf(mesh_, t));
    return true;
  }
  const std::size_t base = recordCount_;
  if (outRecords) {
    if (records_.size() < base + k) {  // before unfold() reads older records
      records_.resize(base + k + base / 4);  // a quarter ahead: the collection keeps the size
    }
    portals_ = records_.data() + base;
  } else {
    if (scratch_.size() < static_cast<std::size_t>(k)) scratch_.resize(k);
    portals_ = scratch_.data();
  }
  portalCount_ = k;
  if (!unfold(s, edges, t, records)) return false;
  if (outRecords) recordCount_ += k;

  // Funnel over portals 0 = (S,S), 1..k = edges, k+1 = (T,T).
  Portal ends[2];
  ends[0].left = ends[0].right = start_;
  ends[0].leftInstance = ends[0].rightInstance = kStart;
  ends[1].left = ends[1].right = end_;
  ends[1].leftInstance = ends[1].rightInstance = kEnd;
  auto portalAt = [&](int i) -> const Portal& {
    if (i == 0) return ends[0];
    if (i == k + 1) return ends[1];
    return portals_[i - 1];
  };
  auto cross = [](Point2 o, Point2 a, Point2 b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  corners_.clear();
  Corner apex{start_, kStart, 0}, left = apex, right = apex;
  corners_.push_back(apex);
  long guard = 4L * (k + 2) * (k + 2) + 16;
  for (int i = 1; i <= k + 1; ++i) {
    if (--guard < 0) return false;
    const Portal& p = portalAt(i);
    // Tighten the right side.
    if (cross(apex.p, right.p, p.right) >= 0) {
      if (right.instance == apex.instance || left.instance == apex.instance ||
          cross(apex.p, left.p, p.right) < 0) {
        right = {p.right, p.rightInstance, i};
      } else {
        apex = left;
        corners_.push_back(apex);
        left = right = apex;
        i = apex.portal;
        continue;
      }
    }
    // Tighten the left side.
    if (cross(apex.p, left.p, p.left) <= 0) {
      if (left.instance == apex.instance || right.instance == apex.instance ||
          cross(apex.p, right.p, p.left) > 0) {
        left = {p.left, p.leftInstance, i};
      } else {
        apex = right;
        corners_.push_back(apex);
        left = right = apex;
        i = apex.portal;
        continue;
      }
    }
  }
  corners_.push_back({end_, kEnd, k + 1});
  straightLength_ = 0;
  for (std::size_t c = 1; c < corners_.size(); ++c) {
    straightLength_ += planarDistance(corners_[c].p.x - corners_[c - 1].p.x,
                                  corners_[c].p.y - corners_[c - 1].p.y);
  }

  // Where the straight pieces between corners cross each portal.
  std::size_t j = 0;
  for (int i = 1; i <= k; ++i) {
    while (j + 2 < corners_.size() && corners_[j + 1].portal <= i) ++j;
    const Portal& p = portals_[i - 1];
    const Corner& c0 = corners_[j];
    const Corner& c1 = corners_[j + 1];
    int vertex = TriangleMesh::kNone;
    double sParam = 0;
    if (p.leftInstance == c0.instance || p.leftInstance == c1.instance) {
      vertex = p.leftVertex;
    } else if (p.rightInstance == c0.instance || p.rightInstance == c1.instance) {
      vertex = p.rightVertex;
    } else {
      const Point2 d{c1.p.x - c0.p.x, c1.p.y - c0.p.y};
      const Point2 w{p.right.x - p.left.x, p.right.y - p.left.y};
      const double denom = w.x * d.y - w.y * d.x;
      const double numer = (c0.p.x - p.left.x) * d.y - (c0.p.y - p.left.y) * d.x;
      sParam = std::fabs(denom) > 0 ? numer / denom : 0.5;
      // Within rounding of a portal end (as in simplify()) the crossing is that vertex: it
      // then meets the fan test instead of hiding between edge points a few ulps from it.
      if (!(sParam > kSnap)) vertex = p.leftVertex;
      else if (!(sParam < 1 - kSnap)) vertex = p.rightVertex;
    }
    SurfacePoint q;
    if (vertex != TriangleMesh::kNone) {
      q = SurfacePoint::atVertex(vertex);
      const bool sameAsPrevious = out.empty()
                                      ? (s.kind == SurfacePoint::Kind::Vertex && s.id == vertex)
                                      : (out.back().kind == SurfacePoint::Kind::Vertex &&
                                         out.back().id == vertex);
      if (sameAsPrevious) continue;
      if (i == k && t.kind == SurfacePoint::Kind::Vertex && t.id == vertex) continue;
    } else {
      q = SurfacePoint::onEdge(edges[i - 1], p.leftIsFirst ? sParam : 1 - sParam);
    }
    out.push_back(q);
    if (outRecords) {
      outRecords->push_back(vertex != TriangleMesh::kNone
                                ? TriangleMesh::kNone
                                : static_cast<int>(base) + i - 1);
    }
  }
  return true;
}

double SleeveStraightener::unfoldedLength(const SurfacePoint* interior) const {
  double total = 0;
  Point2 last = start_;
  for (int i = 0; i < portalCount_; ++i) {
    const Portal& p = portals_[i];
    const double t = p.leftIsFirst ? interior[i].edgeT() : 1 - interior[i].edgeT();
    const Point2 x{p.left.x + t * (p.right.x - p.left.x), p.left.y + t * (p.right.y - p.left.y)};
    total += planarDistance(x.x - last.x, x.y - last.y);
    last = x;
  }
  return total + planarDistance(end_.x - last.x, end_.y - last.y);
}

}  // namespace geodesic
