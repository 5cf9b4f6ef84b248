// The stress family of issue 27 (degenerate_meshes.h) through the front
// ends' steps (welding with the default MergeTolerance, buildFrontEndMesh,
// vertex ids by their representative), checked against bounds computed on
// the input's own triangles (input_surface_bounds.h): on 2,769 random
// vertex pairs, no path is longer than the input's edge-graph path (678
// were before), no certified path is longer than the Steiner-graph bound,
// and no vertex whose triangles exist is refused as unused. A UV sphere whose pole
// triangles were dropped (cut open at the poles) gave paths up to 4.7 times
// PyVista's edge path, all certified.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>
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

// The global-mode path between input points `from` and `to` of `b`. It must
// not be certified longer than `shorter`, the length of a path the input's
// surface has; if it is not certified, the mesh must list what it left out.
void expectNoFalseCertificate(const Built& b, std::int64_t from, std::int64_t to, double shorter) {
  GeodesicSolver solver(b.mesh);
  std::vector<SurfacePoint> stops;
  ASSERT_TRUE(
      addVertexWaypoint(b.mesh, from, "StartVertex", stops, b.welding.representative[from]).ok());
  ASSERT_TRUE(addVertexWaypoint(b.mesh, to, "EndVertex", stops, b.welding.representative[to]).ok());
  GeodesicOptions global;
  global.global = true;
  const GeodesicResult r = solver.computePath(stops, global);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  if (r.globallyShortest) {
    EXPECT_LE(r.length, shorter * (1 + 1e-9))
        << "certified globally shortest, but the input's surface has a shorter path";
  } else {
    EXPECT_FALSE(b.mesh.lostFaces().empty());
  }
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
  for (int s = 0; s < 12; ++s) {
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
  EXPECT_GT(counts.pairs, 2000);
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

// Unwelded, the pole is a hole fringed by needles the mesh cannot keep: a
// path across it bends around them, which over the input's surface (where the
// needles join the copies) it need not; it is then not called locally
// shortest either. Welded, it crosses the pole, locally shortest.
TEST(DegenerateSurfaces, APathAroundTrianglesTheMeshCouldNotKeepIsNotCalledLocallyShortest) {
  const MeshArrays m = testing::uvSphereWithCopiedPoles(24, 12, 4, true, 5);
  const std::int64_t a = 25 + 3, b = 25 + 15;  // ring 1, on either side of the north pole
  for (double tolerance : {0.0, kDefaultMergeTolerance}) {
    Built built;
    buildAsTheFrontEndsDo(m, tolerance, built);
    ASSERT_TRUE(built.status.ok());
    std::vector<SurfacePoint> stops;
    ASSERT_TRUE(addVertexWaypoint(built.mesh, a, "StartVertex", stops).ok());
    ASSERT_TRUE(addVertexWaypoint(built.mesh, b, "EndVertex", stops).ok());
    GeodesicSolver solver(built.mesh);
    const GeodesicResult r = solver.computePath(stops);
    ASSERT_TRUE(r.status.ok());
    if (tolerance == 0) {
      EXPECT_FALSE(built.mesh.lostFaces().empty());
      EXPECT_FALSE(r.locallyShortest);
      EXPECT_NE(r.notShortestReason.find("could not be kept as a connection"), std::string::npos)
          << r.notShortestReason;
    } else {
      EXPECT_TRUE(r.locallyShortest) << r.notShortestReason;
      // Over the pole: two arcs of the 24-gon's circumscribed band, at most
      // the great-circle arc through the pole's copies.
      EXPECT_LT(r.length, 2 * M_PI / 12 * 2 + 1e-9);
    }
  }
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

// Against all pairs: points with copies up to 1.5 tolerances away, many of
// them next to the borders of the grid's columns (multiples of 64
// tolerances), where a pair lies in two columns.
TEST(DegenerateSurfaces, WeldingWithinAToleranceFindsEveryPair) {
  const double tolerance = 1e-3;
  testing::Random random(8);
  std::vector<double> points;
  for (int base = 0; base < 400; ++base) {
    double x[3];
    for (double& c : x) {
      c = random.uniform(-2, 2);
      // Half the points on a column border in x or y (z has none).
      if (&c != &x[2] && random.uniform() < 0.5) c = std::round(c / (64 * tolerance)) * 64 * tolerance;
    }
    const int copies = static_cast<int>(random.uniform() * 4);
    for (int k = 0; k <= copies; ++k) {
      for (double c : x) points.push_back(c + (k ? random.uniform(-0.87, 0.87) * tolerance : 0));
    }
  }
  const std::size_t n = points.size() / 3;
  std::vector<std::int64_t> parent(n);
  for (std::size_t i = 0; i < n; ++i) parent[i] = static_cast<std::int64_t>(i);
  std::function<std::int64_t(std::int64_t)> root = [&](std::int64_t v) {
    return parent[v] == v ? v : parent[v] = root(parent[v]);
  };
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      const Vec3 a(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
      const Vec3 b(points[3 * j], points[3 * j + 1], points[3 * j + 2]);
      if (norm2(a - b) > tolerance * tolerance) continue;
      const std::int64_t ra = root(i), rb = root(j);
      if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
    }
  }
  std::int64_t welded = 0;
  for (std::size_t i = 0; i < n; ++i) welded += root(i) != static_cast<std::int64_t>(i);
  const PointWelding w = weldCoincidentPoints(points, tolerance);
  EXPECT_GT(welded, 300);
  EXPECT_EQ(w.weldedPoints, welded);
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(w.representative[i], root(i)) << i;
}

// Many exact copies of one point (unused points all left at the origin, a
// region collapsed by a decimation): each copy has the same partners, so
// welding them is linear, as exact welding is, not a scan of all the
// copies from each (50,000 copies took 7 s).
TEST(DegenerateSurfaces, WeldingManyCopiesOfAPointIsLinear) {
  const int copies = 50000;
  std::vector<double> points;
  for (int i = 0; i < copies; ++i) points.insert(points.end(), {0.0, 0.0, 0.0});
  points.insert(points.end(), {1e-13, 0.0, 0.0});  // within the tolerance: welded
  points.insert(points.end(), {1.0, 1.0, 1.0});    // apart
  const auto t0 = std::chrono::steady_clock::now();
  const PointWelding w = weldCoincidentPoints(points, absoluteMergeTolerance(points, 1e-10));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(w.weldedPoints, copies);
  EXPECT_EQ(w.representative[copies - 1], 0);
  EXPECT_EQ(w.representative[copies], 0);
  EXPECT_EQ(w.representative[copies + 1], copies + 1);
  EXPECT_LT(seconds, 1.0);
}

// A flat triangle whose long edge is, on the face side, a chain of collinear
// edges (a face fanned at a point of the segment) is dropped as "replaced by
// its edges" although no face holds its edges: the faces on the two sides of
// the segment stay apart, nothing is listed in lostFaces(), and a path that
// detours around the cut is certified globally shortest. Found by the stress
// harness (a T-junction chain on a grid diagonal, seed 200603), minimized.
// The unit square ABCD, its diagonal AC; the lower triangle ABC fanned from
// B at P (0.5) and R (0.7) on AC, the upper ACD fanned from D at Q (0.85);
// the flat triangle (C, Q, P) joins the two sides along P..C. Over the
// input's surface P -> Q is the segment along the diagonal (0.35 sqrt 2).
TEST(DegenerateSurfaces, FlatTriangleOverAChainOfEdgesIsNotDroppedSilently) {
  const std::vector<double> points = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0,
                                      0.5, 0.5, 0, 0.7, 0.7, 0, 0.85, 0.85, 0};
  enum : std::int64_t { A, B, C, D, P, R, Q };
  const std::vector<std::int64_t> triangles = {A, B, P, P, B, R, R, B, C,  // lower, fanned
                                               A, Q, D, Q, C, D,           // upper, fanned
                                               C, Q, P};                   // flat
  Built b;
  buildAsTheFrontEndsDo({points, triangles}, 0, b);
  ASSERT_TRUE(b.status.ok()) << b.status.message;
  // Either the path is the input's shortest, or the certificate is withheld
  // (and the flat triangle is reported as not kept).
  expectNoFalseCertificate(b, P, Q, 0.35 * std::sqrt(2.0));  // along the flat triangle
}

// The same defect the other way round: the face edge on the flat triangles'
// line holds the cluster's corners (it is longer than any edge of the
// cluster), so it is not split, and the flat triangles' edge E-C, on no face,
// is lost without a word. Minimized from the stress harness (a corner moved
// onto a cap's line, seed 301367: certified 0.69, the input's edge path 0.45).
// On the line y = 0: S (0), Q (0.35), C (0.66), E (1); below it the face
// (Z, C, S), above it (S, E, W); flat triangles (E, Q, C) and (Q, S, C).
TEST(DegenerateSurfaces, FlatTrianglesInsideALongerFaceEdgeAreNotDroppedSilently) {
  const std::vector<double> points = {0, 0, 0, 0.35, 0, 0, 0.66, 0, 0, 1, 0, 0, 0.2, -1, 0, 0.5, 1, 0};
  enum : std::int64_t { S, Q, C, E, Z, W };
  const std::vector<std::int64_t> triangles = {Z, C, S, S, E, W, E, Q, C, Q, S, C};
  Built b;
  buildAsTheFrontEndsDo({points, triangles}, 0, b);
  ASSERT_TRUE(b.status.ok()) << b.status.message;
  expectNoFalseCertificate(b, E, C, 0.34);  // E to C on the segment
}

// The stress family's own generator, one of its members at unit scale
// with the default MergeTolerance: a path from a face point to point 3 is
// certified at 1.12669, while a path in the Steiner graph on the input's
// triangles (perEdge 4, the face point joined to its input triangle's
// nodes) has 1.10554 (no lost face, no non-manifold edge; 12 flat
// triangles replaced by their edges). Found by the stress harness.
TEST(DegenerateSurfaces, PlaneWithDefectsMemberKeepsTheSteinerBound) {
  const MeshArrays m = testing::planeWithDefects(3, 20, 407077);
  Built b;
  buildAsTheFrontEndsDo(m, kDefaultMergeTolerance, b);
  ASSERT_TRUE(b.status.ok()) << b.status.message;
  GeodesicSolver solver(b.mesh);
  std::vector<SurfacePoint> stops;
  const double start[3] = {0.0033405462313798795, 0.17012818912335106, 0};
  ASSERT_TRUE(addCoordinateWaypoint(solver, start, "StartPoint", stops).ok());
  ASSERT_TRUE(addVertexWaypoint(b.mesh, 3, "EndVertex", stops, b.welding.representative[3]).ok());
  GeodesicOptions global;
  global.global = true;
  const GeodesicResult r = solver.computePath(stops, global);
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  const double steinerBound = 1.1055448227680811;
  if (r.globallyShortest) EXPECT_LE(r.length, steinerBound * (1 + 1e-9));
}

// A mesh 7.7e3 times its size from the origin (coordinates near 1.05e11,
// rounded to 1.5e-5), with caps at 1e-14 of an edge: which corner of a flat
// triangle lies on which edge is rounding noise there. Resolved anyway, its
// split faces made the Edges start certify 9494932.36 where the straight
// 9322614.63 exists (found by the stress harness, seed 709698, with
// MergeTolerance 0). Every start must now agree on whatever it certifies.
TEST(DegenerateSurfaces, FlatTrianglesBelowTheCoordinatesRoundingAreNotResolved) {
  std::istringstream in(R"(101 172
104998050904.01498 104998050904.01498 104998050904.01498
104999753952.90601 104998050904.01498 104998050904.01498
105001457001.79703 104998050904.01498 104998050904.01498
105003160050.68805 104998050904.01498 104998050904.01498
105004863099.57907 104998050904.01498 104998050904.01498
105006566148.47009 104998050904.01498 104998050904.01498
105008269197.36111 104998050904.01498 104998050904.01498
105009972246.25212 104998050904.01498 104998050904.01498
105011675295.14314 104998050904.01498 104998050904.01498
104998050904.01498 104999753952.90601 104998050904.01498
104999753952.90601 104999753952.90601 104998050904.01498
105001457001.79703 104999753952.90601 104998050904.01498
105003160050.68805 104999753952.90601 104998050904.01498
105004863099.57907 104999753952.90601 104998050904.01498
105006566148.47009 104999753952.90601 104998050904.01498
105008269197.36111 104999753952.90601 104998050904.01498
105009972246.25212 104999753952.90601 104998050904.01498
105011675295.14314 104999753952.90601 104998050904.01498
104998050904.01498 105001457001.79703 104998050904.01498
104999753952.90601 105001457001.79703 104998050904.01498
105001457001.79703 105001457001.79703 104998050904.01498
105003160050.68805 105001457001.79703 104998050904.01498
105004863099.57907 105001457001.79703 104998050904.01498
105006566148.47009 105001457001.79703 104998050904.01498
105008269197.36111 105001457001.79703 104998050904.01498
105009972246.25212 105001457001.79703 104998050904.01498
105011675295.14314 105001457001.79703 104998050904.01498
104998050904.01498 105003160050.68805 104998050904.01498
104999753952.90601 105003160050.68805 104998050904.01498
105001457001.79703 105003160050.68805 104998050904.01498
105003160050.68805 105003160050.68805 104998050904.01498
105004863099.57907 105003160050.68805 104998050904.01498
105006566148.47009 105003160050.68805 104998050904.01498
105008269197.36111 105003160050.68805 104998050904.01498
105009972246.25212 105003160050.68805 104998050904.01498
105011675295.14314 105003160050.68805 104998050904.01498
104998050904.01498 105004863099.57907 104998050904.01498
104999753952.90601 105004863099.57907 104998050904.01498
105001457001.79703 105004863099.57907 104998050904.01498
105003160050.68805 105004863099.57907 104998050904.01498
105004863099.57907 105004863099.57907 104998050904.01498
105006566148.47009 105004863099.57907 104998050904.01498
105008269197.36111 105004863099.57907 104998050904.01498
105009972246.25212 105004863099.57907 104998050904.01498
105011675295.14314 105004863099.57907 104998050904.01498
104998050904.01498 105006566148.47009 104998050904.01498
104999753952.90601 105006566148.47009 104998050904.01498
105001457001.79703 105006566148.47009 104998050904.01498
105003160050.68805 105006566148.47009 104998050904.01498
105004863099.57907 105006566148.47009 104998050904.01498
105006566148.47009 105006566148.47009 104998050904.01498
105008269197.36111 105006566148.47009 104998050904.01498
105009972246.25212 105006566148.47009 104998050904.01498
105011675295.14314 105006566148.47009 104998050904.01498
104998050904.01498 105008269197.36111 104998050904.01498
104999753952.90601 105008269197.36111 104998050904.01498
105001457001.79703 105008269197.36111 104998050904.01498
105003160050.68805 105008269197.36111 104998050904.01498
105004863099.57907 105008269197.36111 104998050904.01498
105006566148.47009 105008269197.36111 104998050904.01498
105008269197.36111 105008269197.36111 104998050904.01498
105009972246.25212 105008269197.36111 104998050904.01498
105011675295.14314 105008269197.36111 104998050904.01498
104998050904.01498 105009972246.25212 104998050904.01498
104999753952.90601 105009972246.25212 104998050904.01498
105001457001.79703 105009972246.25212 104998050904.01498
105003160050.68805 105009972246.25212 104998050904.01498
105004863099.57907 105009972246.25212 104998050904.01498
105006566148.47009 105009972246.25212 104998050904.01498
105008269197.36111 105009972246.25212 104998050904.01498
105009972246.25212 105009972246.25212 104998050904.01498
105011675295.14314 105009972246.25212 104998050904.01498
104998050904.01498 105011675295.14314 104998050904.01498
104999753952.90601 105011675295.14314 104998050904.01498
105001457001.79703 105011675295.14314 104998050904.01498
105003160050.68805 105011675295.14314 104998050904.01498
105004863099.57907 105011675295.14314 104998050904.01498
105006566148.47009 105011675295.14314 104998050904.01498
105008269197.36111 105011675295.14314 104998050904.01498
105009972246.25212 105011675295.14314 104998050904.01498
105011675295.14314 105011675295.14314 104998050904.01498
105008269197.36111 105003160050.68805 104998050904.01498
105009972246.25214 105000987571.05382 104998050904.01498
105009972246.25215 105000987571.05383 104998050904.01498
105009972246.31108 105000987571.07007 104998050904.01498
105007627622.13986 104999753952.90601 104998050904.01498
105005860755.29802 105003160050.68805 104998050904.01498
105005860755.29802 105003160050.68805 104998050904.01498
105007568979.29962 105002459832.62657 104998050904.01498
105013184804.46239 105009972246.25212 104998050904.01498
105009972246.25212 104999753952.90601 104998050904.01498
104999753952.90601 105010791010.55994 104998050904.01498
105010815005.82903 105001457001.79703 104998050904.01498
105010815005.82903 105001457001.79703 104998050904.01498
105002397055.79501 105004863099.57907 104998050904.01498
105006169134.50262 105006566148.47009 104998050904.01498
105006169134.5033 105006566148.47296 104998050904.01498
105006169134.52359 105006566148.56003 104998050904.01498
105007957981.1998 105006877364.63139 104998050904.01498
105001457001.79703 105007733739.83319 104998050904.01498
105006940456.59889 105001457001.79703 104998050904.01498
0 1 10
0 10 9
1 2 11
1 11 10
2 3 11
3 12 11
3 4 12
4 13 12
4 5 14
4 14 13
5 6 14
15 14 85
6 7 15
7 16 15
7 8 17
7 17 16
9 10 19
9 19 18
10 11 19
11 20 19
11 12 20
12 21 20
12 13 21
13 22 21
13 14 22
14 23 22
14 15 23
24 100 15
15 16 24
16 25 24
16 17 26
25 16 82
18 19 27
19 28 27
19 20 28
20 29 28
20 21 29
21 30 29
21 22 30
22 31 30
22 23 32
22 32 31
33 23 88
23 33 32
24 25 33
25 34 33
25 26 35
25 35 34
27 28 37
27 37 36
28 29 37
29 38 37
29 30 38
39 94 30
30 31 39
31 40 39
31 32 86
31 41 40
32 81 41
33 42 41
33 34 43
33 43 42
34 35 43
35 44 43
36 37 46
36 46 45
37 38 47
37 47 46
38 39 48
38 48 47
39 40 49
39 49 48
40 41 50
40 50 49
41 42 51
41 51 50
42 43 51
43 52 51
43 44 53
43 53 52
45 46 54
46 55 54
47 99 46
46 56 55
47 48 57
47 57 56
48 49 58
48 58 57
49 50 95
49 59 58
51 98 50
51 60 59
51 52 60
52 61 60
52 53 61
53 62 61
54 55 63
55 64 63
55 56 64
56 65 64
56 57 65
57 66 65
57 58 66
58 67 66
58 59 67
59 68 67
59 60 69
59 69 68
60 61 69
61 70 69
61 62 71
61 71 70
63 64 72
64 73 72
64 65 74
73 91 74
65 66 74
66 75 74
66 67 75
67 76 75
67 68 76
68 77 76
68 69 77
69 78 77
69 70 78
70 79 78
70 71 80
70 80 79
33 81 41
81 33 32
25 82 83
82 16 83
25 83 84
83 16 84
26 25 92
84 90 26
38 37 29
37 38 29
15 85 6
85 14 6
31 86 87
86 32 87
31 87 41
87 32 41
33 88 24
88 23 24
70 71 89
16 90 26
90 16 84
91 64 74
73 64 91
26 92 93
92 25 93
26 93 84
93 25 84
94 38 30
39 38 94
49 95 96
95 50 96
49 96 97
96 50 97
49 97 59
97 50 59
98 59 50
51 59 98
41 40 50
40 50 41
17 8 7
99 56 46
47 56 99
100 23 15
24 23 100)");
  int nv = 0, nf = 0;
  in >> nv >> nf;
  std::vector<double> points(3 * nv);
  for (double& x : points) in >> x;
  std::vector<std::int64_t> triangles(3 * nf);
  for (std::int64_t& v : triangles) in >> v;
  Built b;
  buildAsTheFrontEndsDo({points, triangles}, 0, b);
  ASSERT_TRUE(b.status.ok()) << b.status.message;
  GeodesicSolver solver(b.mesh);
  // The start the harness drew: mesh edge 98 at 0.94 as the mesh was built
  // when the flat triangles were resolved (the numbering follows the build;
  // a point elsewhere now, where the starts must agree as well).
  ASSERT_GT(b.mesh.numEdges(), 98);
  const SurfacePoint from = SurfacePoint::onEdge(98, 0.94088694006082219);
  std::vector<SurfacePoint> stops = {from};
  ASSERT_TRUE(addVertexWaypoint(b.mesh, 77, "EndVertex", stops, b.welding.representative[77]).ok());
  std::vector<double> certified;
  for (StartPath start : {StartPath::Edges, StartPath::AcrossFaces, StartPath::BestOfBoth}) {
    GeodesicOptions global;
    global.global = true;
    global.start = start;
    global.flipStarts = false;
    const GeodesicResult r = solver.computePath(stops, global);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    if (r.globallyShortest) certified.push_back(r.length);
  }
  for (double length : certified) EXPECT_NEAR(length, certified.front(), 1e-9 * length);
}

}  // namespace
}  // namespace geodesic
