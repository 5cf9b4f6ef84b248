#include "geodesic/point_welding.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace geodesic {

PointWelding weldCoincidentPoints(const std::vector<double>& points) {
  const std::int64_t n = static_cast<std::int64_t>(points.size() / 3);
  PointWelding welding;
  welding.representative.resize(static_cast<std::size_t>(n));
  std::iota(welding.representative.begin(), welding.representative.end(), std::int64_t{0});

  // Sort the finite points lexicographically (NaN would break the ordering);
  // equal runs are the coincident groups, and a stable sort keeps each run in
  // index order, so its first element is the smallest index.
  std::vector<std::int64_t> order;
  order.reserve(static_cast<std::size_t>(n));
  for (std::int64_t i = 0; i < n; ++i) {
    const double* x = &points[3 * i];
    if (std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2])) order.push_back(i);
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
    if (!less(previous, current)) {
      welding.representative[current] = welding.representative[previous];
      ++welding.weldedPoints;
    }
  }
  return welding;
}

void applyWelding(const PointWelding& welding, std::vector<std::int64_t>& triangles) {
  const std::int64_t n = static_cast<std::int64_t>(welding.representative.size());
  for (std::int64_t& id : triangles) {
    if (id >= 0 && id < n) id = welding.representative[id];
  }
}

}  // namespace geodesic
