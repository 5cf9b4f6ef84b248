// Polygons into triangles (geodesic/polygon_triangulation.h): valid
// triangulations of convex, concave and non-planar polygons and of polygons
// with collinear corners, the same triangles wherever the polygon is placed,
// and the fan for the polygons ear clipping refuses.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "geodesic/polygon_triangulation.h"
#include "geodesic/vec3.h"

namespace geodesic {
namespace {

std::vector<double> planar(const std::vector<std::pair<double, double>>& xy) {
  std::vector<double> points;
  for (const auto& p : xy) points.insert(points.end(), {p.first, p.second, 0.0});
  return points;
}

std::vector<std::int64_t> iota(std::size_t n) {
  std::vector<std::int64_t> ids(n);
  std::iota(ids.begin(), ids.end(), std::int64_t{0});
  return ids;
}

Vec3 at(const std::vector<double>& points, std::int64_t id) {
  return {points[3 * id], points[3 * id + 1], points[3 * id + 2]};
}

// The triangles of ear-clipping polygon `ids`, checked to triangulate it:
// n - 2 triangles whose directed edges are the polygon's edges once each and
// diagonals twice (once each way), all wound like the polygon (their normals
// along its normal `normal`), none flat (each at least `minAreaFraction` of
// the total), and their areas summing to the polygon's `area`: so none
// overlaps another or lies outside the polygon.
std::vector<std::int64_t> checkedTriangulation(const std::vector<double>& points,
                                               const std::vector<std::int64_t>& ids, const Vec3& normal,
                                               double area, double minAreaFraction = 0.01) {
  std::vector<std::int64_t> triangles;
  EXPECT_TRUE(earClipPolygon(points.data(), ids.data(), ids.size(), triangles));
  const std::size_t n = ids.size();
  EXPECT_EQ(triangles.size(), 3 * (n - 2));
  std::map<std::pair<std::int64_t, std::int64_t>, int> edges;
  double total = 0.0, smallest = area;
  for (std::size_t t = 0; t < triangles.size(); t += 3) {
    const Vec3 a = at(points, triangles[t]), b = at(points, triangles[t + 1]), c = at(points, triangles[t + 2]);
    const Vec3 twice = cross(b - a, c - a);
    EXPECT_GT(dot(twice, normal), 0.0) << "triangle " << t / 3 << " is wound against the polygon";
    total += 0.5 * norm(twice);
    smallest = std::min(smallest, 0.5 * norm(twice));
    for (int k = 0; k < 3; ++k) ++edges[{triangles[t + k], triangles[t + (k + 1) % 3]}];
  }
  EXPECT_NEAR(total, area, 1e-12 * area);
  EXPECT_GE(smallest, minAreaFraction * area);
  for (std::size_t k = 0; k < n; ++k) {
    const std::pair<std::int64_t, std::int64_t> edge{ids[k], ids[(k + 1) % n]};
    EXPECT_EQ(edges[edge], 1) << "polygon edge " << edge.first << "-" << edge.second;
    edges.erase(edge);
  }
  for (const auto& [edge, count] : edges) {
    EXPECT_EQ(count, 1) << "diagonal " << edge.first << "-" << edge.second;
    EXPECT_EQ(edges.count({edge.second, edge.first}), 1u) << "diagonal " << edge.first << "-" << edge.second;
  }
  return triangles;
}

const Vec3 kUp{0.0, 0.0, 1.0};

TEST(PolygonTriangulation, ConvexHexagon) {
  std::vector<std::pair<double, double>> xy;
  for (int k = 0; k < 6; ++k) xy.emplace_back(std::cos(k * M_PI / 3), std::sin(k * M_PI / 3));
  checkedTriangulation(planar(xy), iota(6), kUp, 1.5 * std::sqrt(3.0), 0.1);
}

TEST(PolygonTriangulation, ConcavePolygonsStayInside) {
  // An L, an arrow whose notch a fan from corner 0 would cross, and a comb
  // of five teeth (many reflex corners).
  checkedTriangulation(planar({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}), iota(6), kUp, 3.0);
  const std::vector<double> arrow = planar({{1, 0.5}, {0, 0}, {3, 0}, {3, 2}, {0, 2}});
  checkedTriangulation(arrow, iota(5), kUp, 6.0 - 1.0);
  std::vector<std::pair<double, double>> comb{{10, 0}, {10, 3}};
  for (int tooth = 4; tooth >= 0; --tooth) {
    comb.insert(comb.end(), {{2.0 * tooth + 1.5, 3}, {2.0 * tooth + 1.5, 1}, {2.0 * tooth + 0.5, 1}});
    if (tooth > 0) comb.emplace_back(2.0 * tooth + 0.5, 3);
  }
  comb.insert(comb.end(), {{0.5, 3}, {0, 3}, {0, 0}});
  std::rotate(comb.begin(), comb.end() - 1, comb.end());  // start at (0, 0)
  // 10 x 3 minus five notches of 1 x 2.
  checkedTriangulation(planar(comb), iota(comb.size()), kUp, 30.0 - 10.0, 0.005);
}

TEST(PolygonTriangulation, CollinearCornersMakeNoFlatTriangle) {
  // A square with the midpoint of every side, and one side split in four:
  // an ear at a straight corner would be a triangle of zero area, which
  // the mesh builder drops (cutting the polygon off its neighbour there).
  checkedTriangulation(planar({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {2, 2}, {1, 2}, {0, 2}, {0, 1}}), iota(8), kUp,
                       4.0, 0.1);
  checkedTriangulation(planar({{0, 0}, {0.25, 0}, {0.5, 0}, {0.75, 0}, {1, 0}, {1, 1}, {0, 1}}), iota(7), kUp,
                       1.0, 0.05);
}

TEST(PolygonTriangulation, RandomStarShapedPolygons) {
  // Simple polygons of 4 to 60 corners at random angles and radii around
  // the origin, which they enclose (many reflex corners): every one is
  // clipped into a valid triangulation.
  std::mt19937 random(27);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = 4 + trial % 57;
    // Gaps between successive angles below pi: the origin sees every edge.
    std::vector<std::pair<double, double>> xy;
    for (std::size_t k = 0; k < n; ++k) {
      const double a = 2.0 * M_PI * (static_cast<double>(k) + 0.8 * unit(random)) / static_cast<double>(n);
      const double r = 0.3 + 0.7 * unit(random);
      xy.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    double area = 0.0;  // shoelace
    for (std::size_t k = 0; k < n; ++k) {
      area += xy[k].first * xy[(k + 1) % n].second - xy[(k + 1) % n].first * xy[k].second;
    }
    SCOPED_TRACE("trial " + std::to_string(trial));
    checkedTriangulation(planar(xy), iota(n), kUp, 0.5 * area, 0.0);
  }
}

TEST(PolygonTriangulation, NonPlanarQuadTakesItsBetterDiagonal) {
  // A kite bent along its long diagonal 0-2: the short diagonal 1-3 makes
  // the better triangles, as a planar kite's would.
  const std::vector<double> kite{-2, 0, 0.3, 0, -0.5, 0, 2, 0, 0.3, 0, 0.5, 0};
  const std::vector<std::int64_t> ids = iota(4);
  std::vector<std::int64_t> triangles;
  ASSERT_TRUE(earClipPolygon(kite.data(), ids.data(), 4, triangles));
  EXPECT_EQ(triangles, (std::vector<std::int64_t>{3, 0, 1, 2, 3, 1}));
  // Numbered from another corner, the same diagonal (a fan from the first
  // corner would take 0-2 here).
  const std::vector<std::int64_t> renumbered{1, 2, 3, 0};
  triangles.clear();
  ASSERT_TRUE(earClipPolygon(kite.data(), renumbered.data(), 4, triangles));
  EXPECT_EQ(triangles, (std::vector<std::int64_t>{1, 2, 3, 0, 1, 3}));
}

TEST(PolygonTriangulation, TheSameTrianglesWhereverThePolygonIs) {
  // A square (both diagonals tie) and an irregular pentagon, in the xy plane
  // and rotated and moved far off: the same triangles, corner for corner.
  const std::vector<std::vector<std::pair<double, double>>> shapes{
      {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, {{0, 0}, {3, 0.2}, {3.5, 2}, {1.2, 3}, {-0.4, 1.6}}};
  const Vec3 axis = Vec3{1.0, 2.0, 3.0} / std::sqrt(14.0);
  const double angle = 0.7;
  for (const auto& shape : shapes) {
    const std::vector<double> flat = planar(shape);
    std::vector<double> moved;
    for (std::size_t i = 0; i < shape.size(); ++i) {
      const Vec3 p = at(flat, static_cast<std::int64_t>(i));
      // Rodrigues' rotation, then a translation.
      const Vec3 r = p * std::cos(angle) + cross(axis, p) * std::sin(angle) +
                     axis * (dot(axis, p) * (1.0 - std::cos(angle))) + Vec3{1e3, -2e3, 5e2};
      moved.insert(moved.end(), {r.x, r.y, r.z});
    }
    const std::vector<std::int64_t> ids = iota(shape.size());
    std::vector<std::int64_t> inPlane, rotated, again;
    ASSERT_TRUE(earClipPolygon(flat.data(), ids.data(), ids.size(), inPlane));
    ASSERT_TRUE(earClipPolygon(moved.data(), ids.data(), ids.size(), rotated));
    ASSERT_TRUE(earClipPolygon(moved.data(), ids.data(), ids.size(), again));
    EXPECT_EQ(inPlane, rotated);
    EXPECT_EQ(rotated, again);
  }
  // The square's tie goes to the first corner: the ear at corner 0, (3, 0, 1),
  // then what is left, (2, 3, 1).
  const std::vector<double> square = planar(shapes[0]);
  const std::vector<std::int64_t> ids = iota(4);
  std::vector<std::int64_t> triangles;
  ASSERT_TRUE(earClipPolygon(square.data(), ids.data(), 4, triangles));
  EXPECT_EQ(triangles, (std::vector<std::int64_t>{3, 0, 1, 2, 3, 1}));
}

TEST(PolygonTriangulation, RefusesPolygonsWithoutAnArea) {
  // A bow tie (its two lobes cancel in the Newell normal) and corners on one
  // line: no ear clipping; triangulatePolygons fans and counts them.
  const std::vector<double> bowTie = planar({{0, 0}, {1, 1}, {1, 0}, {0, 1}});
  const std::vector<double> line = planar({{0, 0}, {1, 0}, {2, 0}, {3, 0}});
  const std::vector<std::int64_t> ids = iota(4);
  std::vector<std::int64_t> triangles;
  EXPECT_FALSE(earClipPolygon(bowTie.data(), ids.data(), 4, triangles));
  EXPECT_FALSE(earClipPolygon(line.data(), ids.data(), 4, triangles));
  EXPECT_TRUE(triangles.empty());
}

TEST(PolygonTriangulation, RefusesAPolygonWithNoEar) {
  // Self-intersecting, with an area (6 in the Newell plane), where every
  // convex corner's triangle holds another corner (found by a random search
  // on a 5 x 5 grid).
  const std::vector<double> points = planar({{2, 2}, {4, 0}, {3, 4}, {0, 0}, {2, 1}, {4, 2}});
  const std::vector<std::int64_t> ids = iota(6);
  std::vector<std::int64_t> triangles{7, 7, 7};
  EXPECT_FALSE(earClipPolygon(points.data(), ids.data(), 6, triangles));
  EXPECT_EQ(triangles, (std::vector<std::int64_t>{7, 7, 7}));  // nothing appended
}

TEST(PolygonTriangulation, CellArrayOfMixedPolygons) {
  // Points: a unit square 0-3, a bow tie 4-7, a pentagon 8-12.
  std::vector<double> points = planar({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}, {1, 1}, {1, 0}, {0, 1},
                                       {0, 0}, {2, 0}, {2, 1}, {1, 2}, {0, 1}});
  // A triangle, a two-point cell, the square, the bow tie, the pentagon and
  // a quad naming point 99, which does not exist.
  const std::vector<std::int64_t> connectivity{0, 1, 2, 0, 1, 0, 1, 2, 3, 4, 5, 6, 7,
                                               8, 9, 10, 11, 12, 0, 1, 99, 3};
  const std::vector<std::int64_t> offsets{0, 3, 5, 9, 13, 18, 22};
  const PolygonTriangles out =
      triangulatePolygons(points.data(), 13, offsets.data(), offsets.size() - 1, connectivity.data());
  EXPECT_EQ(out.skipped, 1);
  EXPECT_EQ(out.fanned, 1);  // the bow tie; the quad with point 99 is fanned, not counted
  EXPECT_EQ(out.polygon, (std::vector<std::int64_t>{0, 2, 2, 3, 3, 4, 4, 4, 5, 5}));
  ASSERT_EQ(out.triangles.size(), 30u);
  EXPECT_EQ(std::vector<std::int64_t>(out.triangles.begin(), out.triangles.begin() + 3),
            (std::vector<std::int64_t>{0, 1, 2}));
  EXPECT_EQ(std::vector<std::int64_t>(out.triangles.begin() + 9, out.triangles.begin() + 15),
            (std::vector<std::int64_t>{4, 5, 6, 4, 6, 7}));  // the bow tie's fan
  EXPECT_EQ(std::vector<std::int64_t>(out.triangles.end() - 6, out.triangles.end()),
            (std::vector<std::int64_t>{0, 1, 99, 0, 99, 3}));
}

}  // namespace
}  // namespace geodesic
