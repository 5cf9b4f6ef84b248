#include "intrinsic_triangulation.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "scratch_room.h"

namespace geodesic {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Signpost angles of a vertex's separate fans are kept this far apart, so
// that a direction names one fan (a fan's angles stay far below it).
constexpr double kFanGap = 1000;

// The two products of the half-angle formula for the angle A opposite side
// a of a triangle with sides a, b, c: tan(A / 2) = sqrt(p / q), and
// sin(A) = sqrt(p q) / (2 b c). No cancellation near 0 or pi.
void halfAngleTerms(double a, double b, double c, double& p, double& q) {
  p = std::max(0.0, (a - b + c) * (a + b - c));
  q = std::max(0.0, (a + b + c) * (-a + b + c));
}

// Interior angle opposite side a of a triangle with sides a, b, c.
double angleOpposite(double a, double b, double c) {
  double p, q;
  halfAngleTerms(a, b, c, p, q);
  return 2 * std::atan2(std::sqrt(p), std::sqrt(q));
}

}  // namespace

void IntrinsicTriangulation::clear() {
  if (vertexLocal_.empty()) {
    vertexLocal_.assign(mesh_.numVertices(), 0);
    faceLocal_.assign(mesh_.numFaces(), 0);
  }
  failed_ = false;
  flips_ = 0;
  meshVertexOf_.clear();
  prepared_.clear();
  interior_.clear();
  cone_.clear();
  fanVersion_.clear();
  knownSignposts_.clear();
  outBegin_.clear();
  outCount_.clear();
  outPool_.clear();
  outSignpost_.clear();
  meshFace_.clear();
  faceHalfedge_.clear();
  reversed_.clear();
  he_.clear();
  copiedAt_.clear();
  corner_.clear();
  flipped_.clear();
}

std::size_t IntrinsicTriangulation::memoryBytes() const {
  std::size_t ints = vertexLocal_.capacity() + faceLocal_.capacity() + meshVertexOf_.capacity() +
                     outBegin_.capacity() + outCount_.capacity() + outPool_.capacity() +
                     fanVersion_.capacity() + knownSignposts_.capacity() +
                     meshFace_.capacity() + faceHalfedge_.capacity() + copiedAt_.capacity();
  const std::size_t doubles = cone_.capacity() + corner_.capacity() + outSignpost_.capacity();
  return ints * sizeof(int) + doubles * sizeof(double) + he_.capacity() * sizeof(Halfedge) +
         prepared_.capacity() + interior_.capacity() + flipped_.capacity() + reversed_.capacity();
}

void IntrinsicTriangulation::growVertices() {
  const std::size_t room = grownRoom(meshVertexOf_.capacity(), meshVertexOf_.size() + 1);
  meshVertexOf_.reserve(room);
  prepared_.reserve(room);
  interior_.reserve(room);
  cone_.reserve(room);
  fanVersion_.reserve(room);
  knownSignposts_.reserve(room);
  outBegin_.reserve(room);
  outCount_.reserve(room);
}

void IntrinsicTriangulation::growHalfedges() {
  const std::size_t room = grownRoom(he_.capacity(), he_.size() + 2);
  he_.reserve(room);
  corner_.reserve(room);
  copiedAt_.reserve(room);
  flipped_.reserve(room / 2 + 1);
}

void IntrinsicTriangulation::growFaces() {
  const std::size_t room = grownRoom(meshFace_.capacity(), meshFace_.size() + 1);
  meshFace_.reserve(room);
  reversed_.reserve(room);
  faceHalfedge_.reserve(3 * room);
}

int IntrinsicTriangulation::addVertex(int meshVertex) {
  if (vertexLocal_.empty()) clear();  // the first use allocates the per-mesh ids
  if (hasVertex(meshVertex)) return vertexLocal_[meshVertex];
  if (meshVertexOf_.size() == meshVertexOf_.capacity()) growVertices();
  const int v = static_cast<int>(meshVertexOf_.size());
  vertexLocal_[meshVertex] = v;
  meshVertexOf_.push_back(meshVertex);
  prepared_.push_back(0);
  interior_.push_back(0);
  cone_.push_back(0);
  fanVersion_.push_back(0);
  knownSignposts_.push_back(0);
  outBegin_.push_back(0);
  outCount_.push_back(0);
  return v;
}

int IntrinsicTriangulation::newHalfedge() {
  if (he_.size() == he_.capacity()) growHalfedges();
  const int h = static_cast<int>(he_.size());
  he_.push_back({TriangleMesh::kNone, TriangleMesh::kNone, 0, 0});
  corner_.push_back(0);
  copiedAt_.push_back(TriangleMesh::kNone);
  if (h % 2 == 0) flipped_.push_back(0);  // a new edge
  return h;
}

