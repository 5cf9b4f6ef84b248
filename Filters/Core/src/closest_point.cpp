// Closest surface point: an AABB tree (median split on the longest axis of
// the face centres) searched branch-and-bound, and the point-triangle test of
// C. Ericson, "Real-Time Collision Detection", Section 5.1.5.
#include "geodesic/closest_point.h"

#include <algorithm>
#include <limits>

namespace geodesic {

namespace {

// Faces per leaf: a few triangle tests are cheaper than another box level.
constexpr int kLeafSize = 4;
// Deep enough for any tree over fewer than 2^31 faces (median splits halve).
constexpr int kMaxStack = 96;

// Padding of the normalized boxes: covers the rounding of the normalization
// itself, so that pruning stays conservative.
constexpr double kBoxPad = 1e-12;

// Single-precision bounds that still contain the double-precision value (a
// cast out of float range would be undefined, hence the clamp).
constexpr float kInfF = std::numeric_limits<float>::infinity();
float toFloat(double x) {
  const double m = std::numeric_limits<float>::max();
  return static_cast<float>(x > m ? m : (x < -m ? -m : x));
}
float roundDown(double x) {
  const float f = toFloat(x);
  return static_cast<double>(f) > x ? std::nextafter(f, -kInfF) : f;
}
float roundUp(double x) {
  const float f = toFloat(x);
  return static_cast<double>(f) < x ? std::nextafter(f, kInfF) : f;
}

// Also maps NaN (from overflowing input) to 0.
double clamp01(double t) { return t > 0 ? (t < 1 ? t : 1) : 0; }

// A double-precision bounding box, grown point by point.
struct Box {
  double lo[3] = {kInf, kInf, kInf};
  double hi[3] = {-kInf, -kInf, -kInf};
  static constexpr double kInf = std::numeric_limits<double>::infinity();

  void add(const Vec3& p) {
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  }
  // Halves first: no overflow even for coordinates near the double range.
  double centre(int k) const { return 0.5 * lo[k] + 0.5 * hi[k]; }
  double halfExtent(int k) const { return 0.5 * hi[k] - 0.5 * lo[k]; }
};

// Squared distance from x to a node's box (0 inside), both in normalized
// coordinates, returned in mesh units.
template <class NodeT>
double boxDistance2(const NodeT& node, const Vec3& x, double scale) {
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    const double v = x[k];
    const double gap = v < node.lo[k] ? node.lo[k] - v : (v > node.hi[k] ? v - node.hi[k] : 0.0);
    const double d = gap * scale;  // scaled before squaring: 0 stays 0
    d2 += d * d;
  }
  return d2;
}

// Weights of the point of segment [a, b] closest to p: (1 - t, t).
double segmentParameter(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = norm2(ab);
  // A zero-length (or overflowing) segment is its end point.
  if (!(len2 > 0) || !std::isfinite(len2)) return 0;
  return clamp01(dot(p - a, ab) / len2);
}

double squaredDistance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
                       const std::array<double, 3>& w) {
  return norm2(p - (a * w[0] + b * w[1] + c * w[2]));
}

// Ericson's region tests. Only called for a triangle of non-zero area, so the
// edge denominators (squared edge lengths) are positive; returns false if the
// face-region denominator (squared doubled area, recomputed from the dot
// products) is not, so that the caller falls back to the edges.
bool ericson(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c,
             std::array<double, 3>& out) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  const double vc = d1 * d4 - d3 * d2;
  const double vb = d5 * d2 - d1 * d6;
  const double va = d3 * d6 - d5 * d4;
  if (d1 <= 0 && d2 <= 0) {  // vertex region a
    out = {{1, 0, 0}};
  } else if (d3 >= 0 && d4 <= d3) {  // vertex region b
    out = {{0, 1, 0}};
  } else if (vc <= 0 && d1 >= 0 && d3 <= 0) {  // edge region ab
    const double v = clamp01(d1 / (d1 - d3));
    out = {{1 - v, v, 0}};
  } else if (d6 >= 0 && d5 <= d6) {  // vertex region c
    out = {{0, 0, 1}};
  } else if (vb <= 0 && d2 >= 0 && d6 <= 0) {  // edge region ac
    const double w = clamp01(d2 / (d2 - d6));
    out = {{1 - w, 0, w}};
  } else if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {  // edge region bc
    const double w = clamp01((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    out = {{0, 1 - w, w}};
  } else {  // face region; rounding can push a weight slightly outside [0, 1]
    const double sum = va + vb + vc;
    if (!(sum > 0) || !std::isfinite(sum)) return false;
    double v = std::max(0.0, vb / sum), w = std::max(0.0, vc / sum);
    if (v + w > 1) {
      const double s = v + w;
      v /= s;
      w /= s;
    }
    out = {{std::max(0.0, 1 - v - w), v, w}};
  }
  return true;
}

}  // namespace

