// Bit-for-bit comparison of two path results, for the tests that promise the
// same result on any number of threads (test_batch.cpp,
// test_both_starts_at_once.cpp).
#pragma once

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "geodesic/geodesic_solver.h"

namespace geodesic {
namespace testing {

inline bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inline void expectIdentical(const GeodesicResult& expected, const GeodesicResult& actual,
                            const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(expected.status.code, actual.status.code);
  EXPECT_EQ(expected.status.message, actual.status.message);
  ASSERT_EQ(expected.points.size(), actual.points.size());
  for (std::size_t i = 0; i < expected.points.size(); ++i) {
    const PathPoint& e = expected.points[i];
    const PathPoint& a = actual.points[i];
    ASSERT_EQ(e.where.kind, a.where.kind) << "point " << i;
    ASSERT_EQ(e.where.id, a.where.id) << "point " << i;
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(sameBits(e.where.coords[k], a.where.coords[k])) << "point " << i;
      ASSERT_TRUE(sameBits(e.position[k], a.position[k])) << "point " << i;
    }
  }
  EXPECT_EQ(expected.legStarts, actual.legStarts);
  EXPECT_TRUE(sameBits(expected.length, actual.length)) << expected.length << " " << actual.length;
  EXPECT_TRUE(sameBits(expected.initialLength, actual.initialLength));
  EXPECT_EQ(expected.iterations, actual.iterations);
  EXPECT_EQ(expected.locallyShortest, actual.locallyShortest);
  EXPECT_EQ(expected.notShortestReason, actual.notShortestReason);
  EXPECT_EQ(expected.globallyShortest, actual.globallyShortest);
  EXPECT_EQ(expected.notGloballyShortestReason, actual.notGloballyShortestReason);
  EXPECT_EQ(expected.globalWindows, actual.globalWindows);
}

}  // namespace testing
}  // namespace geodesic
