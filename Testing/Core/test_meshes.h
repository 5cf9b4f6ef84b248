// Test mesh generators for the core tests: developable surfaces with known
// geodesic distances (plane, open cylinder, cone), a closed cube, an
// icosphere, a saddle, and random perturbation. Meshes are flat arrays as
// TriangleMesh::build takes them; all triangles are oriented consistently
// (counter-clockwise seen from outside, or from +z for the height fields).
#pragma once

#include <cstdint>
#include <vector>

#include "geodesic/surface_point.h"
#include "geodesic/triangle_mesh.h"
#include "geodesic/vec3.h"

namespace geodesic {
namespace testing {

struct MeshArrays {
  std::vector<double> points;           // 3 per vertex
  std::vector<std::int64_t> triangles;  // 3 vertex ids per face

  int numVertices() const { return static_cast<int>(points.size() / 3); }
  int numFaces() const { return static_cast<int>(triangles.size() / 3); }
  Vec3 point(int v) const { return {points[3 * v], points[3 * v + 1], points[3 * v + 2]}; }
};

// The unit square [0,1]^2 at z = 0 as an n x n grid of cells ((n+1)^2
// vertices, 2 n^2 faces). Interior vertices move in-plane by up to 0.2 cell
// in x and y, so every cell stays a convex quad; its diagonal is random. The
// smallest triangle height is then above 0.1 cell.
MeshArrays planeWithRandomInteriorVertices(int n, unsigned seed);

// A plane strip [0, nx / ny] x [0, 1] of nx x ny cells, interior vertices
// moved in-plane by up to 0.2 cell, random diagonals: 2 nx ny triangles.
MeshArrays planeStrip(int nx, int ny, unsigned seed);

// Lateral surface of the prism inscribed in the cylinder x^2 + y^2 = r^2,
// 0 <= z <= height: nAround vertices per ring (the ring starts at angle 0),
// nHeight + 1 rings, welded across the seam; nAround * (nHeight + 1)
// vertices and 2 nAround nHeight faces. With open == false a cap is added at
// each end (a fan around a centre vertex), which makes it closed and no longer
// developable.
MeshArrays cylinder(double radius, double height, int nAround, int nHeight, bool open = true);

// Exact geodesic distance between two points a, b on the open cylinder mesh
// above (same radius and nAround): the straight line in the unrolled prism,
// sqrt(ds^2 + dz^2), where ds is the shorter way around the perimeter. With
// nAround <= 0 it is the smooth cylinder's sqrt((r dtheta)^2 + dz^2), which
// the mesh approaches as nAround grows. Valid for any two points on the open
// tube: the unrolled strip is convex, so the segment never leaves it.
double cylinderDistance(double radius, int nAround, const Vec3& a, const Vec3& b);

// Lateral surface of the pyramid inscribed in the cone of base radius r at
// z = 0 and apex (0, 0, height): rings i = 0..nHeight-1 at z = height i /
// nHeight, each with nAround vertices (starting at angle 0), then the apex
// (the last vertex, id nAround * nHeight). No base. 2 nAround nHeight -
// nAround faces. Each ring-to-ring quad is planar, so the mesh is exactly the
// pyramid: developable everywhere except at the apex.
MeshArrays cone(double radius, double height, int nAround, int nHeight);

// Exact geodesic distance between two points a, b on the cone mesh above
// (same parameters). The pyramid unrolls around the apex into a sector of
// total angle A = nAround * alpha (alpha = apex angle of one lateral face;
// A -> 2 pi r / slant as nAround grows, and A < 2 pi always). With rho the
// distances to the apex and dphi the shorter unrolled angle between a and b:
// if dphi < pi the distance is the law of cosines (the unrolled wedge is
// convex and the segment stays on the surface), otherwise the path goes
// through the apex, rho_a + rho_b. Since A < 2 pi, dphi <= A / 2 < pi always
// holds for a true cone; the apex branch only guards a flat (height 0) input.
// With nAround <= 0 the same is computed for the smooth cone (A = 2 pi r /
// slant).
double coneDistance(double radius, double height, int nAround, const Vec3& a, const Vec3& b);

// Surface of [0,1]^3, each face an n x n grid, vertices welded along the
// cube's edges: 6 n^2 + 2 vertices, 12 n^2 faces, oriented outward.
MeshArrays unitCube(int n);

// Unit sphere: the icosahedron, each face split in 4 `subdivisions` times,
// midpoints welded and projected to the sphere. 10 * 4^s + 2 vertices,
// 20 * 4^s faces, oriented outward.
MeshArrays icosphere(int subdivisions);

// Height field z = x^2 - y^2 over [-1,1]^2 as an n x n grid of cells (n is
// rounded up to even), all diagonals the same way. Vertex saddleCentre(n) sits
// at the origin, a saddle vertex (angle sum above 2 pi).
MeshArrays saddle(int n);
int saddleCentre(int n);

// Builders shared by the generators and the tests.
void addPoint(MeshArrays& m, double x, double y, double z);
void addTriangle(MeshArrays& m, std::int64_t a, std::int64_t b, std::int64_t c);
// The grid cell with corners v00, v10 (next in x), v01 (next in y), v11 as two
// triangles, split along v00-v11 or, with alongV00V11 false, along v10-v01.
void addGridCell(MeshArrays& m, std::int64_t v00, std::int64_t v10, std::int64_t v01,
                 std::int64_t v11, bool alongV00V11);

// A copy of `mesh` with every coordinate moved by a uniform random amount in
// [-amount, amount].
MeshArrays perturbed(const MeshArrays& mesh, double amount, unsigned seed);

class Random;

// A random face point away from the face's edges (weights of the three
// corners at least 0.05).
SurfacePoint randomFacePoint(const TriangleMesh& mesh, Random& random);

// The topology of `arrays` (the build is asserted to succeed).
struct BuiltMesh {
  TriangleMesh mesh;
  explicit BuiltMesh(const MeshArrays& arrays);
};

// Uniform double in [0, 1) from a seeded generator, identical on every
// platform (std::uniform_real_distribution is not).
class Random {
 public:
  explicit Random(unsigned seed);
  double uniform();
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

 private:
  std::uint64_t state_;
};

}  // namespace testing
}  // namespace geodesic