std::array<double, 3> closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                             const Vec3& c) {
  const double longest2 = std::max({norm2(b - a), norm2(c - a), norm2(c - b)});
  // The weights do not depend on scale. Far from unit scale the squared area
  // below would underflow or overflow, so rescale first.
  if (!(longest2 >= 1e-140 && longest2 <= 1e140)) {
    double s = 0;
    for (const Vec3& e : {b - a, c - a})
      for (int k = 0; k < 3; ++k) s = std::max(s, std::fabs(e[k]));
    if (s == 0) return {{1, 0, 0}};  // a single point
    if (std::isfinite(s)) return closestPointOnTriangle((p - a) / s, {}, (b - a) / s, (c - a) / s);
  }
  const double area2 = norm2(cross(b - a, c - a));
  // A sliver (height below 1e-4 times its longest edge) makes the region
  // tests ill conditioned, and a zero-area triangle has no face region at
  // all: its closest point is then the best of the region answer (if any) and
  // the three edges, which cover the whole triangle when it is degenerate.
  const bool wellShaped = area2 > 1e-8 * longest2 * longest2 && std::isfinite(area2);
  std::array<double, 3> w;
  if (wellShaped && ericson(p, a, b, c, w)) return w;

  std::array<double, 3> best{{1, 0, 0}};
  double bestD2 = squaredDistance(p, a, b, c, best);
  auto consider = [&](const std::array<double, 3>& candidate) {
    const double d2 = squaredDistance(p, a, b, c, candidate);
    if (d2 < bestD2) {
      bestD2 = d2;
      best = candidate;
    }
  };
  if (area2 > 0 && std::isfinite(area2) && ericson(p, a, b, c, w)) consider(w);
  const double tab = segmentParameter(p, a, b);
  consider({{1 - tab, tab, 0}});
  const double tac = segmentParameter(p, a, c);
  consider({{1 - tac, 0, tac}});
  const double tbc = segmentParameter(p, b, c);
  consider({{0, 1 - tbc, tbc}});
  return best;
}

// Single-precision bounds (rounded outward, so still conservative) halve the
// node size: a query on a large mesh is bound by cache misses on nodes.
struct ClosestPointLocator::Node {
  float lo[3];
  float hi[3];
  // Leaf (count > 0): faces faceOrder_[start, start + count). Inner node
  // (count == 0): children are this node + 1 and node `start`.
  int start;
  int count;
};

// Only the split key is needed while partitioning: a small item keeps the
// O(n log n) part (selection at every level) cache friendly. Single precision
// is enough to choose a split; the node boxes are exact, then rounded out.
struct ClosestPointLocator::BuildItem {
  float centre[3];
  int face;
};

ClosestPointLocator::ClosestPointLocator(const TriangleMesh& mesh) : mesh_(mesh) {
  const int n = mesh.numFaces();
  if (n <= 0) return;
  Box all;
  for (int f = 0; f < n; ++f)
    for (int v : mesh.faceVertices(f)) all.add(mesh.position(v));
  origin_ = {all.centre(0), all.centre(1), all.centre(2)};
  scale_ = std::max({all.halfExtent(0), all.halfExtent(1), all.halfExtent(2)});
  if (!(scale_ > 0) || !std::isfinite(scale_)) scale_ = 1;

  std::vector<BuildItem> items(static_cast<std::size_t>(n));
  for (int f = 0; f < n; ++f) {
    Box box;
    for (int v : mesh.faceVertices(f)) box.add(mesh.position(v));
    items[f].face = f;
    for (int k = 0; k < 3; ++k) items[f].centre[k] = toFloat((box.centre(k) - origin_[k]) / scale_);
  }
  // Median splits give leaves of at least two faces, so fewer than n nodes;
  // reserving up front keeps every node in one allocation.
  nodes_.reserve(static_cast<std::size_t>(n));
  faceOrder_.reserve(static_cast<std::size_t>(n));
  buildNode(items, 0, n);
}

ClosestPointLocator::~ClosestPointLocator() = default;

