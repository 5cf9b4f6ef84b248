#include "geodesic/point_welding.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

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

std::int64_t findRoot(std::vector<std::int64_t>& parent, std::int64_t v) {
  while (parent[v] != v) {
    parent[v] = parent[parent[v]];
    v = parent[v];
  }
  return v;
}

// Within a tolerance: every point goes into a cell of a grid of side twice
// the tolerance (a hash table of the occupied cells, each a list of its
// points). Two points within the tolerance lie in the same cell or in
// neighbouring ones, and along each axis only in the neighbour on the side
// of the cell's middle the point lies on: 8 cells per point. Pairs within
// the tolerance are joined in a union-find whose root is the smallest
// index of its set.
void weldWithin(const std::vector<double>& points, double tolerance, PointWelding& welding) {
  const std::int64_t n = static_cast<std::int64_t>(welding.representative.size());
  const double side = 2 * tolerance;
  using Cell = std::array<std::int64_t, 3>;
  auto cellOf = [&](std::int64_t i) {
    const double* x = &points[3 * i];
    return Cell{static_cast<std::int64_t>(std::floor(x[0] / side)),
                static_cast<std::int64_t>(std::floor(x[1] / side)),
                static_cast<std::int64_t>(std::floor(x[2] / side))};
  };
  auto hashOf = [](const Cell& c) {
    std::uint64_t h = static_cast<std::uint64_t>(c[0]) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(c[1]) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(c[2]) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return h ^ (h >> 29);
  };
  std::size_t slots = 16;
  while (slots < 2 * static_cast<std::size_t>(n)) slots *= 2;
  std::vector<std::int64_t> head(slots, -1);  // first point of the slot's cell
  std::vector<std::int64_t> next(static_cast<std::size_t>(n), -1);
  std::vector<Cell> cell(static_cast<std::size_t>(n));
  // The slot of cell c: its own, or the empty one where it would go.
  auto slotOf = [&](const Cell& c) {
    std::size_t s = hashOf(c) & (slots - 1);
    while (head[s] >= 0 && cell[head[s]] != c) s = (s + 1) & (slots - 1);
    return s;
  };
  std::vector<std::int64_t> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), std::int64_t{0});
  const double tolerance2 = tolerance * tolerance;
  for (std::int64_t i = 0; i < n; ++i) {
    const double* x = &points[3 * i];
    if (!isFinitePoint(x)) continue;
    cell[i] = cellOf(i);
    // The neighbours toward the side of the cell's middle x lies on.
    int toward[3];
    for (int k = 0; k < 3; ++k) toward[k] = x[k] / side - static_cast<double>(cell[i][k]) < 0.5 ? -1 : 1;
    for (int corner = 0; corner < 8; ++corner) {
      const Cell c = {cell[i][0] + ((corner & 1) ? toward[0] : 0),
                      cell[i][1] + ((corner & 2) ? toward[1] : 0),
                      cell[i][2] + ((corner & 4) ? toward[2] : 0)};
      const std::size_t s = slotOf(c);
      for (std::int64_t j = head[s]; j >= 0; j = next[j]) {
        const double* y = &points[3 * j];
        const double dx = x[0] - y[0], dy = x[1] - y[1], dz = x[2] - y[2];
        if (dx * dx + dy * dy + dz * dz > tolerance2) continue;
        const std::int64_t ri = findRoot(parent, i), rj = findRoot(parent, j);
        if (ri != rj) parent[std::max(ri, rj)] = std::min(ri, rj);
      }
    }
    const std::size_t own = slotOf(cell[i]);
    next[i] = head[own];
    head[own] = i;
  }
  for (std::int64_t i = 0; i < n; ++i) welding.representative[i] = findRoot(parent, i);
}

}  // namespace

PointWelding weldCoincidentPoints(const std::vector<double>& points, double tolerance) {
  const std::int64_t n = static_cast<std::int64_t>(points.size() / 3);
  PointWelding welding;
  welding.representative.resize(static_cast<std::size_t>(n));
  std::iota(welding.representative.begin(), welding.representative.end(), std::int64_t{0});
  // Cells beyond 2^62 do not fit the grid's integers; where a coordinate is
  // that many tolerances large, the tolerance is below its rounding step,
  // and only exactly coincident points are within it.
  double largest = 0;
  for (double x : points) {
    if (std::isfinite(x)) largest = std::max(largest, std::fabs(x));
  }
  if (tolerance > 0 && std::isfinite(tolerance) && largest / (2 * tolerance) < 4e18) {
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
