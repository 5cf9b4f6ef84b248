// Closest surface point to an arbitrary 3D coordinate (for picked points).
//
// An axis-aligned bounding-box tree over the faces answers each query in
// about O(log n); the tree is built once per mesh.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "geodesic/surface_point.h"
#include "geodesic/triangle_mesh.h"

namespace geodesic {

class ClosestPointLocator {
 public:
  explicit ClosestPointLocator(const TriangleMesh& mesh);
  ~ClosestPointLocator();
  ClosestPointLocator(const ClosestPointLocator&) = delete;
  ClosestPointLocator& operator=(const ClosestPointLocator&) = delete;

  // The face point closest to x (barycentric weights in [0,1], not yet
  // simplified), and the distance to it. Returns false if the mesh has no
  // faces or x is not finite.
  bool closestPoint(const Vec3& x, SurfacePoint& point, double* distance = nullptr) const;

 private:
  // Tree nodes in depth-first order: an inner node's first child is the next
  // node, so only the second child's index is stored.
  struct Node;
  // A face's box centre (the split key) and id while the tree is built.
  struct BuildItem;
  const TriangleMesh& mesh_;
  std::vector<Node> nodes_;
  // Face ids, grouped so that each leaf owns a contiguous range.
  std::vector<int> faceOrder_;
  // Node boxes are stored as (x - origin_) / scale_: the mesh's bounding box
  // maps to [-1, 1]^3, so single precision is relative to the mesh size.
  Vec3 origin_;
  double scale_ = 1;
  // Builds the subtree over items[begin, end) and returns its node index.
  int buildNode(std::vector<BuildItem>& items, int begin, int end);
};

// Closest point of triangle (a, b, c) to p, as barycentric weights.
std::array<double, 3> closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                             const Vec3& c);

}  // namespace geodesic
