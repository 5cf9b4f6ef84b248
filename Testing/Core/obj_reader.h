// Minimal Wavefront OBJ reader for the core tests (v and f records only;
// polygons are fan-triangulated, texture/normal indices ignored).
#pragma once

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace geodesic {
namespace testing {

inline bool readObj(const std::string& path, std::vector<double>& points,
                    std::vector<std::int64_t>& triangles) {
  std::ifstream in(path);
  if (!in) return false;
  points.clear();
  triangles.clear();
  std::string line, tag;
  std::vector<std::int64_t> polygon;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    if (!(ls >> tag)) continue;
    if (tag == "v") {
      double x, y, z;
      ls >> x >> y >> z;
      points.insert(points.end(), {x, y, z});
    } else if (tag == "f") {
      polygon.clear();
      std::string item;
      while (ls >> item) {
        std::int64_t index = std::stoll(item.substr(0, item.find('/')));
        polygon.push_back(index > 0 ? index - 1 : std::int64_t(points.size() / 3) + index);
      }
      for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
        triangles.insert(triangles.end(), {polygon[0], polygon[k], polygon[k + 1]});
      }
    }
  }
  return true;
}

}  // namespace testing
}  // namespace geodesic
