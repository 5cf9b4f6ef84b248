// Room for scratch vectors that a solver keeps from one query to the next.
//
// A query's scratch (the flips' triangulation, its path segments) is kept
// so that the next query does not allocate, and so is its room: a vector
// grown by doubling holds up to twice what the largest query needed (on the
// 1.28M-triangle terrain's corner to corner path, 85 MB of room for 58 MB of
// content). Growing by a quarter instead keeps the room within 1.25 times
// the content, for about four times the copying of doubling while a vector
// grows (on the first queries only: later ones reuse the room).
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace geodesic {

// The capacity to grow to from `capacity` for `size` elements.
inline std::size_t grownRoom(std::size_t capacity, std::size_t size) {
  return std::max(size, capacity + capacity / 4 + 16);
}

// Makes room in v for `size` elements, growing its capacity by a quarter
// (at least) when it has less.
template <class T>
void reserveRoom(std::vector<T>& v, std::size_t size) {
  if (size > v.capacity()) v.reserve(grownRoom(v.capacity(), size));
}

}  // namespace geodesic