int ClosestPointLocator::buildNode(std::vector<BuildItem>& items, int begin, int end) {
  const int index = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  Node node;
  if (end - begin <= kLeafSize) {
    Box box;
    node.start = static_cast<int>(faceOrder_.size());
    node.count = end - begin;
    for (int i = begin; i < end; ++i) {
      faceOrder_.push_back(items[i].face);
      for (int v : mesh_.faceVertices(items[i].face)) box.add(mesh_.position(v));
    }
    for (int k = 0; k < 3; ++k) {
      node.lo[k] = roundDown((box.lo[k] - origin_[k]) / scale_ - kBoxPad);
      node.hi[k] = roundUp((box.hi[k] - origin_[k]) / scale_ + kBoxPad);
    }
    nodes_[index] = node;
    return index;
  }
  // Split the centres (not the boxes) on their longest axis, so that large
  // faces do not force a poor axis; the median keeps the tree balanced.
  // Scalars rather than arrays keep this hot loop in registers.
  float x0 = items[begin].centre[0], y0 = items[begin].centre[1], z0 = items[begin].centre[2];
  float x1 = x0, y1 = y0, z1 = z0;
  for (int i = begin + 1; i < end; ++i) {
    const float* c = items[i].centre;
    x0 = std::min(x0, c[0]);
    x1 = std::max(x1, c[0]);
    y0 = std::min(y0, c[1]);
    y1 = std::max(y1, c[1]);
    z0 = std::min(z0, c[2]);
    z1 = std::max(z1, c[2]);
  }
  const float ex = x1 - x0, ey = y1 - y0, ez = z1 - z0;
  const int axis = ex >= ey && ex >= ez ? 0 : (ey >= ez ? 1 : 2);
  const int mid = begin + (end - begin) / 2;
  std::nth_element(items.begin() + begin, items.begin() + mid, items.begin() + end,
                   [axis](const BuildItem& u, const BuildItem& v) {
                     return u.centre[axis] < v.centre[axis];
                   });
  const int left = buildNode(items, begin, mid);  // == index + 1
  const int right = buildNode(items, mid, end);
  // Boxes are merged bottom-up: each face's corners are read once in total.
  for (int k = 0; k < 3; ++k) {
    node.lo[k] = std::min(nodes_[left].lo[k], nodes_[right].lo[k]);
    node.hi[k] = std::max(nodes_[left].hi[k], nodes_[right].hi[k]);
  }
  node.start = right;
  node.count = 0;
  nodes_[index] = node;
  return index;
}

bool ClosestPointLocator::closestPoint(const Vec3& x, SurfacePoint& point,
                                       double* distance) const {
  if (nodes_.empty() || !isFinite(x)) return false;
  double best = std::numeric_limits<double>::infinity();
  int bestFace = TriangleMesh::kNone;
  std::array<double, 3> bestWeights{{1, 0, 0}};
  const Vec3 xn = (x - origin_) / scale_;

  // Depth-first, nearer child first, pruning boxes farther than the best
  // face found so far. Equal distances are not pruned so that ties resolve
  // to the lowest face id, independently of the tree layout.
  int stackNode[kMaxStack];
  double stackDist[kMaxStack];
  int top = 0;
  auto push = [&](int node, double d2) {
    if (d2 <= best) {
      stackNode[top] = node;
      stackDist[top++] = d2;
    }
  };
  push(0, boxDistance2(nodes_[0], xn, scale_));
  while (top > 0) {
    --top;
    if (stackDist[top] > best) continue;
    const Node& node = nodes_[stackNode[top]];
    if (node.count > 0) {
      for (int i = node.start; i < node.start + node.count; ++i) {
        const int f = faceOrder_[i];
        const auto& fv = mesh_.faceVertices(f);
        const Vec3 &a = mesh_.position(fv[0]), &b = mesh_.position(fv[1]);
        const Vec3& c = mesh_.position(fv[2]);
        const std::array<double, 3> w = closestPointOnTriangle(x, a, b, c);
        const double d2 = squaredDistance(x, a, b, c, w);
        // The first face is taken even at an overflowing distance.
        if (bestFace == TriangleMesh::kNone || d2 < best || (d2 == best && f < bestFace)) {
          best = d2;
          bestFace = f;
          bestWeights = w;
        }
      }
      continue;
    }
    int nearChild = stackNode[top] + 1, farChild = node.start;
    double dNear = boxDistance2(nodes_[nearChild], xn, scale_);
    double dFar = boxDistance2(nodes_[farChild], xn, scale_);
    if (dFar < dNear) {
      std::swap(dNear, dFar);
      std::swap(nearChild, farChild);
    }
    // Pushed last, the nearer child is searched first.
    push(farChild, dFar);
    push(nearChild, dNear);
  }
  if (bestFace == TriangleMesh::kNone) return false;
  point = SurfacePoint::inFace(bestFace, bestWeights[0], bestWeights[1], bestWeights[2]);
  if (distance) *distance = std::sqrt(best);
  return true;
}

}  // namespace geodesic
