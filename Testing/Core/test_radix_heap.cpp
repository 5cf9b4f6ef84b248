// RadixHeap (radix_heap.h), the initial-path search's queue: it pops the
// entries in the order of a reference queue, whatever the spread of the keys
// (the buckets it keeps track of span all 64 bits of a double), and a key
// below the last popped one comes out next.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "radix_heap.h"

namespace geodesic {
namespace {

// Keys pushed as A* pushes them: never below the last popped key; popped keys
// must come out non-decreasing, each exactly once.
void expectMonotoneAndComplete(double spread, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> step(0.0, spread);
  std::uniform_int_distribution<int> pushes(0, 4);
  RadixHeap heap;
  std::multimap<double, int> reference;  // what must still come out
  double last = 0;
  int next = 0;
  for (int i = 0; i < 8; ++i) {
    const double key = step(random);
    heap.push(key, next);
    reference.emplace(key, next++);
  }
  int popped = 0;
  while (!heap.empty()) {
    const RadixHeap::Entry e = heap.pop();
    ASSERT_FALSE(reference.empty());
    // The smallest key still queued, and this entry among those of that key.
    EXPECT_EQ(e.key, reference.begin()->first) << "pop " << popped;
    bool found = false;
    for (auto it = reference.lower_bound(e.key); it != reference.end() && it->first == e.key;
         ++it) {
      if (it->second == e.vertex) {
        reference.erase(it);
        found = true;
        break;
      }
    }
    EXPECT_TRUE(found) << "vertex " << e.vertex << " popped with a key it was not pushed with";
    EXPECT_GE(e.key, last);
    last = e.key;
    ++popped;
    if (next < 20000) {
      for (int k = pushes(random); k > 0; --k) {
        // Some ties with the last key, most above it by a spread of sizes.
        const double key = k == 4 ? last : last + step(random) * std::ldexp(1.0, -k * 8);
        heap.push(key, next);
        reference.emplace(key, next++);
      }
    }
  }
  EXPECT_TRUE(reference.empty());
  EXPECT_EQ(popped, next);
}

TEST(RadixHeap, PopsInKeyOrderAtEveryScale) {
  expectMonotoneAndComplete(1.0, 1);
  expectMonotoneAndComplete(1e-9, 2);
  expectMonotoneAndComplete(1e12, 3);
}

TEST(RadixHeap, AKeyBelowTheLastPoppedComesOutNext) {
  RadixHeap heap;
  heap.push(5.0, 0);
  heap.push(7.0, 1);
  EXPECT_EQ(heap.pop().vertex, 0);
  heap.push(4.0, 2);  // below 5: queued as 5
  const RadixHeap::Entry e = heap.pop();
  EXPECT_EQ(e.vertex, 2);
  EXPECT_EQ(e.key, 5.0);
  EXPECT_EQ(heap.pop().vertex, 1);
  EXPECT_TRUE(heap.empty());
  // Cleared with entries queued in a bucket above the last key (as the search
  // clears it), it starts again from key 0: nothing of before comes out, and
  // keys below the old last one are not raised to it.
  heap.push(9.0, 3);
  heap.clear();
  EXPECT_TRUE(heap.empty());
  heap.push(0.5, 5);
  heap.push(1.0, 4);
  const RadixHeap::Entry a = heap.pop();
  EXPECT_EQ(a.vertex, 5);
  EXPECT_EQ(a.key, 0.5);
  const RadixHeap::Entry b = heap.pop();
  EXPECT_EQ(b.vertex, 4);
  EXPECT_EQ(b.key, 1.0);
  EXPECT_TRUE(heap.empty());
}

}  // namespace
}  // namespace geodesic