void IntrinsicTriangulation::setCorners(int h) {
  const int n = he_[h].next, p = he_[n].next;
  corner_[h] = corner_[n] = corner_[p] = -1;
}

double IntrinsicTriangulation::computeCorner(int h) const {
  const int n = he_[h].next, p = he_[n].next;
  return corner_[h] = angleOpposite(he_[n].length, he_[h].length, he_[p].length);
}

double IntrinsicTriangulation::originalCorner(int h) const {
  const int n = originalNext(h), p = originalNext(n);
  return angleOpposite(originalLength(n), originalLength(h), originalLength(p));
}

bool IntrinsicTriangulation::cornersBelowPi(int h1, int h2, double slack) const {
  const double a1 = corner_[h1], a2 = corner_[h2];
  if (a1 >= 0 && a2 >= 0) return a1 + a2 < kPi - slack && a1 + a2 > slack;
  // cos and sin of the corner at tail(h) from the three lengths, both times
  // 2 b c (> 0): the test below multiplies through instead of dividing.
  auto cosSin = [&](int h, double& cs, double& sn, double& twoBc) {
    const int n = he_[h].next, p = he_[n].next;
    const double a = he_[n].length, b = he_[h].length, c = he_[p].length;
    double pp, qq;
    halfAngleTerms(a, b, c, pp, qq);
    twoBc = 2 * b * c;
    cs = b * b + c * c - a * a;
    sn = std::sqrt(pp * qq);
  };
  double c1, s1, d1, c2, s2, d2;
  cosSin(h1, c1, s1, d1);
  cosSin(h2, c2, s2, d2);
  // Both corners lie in (0, pi), so their sum in (0, 2 pi): its sine exceeds
  // sin(slack) exactly when the sum lies in (slack, pi - slack).
  return s1 * c2 + c1 * s2 > slack * d1 * d2;  // sin(slack) = slack for the slacks used (< 1e-6)
}

bool IntrinsicTriangulation::copiedNeighbours(int f, int across[3]) const {
  bool any = false;
  for (int k = 0; k < 3; ++k) {
    across[k] = TriangleMesh::kNone;
    const int g = mesh_.faceAcross(f, k);
    if (g == TriangleMesh::kNone || !hasMeshFace(g)) continue;
    const int e = mesh_.faceEdge(f, k);
    const int lg = faceLocal_[g];
    for (int j = 0; j < 3; ++j) {
      if (mesh_.faceEdge(g, j) != e) continue;
      across[k] = faceHalfedge_[3 * lg + j];
      any = true;
      break;
    }
  }
  return any;
}

bool IntrinsicTriangulation::orientationFor(int f, const int across[3]) const {
  const auto& fv = mesh_.faceVertices(f);
  for (int k = 0; k < 3; ++k) {
    // The copied halfedge of the neighbour on edge k runs u -> w; f must run
    // w -> u. As given, f runs fv[k] -> fv[k + 1].
    if (across[k] != TriangleMesh::kNone) return meshVertexOf_[he_[across[k]].tail] == fv[k];
  }
  return false;
}

