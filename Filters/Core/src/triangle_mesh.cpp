// Topology construction: O(n) with counting sorts, no hashing.
#include "geodesic/triangle_mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

#include "flat_triangles.h"
#include "spatial_order.h"
#include "union_find.h"

namespace geodesic {
namespace {

bool isDegenerate(const Vec3& a, const Vec3& b, const Vec3& c) {
  // Scaled by the longest edge first, so that tiny or huge coordinates
  // neither underflow nor overflow the products below.
  const double longest = std::max({norm(b - a), norm(c - b), norm(a - c)});
  if (!(longest > 0) || !std::isfinite(longest)) return true;
  const Vec3 u = (b - a) / longest, v = (c - a) / longest;
  // Twice the area over the squared longest edge: below this the triangle
  // has no usable shape.
  return !(norm(cross(u, v)) > 1e-12);
}

// The box of the points added to it.
struct Box {
  Vec3 lowest{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
              std::numeric_limits<double>::infinity()};
  Vec3 highest = -1.0 * lowest;
  void add(const Vec3& p) {
    lowest = {std::min(lowest.x, p.x), std::min(lowest.y, p.y), std::min(lowest.z, p.z)};
    highest = {std::max(highest.x, p.x), std::max(highest.y, p.y), std::max(highest.z, p.z)};
  }
};

// The scales the path's arithmetic takes (kLargestCoordinate,
// kSmallestExtent), for the box of the points the triangles use: the search
// graph's float weights overflow above about 3e38, products of four lengths
// in the exact search underflow below about 1e-77 per length (a 5 x 5
// terrain scaled by 1e-80 was certified globally shortest with a path
// 0.3-22% too long), and squared lengths overflow double above 1e154. The
// limits leave eight orders of magnitude to those, for edges far shorter
// than the mesh.
Status checkScale(const Box& box) {
  const Vec3 &lowest = box.lowest, &highest = box.highest;
  const double largest = std::max({std::fabs(lowest.x), std::fabs(lowest.y), std::fabs(lowest.z),
                                   std::fabs(highest.x), std::fabs(highest.y), std::fabs(highest.z)});
  const double extent =
      std::max({highest.x - lowest.x, highest.y - lowest.y, highest.z - lowest.z});
  std::ostringstream msg;
  if (largest > TriangleMesh::kLargestCoordinate) {
    msg << "the mesh's coordinates reach " << largest << ": beyond "
        << TriangleMesh::kLargestCoordinate
        << " the path's arithmetic would overflow; scale the mesh down (other units)";
  } else if (extent > 0 && extent < TriangleMesh::kSmallestExtent) {
    msg << "the mesh is only " << extent << " across: below " << TriangleMesh::kSmallestExtent
        << " the path's arithmetic would underflow; scale the mesh up (other units)";
  }
  const std::string text = msg.str();
  return text.empty() ? Status::success() : Status::error(StatusCode::InvalidMesh, text);
}

// isDegenerate's answer for the triangles it is certain of without its four
// square roots and six divisions (every triangle of a usual mesh): twice the
// area over the squared longest edge, compared squared, far from the 1e-12
// threshold (its rounding is some 1e-15 of it) and with coordinates far from
// overflow and underflow. The rest go through isDegenerate, which decides.
bool isClearlyNonDegenerate(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a;
  const double longest2 = std::max({norm2(ab), norm2(c - b), norm2(ac)});
  if (!(longest2 > 1e-100 && longest2 < 1e100)) return false;
  const double area2 = norm2(cross(ab, ac));  // (twice the area)^2
  return area2 > 4e-24 * longest2 * longest2;
}

// 0 (kept), 1 (a repeated corner) or 2 (flat: distinct corners on a line).
std::uint8_t classifyFace(const std::vector<Vec3>& positions, const std::array<int, 3>& f) {
  if (f[0] == f[1] || f[1] == f[2] || f[2] == f[0]) return 1;
  const Vec3 &a = positions[f[0]], &b = positions[f[1]], &c = positions[f[2]];
  return !isClearlyNonDegenerate(a, b, c) && isDegenerate(a, b, c) ? 2 : 0;
}

}  // namespace

Status TriangleMesh::build(const std::vector<double>& points,
                           const std::vector<std::int64_t>& triangles, TriangleMesh& mesh,
                           VertexOrder order) {
  mesh = TriangleMesh();
  // A failed build leaves the mesh empty, never half built: queries on it
  // are then refused instead of reading arrays that were not filled.
  auto fail = [&mesh](std::string message) {
    mesh = TriangleMesh();
    return Status::error(StatusCode::InvalidMesh, std::move(message));
  };
  if (points.size() % 3 != 0 || triangles.size() % 3 != 0) {
    return Status::error(StatusCode::InvalidMesh,
                         "points and triangles must hold 3 values per entry");
  }
  const std::int64_t numPoints = static_cast<std::int64_t>(points.size() / 3);
  const std::int64_t numTriangles = static_cast<std::int64_t>(triangles.size() / 3);
  if (numPoints > std::numeric_limits<int>::max() / 2 ||
      numTriangles > std::numeric_limits<int>::max() / 4) {
    return Status::error(StatusCode::InvalidMesh, "mesh too large for 32-bit indices");
  }
  if (numTriangles == 0) {
    return Status::error(StatusCode::InvalidMesh,
                         "the mesh has no triangles: a surface with at least one triangle is needed");
  }
  mesh.positions_.resize(numPoints);
  for (std::int64_t i = 0; i < numPoints; ++i) {
    mesh.positions_[i] = {points[3 * i], points[3 * i + 1], points[3 * i + 2]};
  }
  // Faces: validate indices and coordinates, and sort out the degenerate
  // ones: a face with a repeated corner has no area and joins nothing its
  // neighbours do not join themselves; a flat face (distinct corners on one
  // line) joins the faces around it, so it is replaced by its edges
  // (flat_triangles.h) rather than dropped.
  enum : std::uint8_t { kKept = 0, kCollapsed = 1, kFlat = 2 };  // classifyFace's verdicts
  std::vector<std::uint8_t> verdict(static_cast<std::size_t>(numTriangles));
  std::vector<std::int64_t> flat, collapsed;
  for (std::int64_t t = 0; t < numTriangles; ++t) {
    std::array<int, 3> f;
    for (int k = 0; k < 3; ++k) {
      const std::int64_t v = triangles[3 * t + k];
      if (v < 0 || v >= numPoints) {
        std::ostringstream msg;
        msg << "triangle " << t << " refers to point " << v << ", but the mesh has " << numPoints
            << " points (valid ids are 0.." << numPoints - 1 << ")";
        return fail(msg.str());
      }
      if (!isFinite(mesh.positions_[v])) {
        std::ostringstream msg;
        msg << "point " << v << " (used by triangle " << t
            << ") has a NaN or infinite coordinate; clean the mesh first";
        return fail(msg.str());
      }
      f[k] = static_cast<int>(v);
    }
    verdict[t] = classifyFace(mesh.positions_, f);
    if (verdict[t] != kKept) ++mesh.droppedFaces_;
    if (verdict[t] == kFlat) flat.push_back(t);
    // A repeated corner with a second, distinct one: a segment, which joins
    // its ends only if kept faces have that edge or, where a flat triangle's
    // repair split it, its pieces (checked once built).
    if (verdict[t] == kCollapsed && (f[0] != f[1] || f[1] != f[2])) collapsed.push_back(t);
  }
  if (mesh.droppedFaces_ == numTriangles) {
    // Beyond the scales every area overflows or underflows: say that first.
    Box corners;
    for (std::int64_t v : triangles) corners.add(mesh.positions_[v]);
    const Status scale = checkScale(corners);
    return fail(scale.ok() ? "every triangle of the mesh is degenerate (zero area)" : scale.message);
  }
  // With flat faces, the faces to build are the repaired list: the split
  // pieces of their neighbours, each with its input triangle. A piece or a
  // flat face that is still degenerate is dropped and remembered (lost).
  const std::vector<std::int64_t>* faceList = &triangles;
  FlatTriangleRepair repair;
  if (!flat.empty()) {
    repair = replaceFlatTriangles(mesh.positions_, triangles, flat);
    mesh.flatFacesJoined_ = repair.resolved;
    faceList = &repair.triangles;
    verdict.resize(repair.origin.size());
    for (std::size_t t = 0; t < repair.origin.size(); ++t) {
      const std::int64_t* c = &repair.triangles[3 * t];
      verdict[t] = classifyFace(mesh.positions_, {static_cast<int>(c[0]), static_cast<int>(c[1]),
                                                  static_cast<int>(c[2])});
      if (verdict[t] == kFlat) {
        mesh.lostFaces_.push_back(
            {repair.origin[t],
             {mesh.positions_[c[0]], mesh.positions_[c[1]], mesh.positions_[c[2]]}});
      }
    }
  }
  const std::int64_t listed = static_cast<std::int64_t>(faceList->size() / 3);
  const int* origin = repair.origin.empty() ? nullptr : repair.origin.data();
  if (listed > std::numeric_limits<int>::max() / 4) {
    return fail("mesh too large for 32-bit indices");
  }

  // In spatial order the faces are placed once, renumbered and sorted,
  // rather than gathered in list order and copied again.
  const bool renumber = order == VertexOrder::Spatial && mesh.chooseSpatialOrder();
  mesh.vertexOrder_ = order;
  std::vector<int> start;
  if (renumber) {
    start.assign(mesh.positions_.size() + 1, 0);
    const auto& to = mesh.meshVertex_;
    for (std::int64_t t = 0; t < listed; ++t) {
      if (verdict[t] != kKept) continue;
      const std::int64_t* c = &(*faceList)[3 * t];
      ++start[std::min({to[c[0]], to[c[1]], to[c[2]]}) + 1];
    }
  } else {
    mesh.faces_.reserve(listed);
    mesh.inputTriangle_.reserve(listed);
    for (std::int64_t t = 0; t < listed; ++t) {
      if (verdict[t] != kKept) continue;
      const std::int64_t* c = &(*faceList)[3 * t];
      mesh.faces_.push_back({static_cast<int>(c[0]), static_cast<int>(c[1]), static_cast<int>(c[2])});
      mesh.inputTriangle_.push_back(origin ? origin[t] : static_cast<int>(t));
    }
  }
  if (renumber) mesh.placeFacesSpatially(*faceList, origin, verdict, start);
  const int numFaces = static_cast<int>(mesh.faces_.size());

  // Half-edges bucketed by their smaller vertex (counting sort), then matched
  // by the larger vertex inside each small bucket.
  const int nv = static_cast<int>(numPoints);
  std::vector<int> bucketStart(nv + 1, 0);
  for (const auto& f : mesh.faces_) {
    for (int k = 0; k < 3; ++k) ++bucketStart[std::min(f[k], f[(k + 1) % 3]) + 1];
  }
  std::partial_sum(bucketStart.begin(), bucketStart.end(), bucketStart.begin());
  // Each bucket slot's half-edge and its larger vertex, side by side: the
  // matching below reads only these (not the faces, all over memory).
  std::vector<int> halfEdges(3 * static_cast<std::size_t>(numFaces));
  std::vector<int> larger(halfEdges.size());
  {
    std::vector<int> fill(bucketStart.begin(), bucketStart.end() - 1);
    for (int f = 0; f < numFaces; ++f) {
      const auto& fv = mesh.faces_[f];
      for (int k = 0; k < 3; ++k) {
        const int a = fv[k], b = fv[(k + 1) % 3];
        const int slot = fill[std::min(a, b)]++;
        halfEdges[slot] = 3 * f + k;
        larger[slot] = std::max(a, b);
      }
    }
  }
  // Edge ids first, in the order of each bucket's first slot of each (v, w):
  // while bucket v is numbered, edgeOfLarger[w] is the edge (v, w) if it was
  // numbered in this bucket (ids from the bucket's first on), so that every
  // vertex is matched in time linear in its half-edges, whatever its valence
  // (the centre of a fan of 100,000 triangles has one bucket of up to 200,000
  // slots). Numbered before they are made, the edges' arrays are allocated
  // once, at their size.
  mesh.faceEdges_.assign(3 * static_cast<std::size_t>(numFaces), kNone);
  mesh.faceAcross_.assign(3 * static_cast<std::size_t>(numFaces), kNone);
  int ne = 0;
  {
    std::vector<int> edgeOfLarger(nv, kNone);
    for (int v = 0; v < nv; ++v) {
      const int first = ne;
      for (int i = bucketStart[v]; i < bucketStart[v + 1]; ++i) {
        int& e = edgeOfLarger[larger[i]];
        if (e < first) e = ne++;
        mesh.faceEdges_[halfEdges[i]] = e;
      }
    }
  }
  mesh.edgeVertices_.reserve(ne);
  mesh.edgeFaces_.reserve(ne);
  mesh.edgeCut_.reserve(ne);
  for (int v = 0; v < nv; ++v) {
    // While the bucket is matched, an edge's faces hold its first two
    // half-edges and its cut flag how many it has (1, 2, or 3 for more).
    const int first = mesh.numEdges();
    for (int i = bucketStart[v]; i < bucketStart[v + 1]; ++i) {
      const int he = halfEdges[i], e = mesh.faceEdges_[he];
      if (e == mesh.numEdges()) {  // the first slot of (v, larger[i]): a new edge
        mesh.edgeVertices_.push_back({v, larger[i]});
        mesh.edgeFaces_.push_back({he, kNone});
        mesh.edgeCut_.push_back(1);
      } else {
        if (mesh.edgeCut_[e] == 1) mesh.edgeFaces_[e][1] = he;
        if (mesh.edgeCut_[e] < 3) ++mesh.edgeCut_[e];
      }
    }
    for (int e = first; e < mesh.numEdges(); ++e) {
      const int count = mesh.edgeCut_[e];
      const std::array<int, 2> he = mesh.edgeFaces_[e];
      if (count == 2) {
        mesh.faceAcross_[he[0]] = he[1] / 3;
        mesh.faceAcross_[he[1]] = he[0] / 3;
      } else if (count == 1) {
        ++mesh.boundaryEdges_;
      } else {
        ++mesh.nonManifoldEdges_;
        mesh.nonManifoldEdgeList_.push_back(e);
      }
      mesh.edgeFaces_[e] = {he[0] / 3, count > 1 ? he[1] / 3 : kNone};
      mesh.edgeCut_[e] = count > 2 ? 1 : 0;
    }
  }

  // Edge graph adjacency (CSR), edge lengths, components.
  mesh.adjacencyOffsets_.assign(nv + 1, 0);
  for (const auto& ev : mesh.edgeVertices_) {
    ++mesh.adjacencyOffsets_[ev[0] + 1];
    ++mesh.adjacencyOffsets_[ev[1] + 1];
  }
  std::partial_sum(mesh.adjacencyOffsets_.begin(), mesh.adjacencyOffsets_.end(),
                   mesh.adjacencyOffsets_.begin());
  mesh.adjacency_.resize(2 * static_cast<std::size_t>(ne));
  mesh.adjacencyEdges_.resize(2 * static_cast<std::size_t>(ne));
  std::vector<int> parent(nv);
  std::iota(parent.begin(), parent.end(), 0);
  // The longest edge from the longest squared length: one square root, the
  // same value (the square root is correctly rounded, so monotone).
  double longest2 = 0;
  {
    std::vector<int> fill(mesh.adjacencyOffsets_.begin(), mesh.adjacencyOffsets_.end() - 1);
    for (int e = 0; e < ne; ++e) {
      const int a = mesh.edgeVertices_[e][0], b = mesh.edgeVertices_[e][1];
      mesh.adjacency_[fill[a]] = b;
      mesh.adjacencyEdges_[fill[a]++] = e;
      mesh.adjacency_[fill[b]] = a;
      mesh.adjacencyEdges_[fill[b]++] = e;
      longest2 = std::max(longest2, norm2(mesh.positions_[a] - mesh.positions_[b]));
      joinSets(parent, a, b);
    }
  }
  mesh.longestEdge_ = std::sqrt(longest2);
  mesh.component_.resize(nv);
  Box used;  // the points the kept triangles use: those with an edge
  for (int v = 0; v < nv; ++v) {
    const int r = findRoot(parent, v);
    mesh.component_[v] = (r == v) ? mesh.numComponents_++ : mesh.component_[r];
    if (mesh.adjacencyOffsets_[v + 1] > mesh.adjacencyOffsets_[v]) used.add(mesh.positions_[v]);
  }
  const Status scale = checkScale(used);
  if (!scale.ok()) return fail(scale.message);
  mesh.incidentOffsets_.assign(nv + 1, 0);
  for (const auto& f : mesh.faces_) {
    for (int v : f) ++mesh.incidentOffsets_[v + 1];
  }
  std::partial_sum(mesh.incidentOffsets_.begin(), mesh.incidentOffsets_.end(),
                   mesh.incidentOffsets_.begin());
  mesh.incidentFaces_.resize(3 * static_cast<std::size_t>(numFaces));
  {
    std::vector<int> fill(mesh.incidentOffsets_.begin(), mesh.incidentOffsets_.end() - 1);
    for (int f = 0; f < numFaces; ++f) {
      for (int v : mesh.faces_[f]) mesh.incidentFaces_[fill[v]++] = f;
    }
  }
  // A segment is joined where a kept face has its edge, or, along a flat
  // triangle's edge that the repair split, the pieces between the corners
  // inside it.
  auto joined = [&](std::int64_t a, std::int64_t b) {
    const std::vector<std::int64_t>* inside = repair.cornersInsideEdge(a, b);
    if (!inside) return mesh.findEdge(mesh.meshVertex(a), mesh.meshVertex(b)) != kNone;
    std::int64_t from = std::min(a, b);
    for (std::size_t k = 0; k <= inside->size(); ++k) {
      const std::int64_t to = k < inside->size() ? (*inside)[k] : std::max(a, b);
      if (mesh.findEdge(mesh.meshVertex(from), mesh.meshVertex(to)) == kNone) return false;
      from = to;
    }
    return true;
  };
  for (std::int64_t t : collapsed) {
    const std::int64_t* c = &triangles[3 * t];
    const std::int64_t a = c[0], b = c[0] != c[1] ? c[1] : c[2];
    if (!joined(a, b)) {
      mesh.lostFaces_.push_back({t, {mesh.positions_[mesh.meshVertex(a)],
                                     mesh.positions_[mesh.meshVertex(a)],
                                     mesh.positions_[mesh.meshVertex(b)]}});
    }
  }
  if (mesh.nonManifoldEdges_ > 0) return mesh.dropDuplicateFaces(points, order);
  return Status::success();
}

Status TriangleMesh::dropDuplicateFaces(const std::vector<double>& points, VertexOrder order) {
  // Faces with the same three vertices, in either orientation: the same
  // piece of surface, whose copies would make every edge of it non-manifold
  // (a cut). Only meshes with non-manifold edges can have them.
  const int nf = numFaces();
  std::vector<std::array<int, 3>> sorted(nf);
  for (int f = 0; f < nf; ++f) {
    sorted[f] = faces_[f];
    std::sort(sorted[f].begin(), sorted[f].end());
  }
  std::vector<int> order_(nf);
  std::iota(order_.begin(), order_.end(), 0);
  std::sort(order_.begin(), order_.end(), [&](int a, int b) {
    return sorted[a] != sorted[b] ? sorted[a] < sorted[b] : inputTriangle_[a] < inputTriangle_[b];
  });
  std::vector<std::uint8_t> duplicate(nf, 0);
  int duplicates = 0;
  for (int i = 1; i < nf; ++i) {
    if (sorted[order_[i]] == sorted[order_[i - 1]]) duplicate[order_[i]] = 1, ++duplicates;
  }
  if (duplicates == 0) return Status::success();
  // Built again from the first copy of each face (by input order), in input
  // ids; what the first build found of the input is kept.
  std::vector<std::int64_t> unique;
  std::vector<int> origin;
  unique.reserve(3 * static_cast<std::size_t>(nf - duplicates));
  for (int f = 0; f < nf; ++f) {
    if (duplicate[f]) continue;
    for (int v : faces_[f]) unique.push_back(inputVertex(v));
    origin.push_back(inputTriangle_[f]);
  }
  TriangleMesh again;
  const Status status = build(points, unique, again, order);
  if (!status.ok()) return status;
  for (int& t : again.inputTriangle_) t = origin[t];
  again.droppedFaces_ = droppedFaces_ + duplicates;
  again.duplicateFaces_ = duplicates;
  again.flatFacesJoined_ = flatFacesJoined_;
  again.lostFaces_ = std::move(lostFaces_);
  *this = std::move(again);
  return Status::success();
}

bool TriangleMesh::chooseSpatialOrder() {
  const int nv = numVertices();
  std::vector<int> order = mortonOrder(positions_.data(), nv);
  bool identity = true;
  for (int v = 0; v < nv && identity; ++v) identity = order[v] == v;
  if (identity) return false;  // already in this order: nothing to translate
  meshVertex_.resize(nv);
  for (int v = 0; v < nv; ++v) meshVertex_[order[v]] = v;
  inputVertex_ = std::move(order);
  return true;
}

void TriangleMesh::placeFacesSpatially(const std::vector<std::int64_t>& triangles,
                                       const int* origin, const std::vector<std::uint8_t>& verdict,
                                       std::vector<int>& start) {
  // The kept faces by their smallest vertex (a stable counting sort: faces
  // of one vertex keep their input order), their corners renamed.
  std::partial_sum(start.begin(), start.end(), start.begin());
  const int nf = start.back();
  faces_.resize(nf);
  inputTriangle_.resize(nf);
  for (std::size_t t = 0; t < verdict.size(); ++t) {
    if (verdict[t] != 0) continue;  // kept faces only
    const std::array<int, 3> f = {meshVertex_[triangles[3 * t]], meshVertex_[triangles[3 * t + 1]],
                                  meshVertex_[triangles[3 * t + 2]]};
    const int slot = start[std::min({f[0], f[1], f[2]})]++;
    faces_[slot] = f;
    inputTriangle_[slot] = origin ? origin[t] : static_cast<int>(t);
  }
  const int nv = numVertices();
  std::vector<Vec3> positions(nv);
  for (int v = 0; v < nv; ++v) positions[v] = positions_[inputVertex_[v]];
  positions_.swap(positions);
}

int TriangleMesh::findEdge(int u, int v) const {
  for (int i = neighborBegin(u); i < neighborEnd(u); ++i) {
    if (adjacency_[i] == v) return adjacencyEdges_[i];
  }
  return kNone;
}

std::size_t TriangleMesh::memoryBytes() const {
  return positions_.capacity() * sizeof(Vec3) + faces_.capacity() * sizeof(faces_[0]) +
         (inputTriangle_.capacity() + inputVertex_.capacity() + meshVertex_.capacity() +
          faceEdges_.capacity() + faceAcross_.capacity()) *
             sizeof(int) +
         (edgeVertices_.capacity() + edgeFaces_.capacity()) * sizeof(edgeFaces_[0]) +
         edgeCut_.capacity() + lostFaces_.capacity() * sizeof(LostFace) +
         nonManifoldEdgeList_.capacity() * sizeof(int) +
         (adjacencyOffsets_.capacity() + adjacency_.capacity() + adjacencyEdges_.capacity() +
          incidentOffsets_.capacity() + incidentFaces_.capacity() + component_.capacity()) *
             sizeof(int);
}

}  // namespace geodesic
