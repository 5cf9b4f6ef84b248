#include "spatial_order.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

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
  std::sort(keys.begin(), keys.end());
  std::vector<int> order(n);
  for (int s = 0; s < n; ++s) order[s] = static_cast<int>(keys[s] & 0xffffffffu);
  return order;
}

}  // namespace geodesic
