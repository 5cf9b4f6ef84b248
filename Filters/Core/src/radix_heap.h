// A monotone priority queue of (key, vertex) entries with non-negative
// double keys (a radix heap: Ahuja, Mehlhorn, Orlin and Tarjan, 1990), for
// the initial-path search (edge_path.h).
//
// Why: with a consistent heuristic A* pops keys in non-decreasing order, and
// a radix heap exploits it: an entry goes into the bucket of the highest bit
// in which its key differs from the last popped key (non-negative doubles
// order as their bit patterns), so a push is O(1) and an entry moves to a
// lower bucket at most once per bit, in sequential sweeps. A binary heap's
// pop instead walks log2(n) levels of unpredictable comparisons, which was
// a quarter of the search's time.
//
// A key below the last popped one (float rounding of the search's weights can
// make the heuristic inconsistent by an ulp) is queued as the last popped key:
// it comes out next, in any order among equal keys. The search keeps its
// keys monotone otherwise (edge_path.cpp raises guided heuristics).
#pragma once

#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

namespace geodesic {

class RadixHeap {
 public:
  struct Entry {
    double key;
    int vertex;
  };

  bool empty() const { return size_ == 0; }

  void clear() {
    for (std::vector<Entry>& b : buckets_) b.clear();
    size_ = 0;
    last_ = 0;
    lastBits_ = 0;
  }

  void push(double key, int vertex) {
    if (key < last_) key = last_;
    buckets_[bucketOf(bitsOf(key))].push_back({key, vertex});
    ++size_;
  }

  // Removes and returns an entry of smallest key; the heap must not be empty.
  Entry pop() {
    if (buckets_[0].empty()) {
      int i = 1;
      while (buckets_[i].empty()) ++i;
      std::vector<Entry>& from = buckets_[i];
      double least = from[0].key;
      for (const Entry& e : from) least = e.key < least ? e.key : least;
      last_ = least;
      lastBits_ = bitsOf(least);
      for (const Entry& e : from) buckets_[bucketOf(bitsOf(e.key))].push_back(e);
      from.clear();
    }
    const Entry e = buckets_[0].back();
    buckets_[0].pop_back();
    --size_;
    return e;
  }

  std::size_t capacityBytes() const {
    std::size_t total = 0;
    for (const std::vector<Entry>& b : buckets_) total += b.capacity() * sizeof(Entry);
    return total;
  }

 private:
  static std::uint64_t bitsOf(double key) {
    std::uint64_t bits;
    std::memcpy(&bits, &key, sizeof bits);
    return bits;
  }
  // 0 for the last popped key itself, else 1 + the highest differing bit.
  int bucketOf(std::uint64_t bits) const {
    std::uint64_t diff = bits ^ lastBits_;
#if defined(__GNUC__) || defined(__clang__)
    return diff == 0 ? 0 : 64 - __builtin_clzll(diff);
#else
    int bucket = 0;
    for (; diff != 0; diff >>= 1) ++bucket;
    return bucket;
#endif
  }

  std::array<std::vector<Entry>, 65> buckets_;
  std::size_t size_ = 0;
  double last_ = 0;
  std::uint64_t lastBits_ = 0;
};

}  // namespace geodesic
