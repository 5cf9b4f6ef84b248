// The stress family of issue 27 (degenerate_meshes.h) through the front
// ends' steps (welding with the default MergeTolerance, buildFrontEndMesh,
// vertex ids by their representative), checked against bounds computed on
// the input's own triangles (input_surface_bounds.h): on thousands of
// random vertex pairs, no path is longer than the input's edge-graph path,
// no certified path is longer than the Steiner-graph bound, and no vertex
// whose triangles exist is refused as unused. A UV sphere whose pole
// triangles were dropped (cut open at the poles) gave paths up to 4.7 times
// PyVista's edge path, all certified.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "degenerate_meshes.h"
#include "geodesic/front_end.h"
#include "geodesic/geodesic_solver.h"
#include "geodesic/point_welding.h"
#include "input_surface_bounds.h"
#include "path_invariants.h"

namespace geodesic {
namespace {

using testing::MeshArrays;

struct FamilyMember {
  std::string name;
  MeshArrays arrays;
};

std::vector<FamilyMember> stressFamily() {
  std::vector<FamilyMember> family;
  struct Scale {
    double scale, offset;
    const char* name;
  };
  const Scale scales[] = {{1, 0, "unit"}, {1e-6, 0, "1e-6"}, {1e6, 3e6, "1e6 offset 3e6"}};
  for (const Scale& s : scales) {
    auto add = [&](const std::string& name, MeshArrays m) {
      testing::transform(m, s.scale, s.offset);
      family.push_back({name + " at " + s.name, std::move(m)});
    };
    add("uv sphere 24x12", testing::uvSphereWithCopiedPoles(24, 12, 4, false, 1));
    add("uv sphere 32x16 with seam", testing::uvSphereWithCopiedPoles(32, 16, 16, true, 2));
    add("capped cylinder", testing::cappedCylinderWithSplitFans(20, 5, 8, 3));
    add("plane with defects", testing::planeWithDefects(12, 40, 4));
  }
  return family;
}

struct Built {
  TriangleMesh mesh;
  PointWelding welding;
  std::vector<std::string> warnings;
  Status status;
};

// What the filters do with a surface: weld within the tolerance, build.
void buildAsTheFrontEndsDo(const MeshArrays& m, double relativeTolerance, Built& out) {
  out.welding = weldCoincidentPoints(m.points, absoluteMergeTolerance(m.points, relativeTolerance));
  std::vector<std::int64_t> triangles = m.triangles;
  applyWelding(out.welding, triangles);
  out.status = buildFrontEndMesh(m.points, triangles, out.mesh, out.warnings);
}

struct Counts {
  int pairs = 0, certified = 0, longerThanEdges = 0, certifiedLongerThanSteiner = 0, refused = 0;
};

// Random vertex pairs of one member: the checks, counted.
void checkPairs(const FamilyMember& member, double relativeTolerance, bool edgeBound,
                Counts& counts) {
  Built b;
  buildAsTheFrontEndsDo(member.arrays, relativeTolerance, b);
  ASSERT_TRUE(b.status.ok()) << member.name << ": " << b.status.message;
  const MeshArrays& m = member.arrays;
  const double slack =
      10 * absoluteMergeTolerance(m.points, std::max(relativeTolerance, 1e-12));
  GeodesicSolver solver(b.mesh);
  GeodesicOptions global;
  global.global = true;
  testing::Random random(17);
  const int n = m.numVertices();
  for (int s = 0; s < 6; ++s) {
    const std::int64_t source = static_cast<std::int64_t>(random.uniform() * n);
    const std::vector<double> edges = testing::edgeGraphDistances(m.points, m.triangles, source);
    const std::vector<double> steiner =
        testing::steinerGraphDistances(m.points, m.triangles, source, 2);
    for (int t = 0; t < 20; ++t) {
      const std::int64_t target = static_cast<std::int64_t>(random.uniform() * n);
      // Apart, or one point (welded copies: a path of length 0).
      if (!std::isfinite(edges[target]) || edges[target] <= slack ||
          b.welding.representative[source] == b.welding.representative[target]) {
        continue;
      }
      SCOPED_TRACE(::testing::Message() << member.name << ": " << source << " -> " << target);
      std::vector<SurfacePoint> stops;
      const Status a = addVertexWaypoint(b.mesh, source, "StartVertex", stops,
                                         b.welding.representative[source]);
      const Status c = addVertexWaypoint(b.mesh, target, "EndVertex", stops,
                                         b.welding.representative[target]);
      ++counts.pairs;
      if (!a.ok() || !c.ok()) {
        const std::string& why = a.ok() ? c.message : a.message;
        // Unwelded copies whose every triangle is a needle the mesh cannot
        // keep: refused, and the sentence says why.
        if (relativeTolerance == 0 && why.find("all degenerate") != std::string::npos) continue;
        ++counts.refused;
        ADD_FAILURE() << why;
        continue;
      }
      const GeodesicResult r = solver.computePath(stops, global);
      if (!r.status.ok()) {
        ++counts.refused;
        ADD_FAILURE() << r.status.message;
        continue;
      }
      EXPECT_EQ(testing::checkResult(b.mesh, stops, false, r), "");
      if (edgeBound && r.length > edges[target] * (1 + 1e-9) + slack) {
        ++counts.longerThanEdges;
        ADD_FAILURE() << "length " << r.length << " > the input's edge path " << edges[target];
      }
      if (r.globallyShortest) {
        ++counts.certified;
        if (r.length > steiner[target] * (1 + 1e-9) + slack) {
          ++counts.certifiedLongerThanSteiner;
          ADD_FAILURE() << "certified " << r.length << " > the Steiner bound " << steiner[target];
        }
      } else {
        EXPECT_TRUE(testing::leftOutSurfaceExplains(b.mesh, r)) << r.notGloballyShortestReason;
      }
    }
  }
}

TEST(DegenerateSurfaces, StressFamilyKeepsTheInputsBounds) {
  Counts counts;
  for (const FamilyMember& member : stressFamily()) {
    checkPairs(member, kDefaultMergeTolerance, true, counts);
  }
  std::printf("[stress] %d pairs: %d certified, %d longer than the input's edge path, %d certified "
              "and longer than the Steiner bound, %d refused\n",
              counts.pairs, counts.certified, counts.longerThanEdges,
              counts.certifiedLongerThanSteiner, counts.refused);
  EXPECT_GT(counts.pairs, 1000);
  EXPECT_EQ(counts.longerThanEdges + counts.certifiedLongerThanSteiner + counts.refused, 0);
  // The welded poles and the joined flat triangles leave nothing out.
  EXPECT_EQ(counts.certified, counts.pairs);
}

// Without welding (MergeTolerance 0) the poles stay apart and their needles
// cannot all be kept: paths may be longer than the input's edges there, but
// every certificate is still true (or withheld, naming the triangle).
TEST(DegenerateSurfaces, WithoutWeldingNoCertificateIsFalse) {
  Counts counts;
  for (const FamilyMember& member : stressFamily()) checkPairs(member, 0, false, counts);
  std::printf("[stress, tolerance 0] %d pairs: %d certified, %d certified and longer than the "
              "Steiner bound\n", counts.pairs, counts.certified, counts.certifiedLongerThanSteiner);
  EXPECT_EQ(counts.certifiedLongerThanSteiner + counts.refused, 0);
  EXPECT_LT(counts.certified, counts.pairs);
}

TEST(DegenerateSurfaces, CopiedPolesAreWeldedAndTheirTrianglesKept) {
  const MeshArrays m = testing::uvSphereWithCopiedPoles(24, 12, 4, true, 5);
  Built b;
  buildAsTheFrontEndsDo(m, kDefaultMergeTolerance, b);
  ASSERT_TRUE(b.status.ok());
  // Each pole: 25 copies, one of them kept; the seam column: 11 more.
  EXPECT_EQ(b.welding.weldedPoints, 2 * 24 + 11);
  EXPECT_EQ(b.mesh.boundaryEdges(), 0);
  EXPECT_EQ(b.mesh.numComponents() - (m.numVertices() - 24 * 11 - 2), 1) << "one surface";
  EXPECT_EQ(b.mesh.droppedFaces(), 2 * 24) << "the pole triangles that join two copies";
  EXPECT_TRUE(b.mesh.lostFaces().empty());
  // Exact welding leaves the poles and the seam open.
  Built exact;
  buildAsTheFrontEndsDo(m, 0, exact);
  ASSERT_TRUE(exact.status.ok());
  EXPECT_GT(exact.mesh.boundaryEdges(), 0);
}

TEST(DegenerateSurfaces, WeldingWithinATolerance) {
  const double u = std::numeric_limits<double>::epsilon();
  const std::vector<double> points = {
      1, 2, 3,                      // 0
      1 + 2 * u, 2, 3 - 4 * u,      // 1: a few ulps from 0
      1, 2 + 1e-6, 3,               // 2: 1e-6 away: apart
      5, 5, 5,                      // 3
      5 + 4e-13, 5, 5,              // 4: welded to 3 ...
      5 + 8e-13, 5, 5,              // 5: ... and, through 4, this one (a chain)
      NAN, 0, 0,                    // 6: never welded
  };
  const PointWelding w = weldCoincidentPoints(points, 5e-13);
  EXPECT_EQ(w.representative, (std::vector<std::int64_t>{0, 0, 2, 3, 3, 3, 6}));
  EXPECT_EQ(w.weldedPoints, 3);
  EXPECT_EQ(weldCoincidentPoints(points, 0).weldedPoints, 0);
  // Relative to the box's diagonal, over the finite points only.
  // sides 4, 3 and 2 (and some 1e-12): the diagonal sqrt(29).
  EXPECT_NEAR(absoluteMergeTolerance(points, 1e-10), 1e-10 * std::sqrt(29.0), 1e-20);
  EXPECT_EQ(absoluteMergeTolerance(points, 0), 0);
}

}  // namespace
}  // namespace geodesic
