#include "intrinsic_triangulation.h"

#include <algorithm>
#include <cmath>

namespace geodesic {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Signpost angles of a vertex's separate fans are kept this far apart, so
// that a direction names one fan (a fan's angles stay far below it).
constexpr double kFanGap = 1000;
// A trace crossing a mesh edge this close to an end (relative to the edge)
// meets that vertex.
constexpr double kSnap = 1e-10;
// A trace arrives when it passes its end vertex within this (relative to the
// edge's length): the signposts of an edge made by a long chain of flips
// carry the rounding of every flip before it.
constexpr double kArrival = 1e-6;

// Interior angle opposite side a of a triangle with sides a, b, c (the
// half-angle formula: no cancellation near 0 or pi).
double angleOpposite(double a, double b, double c) {
  const double p = std::max(0.0, (a - b + c) * (a + b - c));
  const double q = std::max(0.0, (a + b + c) * (-a + b + c));
  return 2 * std::atan2(std::sqrt(p), std::sqrt(q));
}

double cross2(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

}  // namespace

void IntrinsicTriangulation::clear() {
  if (vertexStamp_.empty()) {
    vertexStamp_.assign(mesh_.numVertices(), 0);
    vertexLocal_.assign(mesh_.numVertices(), TriangleMesh::kNone);
    faceStamp_.assign(mesh_.numFaces(), 0);
    faceLocal_.assign(mesh_.numFaces(), TriangleMesh::kNone);
  }
  if (++generation_ == 0) {  // wrapped: clear the stamps once every 2^32 paths
    std::fill(vertexStamp_.begin(), vertexStamp_.end(), 0);
    std::fill(faceStamp_.begin(), faceStamp_.end(), 0);
    generation_ = 1;
  }
  failed_ = false;
  flips_ = 0;
  meshVertexOf_.clear();
  prepared_.clear();
  interior_.clear();
  cone_.clear();
  outBegin_.clear();
  outCount_.clear();
  outPool_.clear();
  meshFace_.clear();
  faceHalfedge_.clear();
  for (auto* v : {&tail_, &next_, &twin_, &face_, &originalNext_, &originalTail_, &originalEdge_}) {
    v->clear();
  }
  for (auto* v : {&length_, &signpost_, &corner_, &originalLength_, &originalSignpost_}) v->clear();
  flipped_.clear();
}

std::size_t IntrinsicTriangulation::memoryBytes() const {
  std::size_t ints = vertexLocal_.capacity() + faceLocal_.capacity() + meshVertexOf_.capacity() +
                     outBegin_.capacity() + outCount_.capacity() + outPool_.capacity() +
                     meshFace_.capacity() + faceHalfedge_.capacity();
  for (auto* v : {&tail_, &next_, &twin_, &face_, &originalNext_, &originalTail_, &originalEdge_}) {
    ints += v->capacity();
  }
  std::size_t doubles = cone_.capacity();
  const std::vector<double>* arrays[] = {&length_, &signpost_, &corner_, &originalLength_,
                                         &originalSignpost_};
  for (const std::vector<double>* v : arrays) {
    doubles += v->capacity();
  }
  return (vertexStamp_.capacity() + faceStamp_.capacity()) * sizeof(std::uint32_t) +
         ints * sizeof(int) + doubles * sizeof(double) + prepared_.capacity() +
         interior_.capacity() + flipped_.capacity();
}

int IntrinsicTriangulation::addVertex(int meshVertex) {
  if (vertexStamp_[meshVertex] == generation_) return vertexLocal_[meshVertex];
  vertexStamp_[meshVertex] = generation_;
  const int v = static_cast<int>(meshVertexOf_.size());
  vertexLocal_[meshVertex] = v;
  meshVertexOf_.push_back(meshVertex);
  prepared_.push_back(0);
  interior_.push_back(0);
  cone_.push_back(0);
  outBegin_.push_back(0);
  outCount_.push_back(0);
  return v;
}

int IntrinsicTriangulation::newHalfedge() {
  const int h = static_cast<int>(tail_.size());
  tail_.push_back(TriangleMesh::kNone);
  next_.push_back(TriangleMesh::kNone);
  twin_.push_back(TriangleMesh::kNone);
  face_.push_back(-1);
  length_.push_back(0);
  signpost_.push_back(0);
  corner_.push_back(0);
  flipped_.push_back(0);
  originalNext_.push_back(TriangleMesh::kNone);
  originalTail_.push_back(TriangleMesh::kNone);
  originalEdge_.push_back(TriangleMesh::kNone);
  originalLength_.push_back(0);
  originalSignpost_.push_back(0);
  return h;
}

void IntrinsicTriangulation::setCorners(int h) {
  const int n = next_[h], p = next_[n];
  corner_[h] = corner_[n] = corner_[p] = -1;
}

}
namespace geodesic { long g_cornerCalls = 0; }
namespace geodesic {
double IntrinsicTriangulation::computeCorner(int h) const {
  ++g_cornerCalls;
  const int n = next_[h], p = next_[n];
  return corner_[h] = angleOpposite(length_[n], length_[h], length_[p]);
}

double IntrinsicTriangulation::originalCorner(int h) const {
  const int n = originalNext_[h], p = originalNext_[n];
  return angleOpposite(originalLength_[n], originalLength_[h], originalLength_[p]);
}

bool IntrinsicTriangulation::orientationFor(int f, bool& found) const {
  const auto& fv = mesh_.faceVertices(f);
  for (int k = 0; k < 3; ++k) {
    const int g = mesh_.faceAcross(f, k);
    if (g == TriangleMesh::kNone || faceStamp_[g] != generation_) continue;
    // The copied halfedge of g on this edge runs u -> w; f must run w -> u.
    const int e = mesh_.faceEdge(f, k);
    const int lg = faceLocal_[g];
    for (int j = 0; j < 3; ++j) {
      if (mesh_.faceEdge(g, j) != e) continue;
      const int hr = faceHalfedge_[3 * lg + j];
      found = true;
      // As given, f runs fv[k] -> fv[k + 1].
      return meshVertexOf_[tail_[hr]] == fv[k];
    }
  }
  found = false;
  return false;
}

bool IntrinsicTriangulation::addFace(int f, bool reversed) {
  const auto& fv = mesh_.faceVertices(f);
  const int lf = static_cast<int>(meshFace_.size());
  faceStamp_[f] = generation_;
  faceLocal_[f] = lf;
  meshFace_.push_back(f);
  faceHalfedge_.insert(faceHalfedge_.end(), 3, TriangleMesh::kNone);
  const int order[3] = {fv[0], reversed ? fv[2] : fv[1], reversed ? fv[1] : fv[2]};
  int local[3];
  for (int k = 0; k < 3; ++k) local[k] = addVertex(order[k]);
  int ids[3];
  for (int k = 0; k < 3; ++k) {
    const int u = local[k], w = local[(k + 1) % 3];
    const int mk = reversed ? 2 - k : k;  // the mesh edge joining corners k, k + 1
    const int e = mesh_.faceEdge(f, mk);
    const int g = mesh_.faceAcross(f, mk);
    int h = TriangleMesh::kNone;
    if (g != TriangleMesh::kNone && faceStamp_[g] == generation_) {
      const int lg = faceLocal_[g];
      for (int j = 0; j < 3; ++j) {
        if (mesh_.faceEdge(g, j) != e) continue;
        const int hr = faceHalfedge_[3 * lg + j];
        // It runs w -> u, and its twin, a ghost until now, becomes ours.
        if (tail_[hr] != w || face_[twin_[hr]] >= 0) {
          failed_ = true;
          return false;
        }
        h = twin_[hr];
      }
    }
    if (h == TriangleMesh::kNone) {
      h = newHalfedge();
      const int ghost = newHalfedge();
      twin_[h] = ghost;
      twin_[ghost] = h;
      tail_[ghost] = w;
      const double l = distance(mesh_.position(order[k]), mesh_.position(order[(k + 1) % 3]));
      length_[ghost] = originalLength_[ghost] = l;
      originalTail_[ghost] = w;
      originalEdge_[ghost] = e;
    }
    tail_[h] = u;
    face_[h] = lf;
    length_[h] = originalLength_[h] = length_[twin_[h]];
    originalTail_[h] = u;
    originalEdge_[h] = e;
    faceHalfedge_[3 * lf + mk] = h;
    ids[k] = h;
  }
  for (int k = 0; k < 3; ++k) next_[ids[k]] = originalNext_[ids[k]] = ids[(k + 1) % 3];
  setCorners(ids[0]);
  return true;
}

bool IntrinsicTriangulation::prepare(int v) {
  if (failed_) return false;
  if (prepared_[v]) return true;
  const int mv = meshVertexOf_[v];
  const int begin = mesh_.incidentBegin(mv), end = mesh_.incidentEnd(mv);
  // Each face next to one copied already where there is one (the fan's
  // order), so that the orientation follows the copied faces.
  for (bool left = true; left;) {
    left = false;
    bool added = false;
    int loose = TriangleMesh::kNone;
    for (int i = begin; i < end; ++i) {
      const int f = mesh_.incidentFace(i);
      if (faceStamp_[f] == generation_) continue;
      bool found;
      const bool reversed = orientationFor(f, found);
      if (!found) {
        left = true;
        if (loose == TriangleMesh::kNone) loose = f;
        continue;
      }
      if (!addFace(f, reversed)) return false;
      added = true;
    }
    if (left && !added && !addFace(loose, false)) return false;  // a fan of its own
  }
  // The signposts, counterclockwise around each fan: from a halfedge whose
  // clockwise neighbour has no face (an open fan), then around the closed
  // ones. No flip has touched v's faces yet (flips prepare their corners).
  const int first = static_cast<int>(outPool_.size());
  int fans = 0, halfedges = 0;
  bool closed = false;
  double offset = 0, total = 0;
  auto leaving = [&](int i) {  // the halfedge of incident face i leaving v
    const int lf = faceLocal_[mesh_.incidentFace(i)];
    for (int j = 0; j < 3; ++j) {
      const int h = faceHalfedge_[3 * lf + j];
      if (tail_[h] == v) return h;
    }
    return static_cast<int>(TriangleMesh::kNone);
  };
  auto walked = [&](int h) {
    for (int i = first; i < static_cast<int>(outPool_.size()); ++i) {
      if (outPool_[i] == h) return true;
    }
    return false;
  };
  auto walk = [&](int start) {
    double angle = offset;
    for (int h = start;;) {
      signpost_[h] = originalSignpost_[h] = angle;
      outPool_.push_back(h);
      ++halfedges;
      angle += cornerAngle(h);
      const int n = ccw(h);
      if (face_[n] < 0) {  // the fan ends on a ghost leaving v
        signpost_[n] = originalSignpost_[n] = angle;
        closed = false;
        break;
      }
      if (n == start || walked(n)) {
        closed = n == start;
        break;
      }
      h = n;
    }
    ++fans;
    total = angle - offset;
    offset = angle + kFanGap;
  };
  for (int pass = 0; pass < 2; ++pass) {
    for (int i = begin; i < end; ++i) {
      const int h = leaving(i);
      if (h == TriangleMesh::kNone || walked(h)) continue;
      if (pass == 1 || face_[twin_[h]] < 0) walk(h);
    }
  }
  outBegin_[v] = first;
  outCount_[v] = static_cast<int>(outPool_.size()) - first;
  if (fans == 1 && closed && halfedges == end - begin) {
    interior_[v] = 1;
    cone_[v] = total;
  }
  prepared_[v] = 1;
  return true;
}

int IntrinsicTriangulation::halfedgeBetween(int u, int w) const {
  for (int i = outBegin_[u]; i < outBegin_[u] + outCount_[u]; ++i) {
    const int h = outPool_[i];
    if (head(h) == w) return h;
    const int back = prev(h);  // arrives at u
    if (tail_[back] == w) return twin_[back];
  }
  return TriangleMesh::kNone;
}

bool IntrinsicTriangulation::flip(int h) {
  const int t = twin_[h];
  if (face_[h] < 0 || face_[t] < 0) return false;
  const int hn = next_[h], hp = next_[hn], tn = next_[t], tp = next_[tn];
  const int b = tail_[h], x = tail_[t], y = tail_[hp], z = tail_[tp];
  if (y == z) return false;
  // Faces b x y (h = b->x) and x b z (t = x->b); convex at b and at x.
  if (!(cornerAngle(h) + cornerAngle(tn) < kPi) || !(cornerAngle(hn) + cornerAngle(t) < kPi)) {
    return false;
  }
  // The four corners' fans change: their signposts must be set first.
  if (!prepare(b) || !prepare(x) || !prepare(y) || !prepare(z)) return false;
  // The new edge y-z, from the quadrilateral laid out on b -> x: y above
  // the line, z below, each from its triangle's three lengths.
  const double bx = length_[h], by = length_[hp], xy = length_[hn], bz = length_[tn],
               xz = length_[tp];
  const double yAlong = (by * by - xy * xy + bx * bx) / (2 * bx);
  const double zAlong = (bz * bz - xz * xz + bx * bx) / (2 * bx);
  const double yHeight = std::sqrt(std::max(0.0, by * by - yAlong * yAlong));
  const double zHeight = std::sqrt(std::max(0.0, bz * bz - zAlong * zAlong));
  const double dx = yAlong - zAlong, dy = yHeight + zHeight;
  const double yz = std::sqrt(dx * dx + dy * dy);
  if (!(yz > 0)) return false;
  const int faceA = face_[h], faceB = face_[t];
  // Now faces z y b (h = z->y, hp, tn) and y z x (t = y->z, tp, hn).
  next_[h] = hp;
  next_[hp] = tn;
  next_[tn] = h;
  next_[t] = tp;
  next_[tp] = hn;
  next_[hn] = t;
  tail_[h] = z;
  tail_[t] = y;
  face_[tn] = faceA;
  face_[hn] = faceB;
  length_[h] = length_[t] = yz;
  setCorners(h);
  setCorners(t);
  flipped_[edge(h)] = 1;
  ++flips_;
  // Counterclockwise around a vertex, twin(prev(g)) follows g by g's corner.
  auto wrap = [&](int v, double angle) {
    return cone_[v] > 0 && angle >= cone_[v] ? angle - cone_[v] : angle;
  };
  signpost_[h] = wrap(z, signpost_[tp] + cornerAngle(tp));
  signpost_[t] = wrap(y, signpost_[hp] + cornerAngle(hp));
  return true;
}

bool IntrinsicTriangulation::originalSector(int v, double angle, int& h, double& within) const {
  if (cone_[v] > 0) {
    angle = std::fmod(angle, cone_[v]);
    if (angle < 0) angle += cone_[v];
  }
  const int begin = outBegin_[v], end = begin + outCount_[v];
  for (int i = begin; i < end; ++i) {
    const int g = outPool_[i];
    const double start = originalSignpost_[g];
    if (angle >= start && angle < start + originalCorner(g)) {
      h = g;
      within = angle - start;
      return true;
    }
  }
  if (cone_[v] > 0 && end > begin) {  // rounding past the end of a closed fan
    h = outPool_[end - 1];
    within = std::min(originalCorner(h), std::max(0.0, angle - originalSignpost_[h]));
    return true;
  }
  return false;
}

bool IntrinsicTriangulation::trace(int h, std::vector<SurfacePoint>& crossings) const {
  crossings.clear();
  if (original(h)) return true;
  const int p = tail_[h], q = head(h);
  const double length = length_[h];
  int g;
  double within;
  if (!originalSector(p, signpost_[h], g, within)) return false;
  // g's face (p, u, w), laid out with p at the origin and u on the x axis.
  const int g1 = originalNext_[g], g2 = originalNext_[g1];
  const double corner = originalCorner(g);
  constexpr double kAlong = 1e-12;
  if (within <= kAlong) return originalTail_[g1] == q;  // along a mesh edge: to its end only
  if (corner - within <= kAlong) return originalTail_[g2] == q;
  const double cx = std::cos(within), cy = std::sin(within);
  Point2 pu{originalLength_[g], 0};
  Point2 pw{originalLength_[g2] * std::cos(corner), originalLength_[g2] * std::sin(corner)};
  int e = g1;  // crossed from its tail (right of the ray) to its head (left)
  for (std::size_t guard = 0; guard <= tail_.size(); ++guard) {
    const double ex = pw.x - pu.x, ey = pw.y - pu.y;
    const double denom = cross2(cx, cy, ex, ey);
    if (!(std::fabs(denom) > 0)) return false;
    const double s = -cross2(cx, cy, pu.x, pu.y) / denom;
    const double at = (pu.x + s * ex) * cx + (pu.y + s * ey) * cy;
    if (!(s > kSnap && s < 1 - kSnap)) return false;    // through a mesh vertex
    if (at > length * (1 + kArrival)) return false;     // went past q
    const int meshEdge = originalEdge_[e];
    const int tailMesh = meshVertexOf_[originalTail_[e]];
    crossings.push_back(
        SurfacePoint::onEdge(meshEdge, mesh_.edgeVertices(meshEdge)[0] == tailMesh ? s : 1 - s));
    const int te = twin_[e];
    if (originalNext_[te] == TriangleMesh::kNone) return false;  // a ghost: out of the faces
    const int te1 = originalNext_[te], te2 = originalNext_[te1];
    const int r = originalTail_[te2];
    // r lies right of u -> w (in the face ahead).
    const double lur = originalLength_[te1], lwr = originalLength_[te2];
    const double len = std::sqrt(ex * ex + ey * ey);
    const double along = (lur * lur - lwr * lwr + len * len) / (2 * len);
    const double height = std::sqrt(std::max(0.0, lur * lur - along * along));
    const double ux = ex / len, uy = ey / len;
    const Point2 pr{pu.x + along * ux + height * uy, pu.y + along * uy - height * ux};
    const double side = cross2(cx, cy, pr.x, pr.y);
    if (r == q) {
      const double reach = pr.x * cx + pr.y * cy;
      if (std::fabs(side) <= kArrival * length && std::fabs(reach - length) <= kArrival * length) {
        return true;
      }
    }
    if (std::fabs(side) <= 1e-14 * length) return false;  // through a mesh vertex
    if (side > 0) {
      e = te1;  // u -> r
      pw = pr;
    } else {
      e = te2;  // r -> w
      pu = pr;
    }
  }
  return false;
}

}  // namespace geodesic
