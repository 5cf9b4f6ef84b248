#include "geodesic/point_welding.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "union_find.h"

namespace geodesic {
namespace {

bool isFinitePoint(const double* x) {
  return std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
}

// Exact coincidence: sort the finite points lexicographically (NaN would
// break the ordering); equal runs are the coincident groups, and a stable
// sort keeps each run in index order, so its first element is the smallest
// index.
void weldExactly(const std::vector<double>& points, PointWelding& welding) {
  const std::int64_t n = static_cast<std::int64_t>(welding.representative.size());
  std::vector<std::int64_t> order;
  order.reserve(static_cast<std::size_t>(n));
  for (std::int64_t i = 0; i < n; ++i) {
    if (isFinitePoint(&points[3 * i])) order.push_back(i);
  }
  auto less = [&points](std::int64_t a, std::int64_t b) {
    const double* x = &points[3 * a];
    const double* y = &points[3 * b];
    if (x[0] != y[0]) return x[0] < y[0];
    if (x[1] != y[1]) return x[1] < y[1];
    return x[2] < y[2];
  };
  std::stable_sort(order.begin(), order.end(), less);
  for (std::size_t k = 1; k < order.size(); ++k) {
    const std::int64_t previous = order[k - 1];
    const std::int64_t current = order[k];
    if (!less(previous, current)) welding.representative[current] = welding.representative[previous];
  }
}

// Within a tolerance: the points sorted by the column of a grid in x and y
// (cells of side 64 tolerances) and, in each column, by z. Two points within
// the tolerance are then either in one column, a run in which the first
// reaches the second by scanning forward while z grows by at most the
// tolerance, or in neighbouring columns, and then one of them lies within
// the tolerance of the border of its column toward the other (a few percent
// of the points): it looks the other column's run up by binary search. The
// sort keeps points close in space close in memory (a hash of cells, 2-3
// times slower on an ordered mesh of 2M points, does not). Pairs within the
// tolerance are joined in a union-find whose root is the smallest index of
// its set.
void weldWithin(const std::vector<double>& points, double tolerance, PointWelding& welding) {
  const std::int64_t n = static_cast<std::int64_t>(welding.representative.size());
  const double side = 64 * tolerance;
  struct Entry {
    std::int64_t column[2];
    double z;
    std::int64_t index;
  };
  auto before = [](const Entry& a, const Entry& b) {
    if (a.column[0] != b.column[0]) return a.column[0] < b.column[0];
    if (a.column[1] != b.column[1]) return a.column[1] < b.column[1];
    return a.z != b.z ? a.z < b.z : a.index < b.index;
  };
  std::vector<Entry> sorted;
  sorted.reserve(static_cast<std::size_t>(n));
  for (std::int64_t i = 0; i < n; ++i) {
    const double* x = &points[3 * i];
    if (!isFinitePoint(x)) continue;
    sorted.push_back({{static_cast<std::int64_t>(std::floor(x[0] / side)),
                       static_cast<std::int64_t>(std::floor(x[1] / side))},
                      x[2], i});
  }
  std::sort(sorted.begin(), sorted.end(), before);
  std::vector<std::int64_t> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), std::int64_t{0});
  const double tolerance2 = tolerance * tolerance;
  auto join = [&](const Entry& a, const Entry& b) {
    const double* x = &points[3 * a.index];
    const double* y = &points[3 * b.index];
    const double dx = x[0] - y[0], dy = x[1] - y[1], dz = x[2] - y[2];
    if (dx * dx + dy * dy + dz * dz > tolerance2) return;
    joinSets(parent, a.index, b.index);
  };
  // Scans the run of `column` from z - tolerance to z + tolerance, starting
  // at `from`.
  auto scan = [&](const Entry& e, std::size_t from, const std::int64_t column[2]) {
    for (std::size_t k = from; k < sorted.size() && sorted[k].column[0] == column[0] &&
                               sorted[k].column[1] == column[1] && sorted[k].z <= e.z + tolerance;
         ++k) {
      join(e, sorted[k]);
    }
  };
  for (std::size_t k = 0; k < sorted.size(); ++k) {
    const Entry& e = sorted[k];
    const double* x = &points[3 * e.index];
    // A copy of the point just before it in the order (same column and z)
    // has the same partners, all found by that point's scans, which reach
    // this one too: scanning again would make n copies of one point cost n^2.
    if (k > 0) {
      const double* previous = &points[3 * sorted[k - 1].index];
      if (previous[0] == x[0] && previous[1] == x[1] && previous[2] == x[2]) continue;
    }
    scan(e, k + 1, e.column);
    const bool nearX = x[0] >= (static_cast<double>(e.column[0]) + 1) * side - tolerance;
    const bool nearLowY = x[1] < static_cast<double>(e.column[1]) * side + tolerance;
    const bool nearHighY = x[1] >= (static_cast<double>(e.column[1]) + 1) * side - tolerance;
    // The neighbouring columns after this one in the order: (0, +1) and
    // (+1, -1 .. +1); the others look this one up.
    const int offsets[4][2] = {{0, 1}, {1, -1}, {1, 0}, {1, 1}};
    for (const auto& o : offsets) {
      if ((o[0] == 1 && !nearX) || (o[1] == 1 && !nearHighY) || (o[1] == -1 && !nearLowY)) continue;
      const Entry probe = {{e.column[0] + o[0], e.column[1] + o[1]}, e.z - tolerance, -1};
      const auto first = std::lower_bound(sorted.begin(), sorted.end(), probe, before);
      scan(e, static_cast<std::size_t>(first - sorted.begin()), probe.column);
    }
  }
  for (std::int64_t i = 0; i < n; ++i) welding.representative[i] = findRoot(parent, i);
}

}  // namespace