bool IntrinsicTriangulation::addFace(int f, bool reversed, const int across[3]) {
  const auto& fv = mesh_.faceVertices(f);
  if (meshFace_.size() == meshFace_.capacity()) growFaces();
  const int lf = static_cast<int>(meshFace_.size());
  faceLocal_[f] = lf;
  meshFace_.push_back(f);
  faceHalfedge_.insert(faceHalfedge_.end(), 3, TriangleMesh::kNone);
  reversed_.push_back(reversed);
  const int order[3] = {fv[0], reversed ? fv[2] : fv[1], reversed ? fv[1] : fv[2]};
  int local[3];
  for (int k = 0; k < 3; ++k) local[k] = addVertex(order[k]);
  int ids[3];
  for (int k = 0; k < 3; ++k) {
    const int u = local[k], w = local[(k + 1) % 3];
    const int mk = reversed ? 2 - k : k;  // the mesh edge joining corners k, k + 1
    int h;
    if (const int hr = across[mk]; hr != TriangleMesh::kNone) {
      // It runs w -> u, and its twin, a ghost until now, becomes ours.
      if (he_[hr].tail != w || hasFace(twin(hr))) {
        failed_ = true;
        return false;
      }
      h = twin(hr);
    } else {
      h = newHalfedge();  // even: its twin, the ghost, is h + 1
      const int ghost = newHalfedge();
      he_[ghost].tail = w;
      const double l = distance(mesh_.position(order[k]), mesh_.position(order[(k + 1) % 3]));
      he_[ghost].length = l;
    }
    he_[h].tail = u;
    he_[h].length = he_[twin(h)].length;
    copiedAt_[h] = 3 * lf + mk;
    faceHalfedge_[3 * lf + mk] = h;
    ids[k] = h;
  }
  // Setting next gives the three halfedges their face.
  for (int k = 0; k < 3; ++k) he_[ids[k]].next = ids[(k + 1) % 3];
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
      if (hasMeshFace(f)) continue;
      int across[3];
      if (!copiedNeighbours(f, across)) {
        left = true;
        if (loose == TriangleMesh::kNone) loose = f;
        continue;
      }
      if (!addFace(f, orientationFor(f, across), across)) return false;
      added = true;
    }
    if (left && !added) {  // a fan of its own: no neighbour copied since it was seen
      const int none[3] = {TriangleMesh::kNone, TriangleMesh::kNone, TriangleMesh::kNone};
      if (!addFace(loose, false, none)) return false;
    }
  }
  // The signposts, counterclockwise around each fan: from a halfedge whose
  // clockwise neighbour has no face (an open fan), then around the closed
  // ones. No flip has touched v's faces yet (flips prepare their corners).
  const int first = static_cast<int>(outPool_.size());
  // At most one halfedge leaving v per face.
  reserveRoom(outPool_, outPool_.size() + (end - begin));
  reserveRoom(outSignpost_, outSignpost_.size() + (end - begin));
  int fans = 0, halfedges = 0;
  bool closed = false;
  double offset = 0, total = 0;
  auto leaving = [&](int i) {  // the halfedge of incident face i leaving v
    const int lf = faceLocal_[mesh_.incidentFace(i)];
    for (int j = 0; j < 3; ++j) {
      const int h = faceHalfedge_[3 * lf + j];
      if (he_[h].tail == v) return h;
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
      he_[h].signpost = angle;
      outSignpost_.push_back(angle);
      ++knownSignposts_[v];
      outPool_.push_back(h);
      ++halfedges;
      angle += cornerAngle(h);
      const int n = ccw(h);
      if (!hasFace(n)) {  // the fan ends on a ghost leaving v
        he_[n].signpost = angle;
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
      if (pass == 1 || !hasFace(twin(h))) walk(h);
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
    if (he_[back].tail == w) return twin(back);
  }
  return TriangleMesh::kNone;
}

bool IntrinsicTriangulation::flip(int h, bool convex) {
  const int t = twin(h);
  if (!hasFace(h) || !hasFace(t)) return false;
  const int hn = he_[h].next, hp = he_[hn].next, tn = he_[t].next, tp = he_[tn].next;
  const int b = he_[h].tail, x = he_[t].tail, y = he_[hp].tail, z = he_[tp].tail;
  if (y == z) return false;
  // Faces b x y (h = b->x) and x b z (t = x->b); convex at b and at x.
  if (!convex && (!cornersBelowPi(h, tn, 0) || !cornersBelowPi(hn, t, 0))) return false;
  // The four corners' fans change: their signposts must be set first.
  if (!prepare(b) || !prepare(x) || !prepare(y) || !prepare(z)) return false;
  // The new edge y-z, from the quadrilateral laid out on b -> x: y above
  // the line, z below, each from its triangle's three lengths.
  const double bx = he_[h].length, by = he_[hp].length, xy = he_[hn].length, bz = he_[tn].length,
               xz = he_[tp].length;
  const Point2 yUp = layOut(bx, by, xy), zUp = layOut(bx, bz, xz);
  const double dx = yUp.x - zUp.x, dy = yUp.y + zUp.y;
  const double yz = std::sqrt(dx * dx + dy * dy);
  if (!(yz > 0)) return false;
  // h leaves b's fan and t leaves x's: a last known signpost there is
  // passed on to the next halfedge counterclockwise (which stays).
  auto handOver = [&](int g, int v) {
    if (std::isnan(he_[g].signpost)) return;
    if (knownSignposts_[v] == 1) {
      const int n = ccw(g);
      if (std::isnan(he_[n].signpost)) {
        const double angle = he_[g].signpost + cornerAngle(g);
        he_[n].signpost = cone_[v] > 0 && angle >= cone_[v] ? angle - cone_[v] : angle;
        ++knownSignposts_[v];
      }
    }
    --knownSignposts_[v];
  };
  handOver(h, b);
  handOver(t, x);
  // Now faces z y b (h = z->y, hp, tn) and y z x (t = y->z, tp, hn).
  he_[h].next = hp;
  he_[hp].next = tn;
  he_[tn].next = h;
  he_[t].next = tp;
  he_[tp].next = hn;
  he_[hn].next = t;
  he_[h].tail = z;
  he_[t].tail = y;
  he_[h].length = he_[t].length = yz;
  setCorners(h);
  setCorners(t);
  flipped_[edge(h)] = 1;
  ++flips_;
  he_[h].signpost = he_[t].signpost = std::numeric_limits<double>::quiet_NaN();
  for (int v : {b, x, y, z}) ++fanVersion_[v];
  return true;
}

}  // namespace geodesic
