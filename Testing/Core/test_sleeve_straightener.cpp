// The run straightener's reuse of earlier unfoldings (sleeve_straightener.h):
// a run straightened with the records of an earlier straightening of an
// overlapping strip gives what it gives from the mesh alone, to rounding. The
// strips are random walks over the faces of curved and flat meshes whose faces
// are oriented at random (so that a reused stretch can lie mirrored in the new
// plane), and they wind around vertices (so that one vertex has several
// unfolded copies in a strip).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "geodesic/surface_point.h"
#include "geodesic/triangle_mesh.h"
#include "sleeve_straightener.h"
#include "test_meshes.h"

namespace geodesic {
namespace {

using testing::MeshArrays;

// `m` with the corner order of about half of its faces reversed.
MeshArrays randomlyOriented(MeshArrays m, unsigned seed) {
  testing::Random random(seed);
  for (int f = 0; f < m.numFaces(); ++f) {
    if (random.uniform() < 0.5) std::swap(m.triangles[3 * f + 1], m.triangles[3 * f + 2]);
  }
  return m;
}

struct Strip {
  std::vector<int> faces;  // F_0 .. F_k
  std::vector<int> edges;  // E_1 .. E_k, E_i between F_{i-1} and F_i
};

// A walk of up to `length` steps from a random face, each step leaving the
// face through an edge it did not enter by, at random.
Strip randomStrip(const TriangleMesh& mesh, int length, testing::Random& random) {
  Strip strip;
  int face = static_cast<int>(random.uniform() * mesh.numFaces());
  int entered = TriangleMesh::kNone;
  strip.faces.push_back(face);
  for (int step = 0; step < length; ++step) {
    int choices[3], n = 0;
    for (int k = 0; k < 3; ++k) {
      const int e = mesh.faceEdge(face, k);
      if (e != entered && mesh.faceAcross(face, k) != TriangleMesh::kNone) choices[n++] = k;
    }
    if (n == 0) break;
    const int k = choices[static_cast<int>(random.uniform() * n) % n];
    entered = mesh.faceEdge(face, k);
    face = mesh.faceAcross(face, k);
    strip.edges.push_back(entered);
    strip.faces.push_back(face);
  }
  return strip;
}

SurfacePoint centroidOf(int f) { return SurfacePoint::inFace(f, 1.0 / 3, 1.0 / 3, 1.0 / 3); }

struct Counts {
  int compared = 0;
  int pointsCompared = 0;
};

std::vector<Vec3> polyline(const TriangleMesh& mesh, const SurfacePoint& s,
                           const std::vector<SurfacePoint>& interior, const SurfacePoint& t) {
  std::vector<Vec3> out{positionOf(mesh, s)};
  for (const SurfacePoint& p : interior) out.push_back(positionOf(mesh, p));
  out.push_back(positionOf(mesh, t));
  return out;
}

double distanceToPolyline(const Vec3& p, const std::vector<Vec3>& line) {
  double best = distance(p, line[0]);
  for (std::size_t i = 1; i < line.size(); ++i) {
    const Vec3 d = line[i] - line[i - 1];
    const double dd = dot(d, d);
    const double u = dd > 0 ? std::min(1.0, std::max(0.0, dot(p - line[i - 1], d) / dd)) : 0.0;
    best = std::min(best, distance(p, line[i - 1] + d * u));
  }
  return best;
}

// Straightens the walk from F_0's centroid to F_k's with records kept, then
// the part of it from F_m's centroid with those records and with none, and
// compares; then once more from F_n (n > m), with the records of the second.
void checkReuse(const TriangleMesh& mesh, const Strip& strip, testing::Random& random,
                Counts& counts) {
  const int k = static_cast<int>(strip.edges.size());
  if (k < 6) return;
  SleeveStraightener reusing(mesh);
  std::vector<SurfacePoint> out;
  std::vector<int> outRecords;
  // A straightening's records are numbered from the count before it, by portal.
  int base = static_cast<int>(reusing.recordCount());
  if (!reusing.straighten(centroidOf(strip.faces[0]), strip.edges, centroidOf(strip.faces[k]),
                          out, nullptr, &outRecords)) {
    return;  // a strip the unfolding refuses (it turned back on itself)
  }
  ASSERT_EQ(out.size(), outRecords.size());
  // The record of each edge's crossing, or kNone where the result passed a
  // vertex there.
  std::vector<int> records(k, TriangleMesh::kNone);
  for (std::size_t j = 0; j < out.size(); ++j) {
    if (outRecords[j] == TriangleMesh::kNone) continue;
    const int i = outRecords[j] - base;
    ASSERT_TRUE(i >= 0 && i < k);
    ASSERT_EQ(strip.edges[i], out[j].id);
    records[i] = outRecords[j];
  }
  int from = 1 + static_cast<int>(random.uniform() * (k - 4));
  for (int round = 0; round < 2 && from < k - 1; ++round) {
    const std::vector<int> edges(strip.edges.begin() + from, strip.edges.end());
    const std::vector<int> subRecords(records.begin() + from, records.end());
    const SurfacePoint s = centroidOf(strip.faces[from]), t = centroidOf(strip.faces[k]);
    SleeveStraightener fresh(mesh);
    std::vector<SurfacePoint> expected, got;
    std::vector<int> gotRecords;
    base = static_cast<int>(reusing.recordCount());
    const bool expectedOk = fresh.straighten(s, edges, t, expected);
    const bool gotOk = reusing.straighten(s, edges, t, got, subRecords.data(), &gotRecords);
    ASSERT_EQ(expectedOk, gotOk);
    if (!gotOk) return;
    EXPECT_NEAR(reusing.straightLength(), fresh.straightLength(), 1e-12 * fresh.straightLength());
    // The same polyline. Where it runs along an edge or through a vertex, the
    // two unfoldings' rounding can name it differently (a point on an edge
    // between that edge's two ends, or not), so the polylines are compared in
    // space: every point of each lies on the other.
    const std::vector<Vec3> a = polyline(mesh, s, expected, t), b = polyline(mesh, s, got, t);
    const double tolerance = 1e-10 * fresh.straightLength();
    for (const Vec3& p : a) ASSERT_LT(distanceToPolyline(p, b), tolerance);
    for (const Vec3& p : b) ASSERT_LT(distanceToPolyline(p, a), tolerance);
    counts.pointsCompared += static_cast<int>(got.size());
    // The unfolded length of its own result, one point per edge when that
    // passes no vertex, is the straight length.
    if (got.size() == edges.size()) {
      EXPECT_NEAR(reusing.unfoldedLength(got.data()), fresh.straightLength(),
                  1e-12 * fresh.straightLength());
    }
    ++counts.compared;
    // The next round reuses this round's records.
    std::vector<int> next(k, TriangleMesh::kNone);
    for (std::size_t j = 0; j < got.size(); ++j) {
      if (gotRecords[j] == TriangleMesh::kNone) continue;
      const int i = gotRecords[j] - base;
      ASSERT_TRUE(i >= 0 && i < static_cast<int>(edges.size()));
      ASSERT_EQ(edges[i], got[j].id);
      next[from + i] = gotRecords[j];
    }
    records.swap(next);
    from += 1 + static_cast<int>(random.uniform() * 3);
  }
}

void checkMesh(const MeshArrays& arrays, int strips, int length, unsigned seed) {
  const testing::BuiltMesh built(arrays);
  testing::Random random(seed);
  Counts counts;
  for (int i = 0; i < strips; ++i) {
    const Strip strip = randomStrip(built.mesh, length, random);
    checkReuse(built.mesh, strip, random, counts);
    if (::testing::Test::HasFatalFailure()) return;
  }
  // Most walks make a strip the unfolding takes, and most results cross edges.
  EXPECT_GT(counts.compared, strips / 2);
  EXPECT_GT(counts.pointsCompared, counts.compared * 3);
}

TEST(SleeveRecords, ReusedOnAPlaneOfRandomlyOrientedFaces) {
  checkMesh(randomlyOriented(testing::planeWithRandomInteriorVertices(24, 3), 5), 400, 40, 11);
}

TEST(SleeveRecords, ReusedOnACone) {
  // Walks around the apex unfold one vertex several times.
  checkMesh(randomlyOriented(testing::cone(1.0, 1.5, 9, 6), 7), 400, 60, 12);
}

TEST(SleeveRecords, ReusedOnAnIcosphere) {
  checkMesh(randomlyOriented(testing::icosphere(3), 9), 400, 60, 13);
}

}  // namespace
}  // namespace geodesic