PointWelding weldCoincidentPoints(const std::vector<double>& points, double tolerance) {
  const std::int64_t n = static_cast<std::int64_t>(points.size() / 3);
  PointWelding welding;
  welding.representative.resize(static_cast<std::size_t>(n));
  std::iota(welding.representative.begin(), welding.representative.end(), std::int64_t{0});
  // Columns beyond 2^62 do not fit the grid's integers; where a coordinate is
  // that many tolerances large, the tolerance is below its rounding step,
  // and only exactly coincident points are within it.
  double largest = 0;
  for (double x : points) {
    if (std::isfinite(x)) largest = std::max(largest, std::fabs(x));
  }
  if (tolerance > 0 && std::isfinite(tolerance) && largest / (64 * tolerance) < 4e18) {
    weldWithin(points, tolerance, welding);
  } else {
    weldExactly(points, welding);
  }
  for (std::int64_t i = 0; i < n; ++i) welding.weldedPoints += welding.representative[i] != i;
  return welding;
}

double absoluteMergeTolerance(const std::vector<double>& points, double relative) {
  if (!(relative > 0)) return 0;
  double lowest[3] = {INFINITY, INFINITY, INFINITY}, highest[3] = {-INFINITY, -INFINITY, -INFINITY};
  bool any = false;
  for (std::size_t i = 0; i + 2 < points.size(); i += 3) {
    if (!isFinitePoint(&points[i])) continue;
    any = true;
    for (int k = 0; k < 3; ++k) {
      lowest[k] = std::min(lowest[k], points[i + k]);
      highest[k] = std::max(highest[k], points[i + k]);
    }
  }
  if (!any) return 0;
  // The diagonal, scaled by the largest side so that huge boxes do not
  // overflow its squares.
  const double sides[3] = {highest[0] - lowest[0], highest[1] - lowest[1], highest[2] - lowest[2]};
  const double scale = std::max({sides[0], sides[1], sides[2]});
  if (!(scale > 0) || !std::isfinite(scale)) return 0;
  const double a = sides[0] / scale, b = sides[1] / scale, c = sides[2] / scale;
  return relative * scale * std::sqrt(a * a + b * b + c * c);
}

void applyWelding(const PointWelding& welding, std::vector<std::int64_t>& triangles) {
  const std::int64_t n = static_cast<std::int64_t>(welding.representative.size());
  for (std::int64_t& id : triangles) {
    if (id >= 0 && id < n) id = welding.representative[id];
  }
}

}  // namespace geodesic
