#include "spatial_order.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>

namespace geodesic {
namespace {
// Spreads the low 10 bits of x so that two zero bits follow each one.
std::uint64_t spreadBits(std::uint64_t x) {
  x &= 0x3ff;
  x = (x | x << 16) & 0x30000ff;
  x = (x | x << 8) & 0x300f00f;
  x = (x | x << 4) & 0x30c30c3;
  x = (x | x << 2) & 0x9249249;
  return x;
}

// Sorts the keys by their code (bits 32-62), stably: the keys come in
// increasing id, so this is their order as 64-bit numbers. A least
// significant digit radix sort in three passes of 11, 10 and 10 bits, whose
// counts fit in the first-level cache, instead of std::sort: bunny-4M's
// 2.2 million keys took about 0.19 s to sort, most of the renumbering.
void sortByCode(std::vector<std::uint64_t>& keys) {
  constexpr int kShift[] = {32, 43, 53}, kBits[] = {11, 10, 10};
  auto digit = [&](std::uint64_t key, int p) {
    return (key >> kShift[p]) & ((std::uint64_t{1} << kBits[p]) - 1);
  };
  std::vector<std::uint64_t> other(keys.size());
  std::vector<std::size_t> counts[3];
  for (int p = 0; p < 3; ++p) counts[p].assign(std::size_t{1} << kBits[p], 0);
  for (const std::uint64_t key : keys) {
    for (int p = 0; p < 3; ++p) ++counts[p][digit(key, p)];
  }
  for (int p = 0; p < 3; ++p) {
    std::size_t start = 0;
    for (std::size_t& c : counts[p]) start += std::exchange(c, start);
    for (const std::uint64_t key : keys) other[counts[p][digit(key, p)]++] = key;
    keys.swap(other);
  }
}

}  // namespace

std::vector<int> mortonOrder(const Vec3* positions, int n) {
  const double inf = std::numeric_limits<double>::infinity();
  Vec3 lo(inf, inf, inf), hi(-inf, -inf, -inf);
  for (int v = 0; v < n; ++v) {
    const Vec3& p = positions[v];
    if (!isFinite(p)) continue;
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  // One scale for the three axes keeps cells cubic.
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  const double cells = 1023;
  const double scale = extent > 0 && std::isfinite(extent) ? cells / extent : 0;
  auto cell = [&](double x, double origin) {
    return static_cast<std::uint64_t>(std::clamp((x - origin) * scale, 0.0, cells));
  };
  // A 30-bit code packs with the id into one 64-bit key: a faster sort than
  // of pairs.
  std::vector<std::uint64_t> keys(n);
  for (int v = 0; v < n; ++v) {
    const Vec3& p = positions[v];
    const std::uint64_t code =
        isFinite(p) ? spreadBits(cell(p.x, lo.x)) | spreadBits(cell(p.y, lo.y)) << 1 |
                          spreadBits(cell(p.z, lo.z)) << 2
                    : std::uint64_t{1} << 30;
    keys[v] = code << 32 | static_cast<std::uint32_t>(v);
  }
  sortByCode(keys);
  std::vector<int> order(n);
  for (int s = 0; s < n; ++s) order[s] = static_cast<int>(keys[s] & 0xffffffffu);
  return order;
}

}  // namespace geodesic
