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
    occupied_ = 0;
    size_ = 0;
    last_ = 0;
    lastBits_ = 0;
  }

  void push(double key, int vertex) {
    if (key < last_) key = last_;
    add({key, vertex});
    ++size_;
  }

  // Removes and returns an entry of smallest key; the heap must not be empty.
  Entry pop() {
    if (buckets_[0].empty()) {
      const int i = lowestOccupied();
      occupied_ &= occupied_ - 1;  // bucket i is emptied below
      std::vector<Entry>& from = buckets_[i];
      double least = from[0].key;
      for (const Entry& e : from) least = e.key < least ? e.key : least;
      last_ = least;
      lastBits_ = bitsOf(least);
      for (const Entry& e : from) add(e);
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
  void add(const Entry& e) {
    const int bucket = bucketOf(bitsOf(e.key));
    buckets_[bucket].push_back(e);
    if (bucket > 0) occupied_ |= std::uint64_t{1} << (bucket - 1);
  }
  // The lowest non-empty bucket above bucket 0 (the heap holds one).
  int lowestOccupied() const {
#if defined(__GNUC__) || defined(__clang__)
    return 1 + __builtin_ctzll(occupied_);
#else
    int bucket = 1;
    for (std::uint64_t bits = occupied_; (bits & 1) == 0; bits >>= 1) ++bucket;
    return bucket;
#endif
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
  // Bit b - 1 set: bucket b (1..64) holds entries. Finding the next bucket to
  // empty by scanning walked some 40 empty buckets at each refill (keys close
  // together differ only in low mantissa bits): a fifth of a small mesh's search.
  std::uint64_t occupied_ = 0;
  std::size_t size_ = 0;
  double last_ = 0;
  std::uint64_t lastBits_ = 0;
};

}  // namespace geodesic
