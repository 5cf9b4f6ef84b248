// Helpers of the robustness tests (bad input, bad and hard meshes): small
// mesh builders, and assertions that a query was refused with an empty result
// or that a result is valid and locally shortest (path_invariants.h).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "geodesic/geodesic_solver.h"
#include "path_invariants.h"
#include "test_meshes.h"

namespace geodesic {
namespace testing {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kInf = std::numeric_limits<double>::infinity();

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The refusal of a query: asserts the code, an empty result, and returns the message.
inline std::string refusal(GeodesicSolver& solver, const std::vector<SurfacePoint>& stops,
                           StatusCode code, const GeodesicOptions& options = {}) {
  const GeodesicResult r = solver.computePath(stops, options);
  EXPECT_EQ(r.status.code, code) << r.status.message;
  EXPECT_TRUE(r.points.empty());
  EXPECT_EQ(r.length, 0);
  EXPECT_FALSE(r.status.message.empty());
  return r.status.message;
}

inline void expectValid(const TriangleMesh& mesh, const std::vector<SurfacePoint>& stops,
                        const GeodesicResult& r, bool closedLoop = false) {
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(checkResult(mesh, stops, closedLoop, r), "");
  // Locally shortest on the mesh, and claimed so unless the path passes an
  // edge the mesh cuts (where it might be shortened over the input's surface).
  EXPECT_TRUE(r.locallyShortest || passesCutEdgeExplains(mesh, r)) << r.notShortestReason;
  EXPECT_EQ(checkLocallyShortest(mesh, r), "");
}

// The n x n grid of [0, size]^2 at z = 0 without the cells for which `skip`
// is true; diagonals from (i, j) to (i+1, j+1).
template <class Skip>
MeshArrays grid(int n, double size, Skip skip) {
  MeshArrays m;
  const double h = size / n;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) addPoint(m, i * h, j * h, 0);
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      if (skip(i, j)) continue;
      const std::int64_t v00 = j * (n + 1) + i, v10 = v00 + 1, v01 = v00 + n + 1, v11 = v01 + 1;
      addGridCell(m, v00, v10, v01, v11, true);
    }
  }
  return m;
}

inline MeshArrays unitSquare(int n) {
  return grid(n, 1.0, [](int, int) { return false; });
}

}  // namespace testing
}  // namespace geodesic
