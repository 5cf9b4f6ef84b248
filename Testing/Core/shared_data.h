// The shared real meshes (../shared/data/meshes) and the exact lengths of
// fixed vertex pairs on them (../shared/data/reference); tests skip what is
// absent.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "geodesic/triangle_mesh.h"
#include "obj_reader.h"

namespace geodesic {
namespace testing {

struct ReferencePair {
  int source, target;
  double exact, flipout;
};

inline std::string sharedDataDir() { return GEODESIC_SHARED_DATA_DIR; }

// Pairs by mesh file name, from reference/exact-vertex-pairs.csv.
inline std::map<std::string, std::vector<ReferencePair>> readReferencePairs() {
  std::map<std::string, std::vector<ReferencePair>> byMesh;
  std::ifstream in(sharedDataDir() + "/reference/exact-vertex-pairs.csv");
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string field;
    std::vector<std::string> fields;
    while (std::getline(ls, field, ',')) fields.push_back(field);
    if (fields.size() < 5) continue;
    byMesh[fields[0]].push_back(
        {std::stoi(fields[1]), std::stoi(fields[2]), std::stod(fields[3]), std::stod(fields[4])});
  }
  return byMesh;
}

// Reads meshes/<name> and builds it; false when the file is absent (an
// unbuildable mesh fails the calling test).
inline bool loadSharedMesh(const std::string& name, TriangleMesh& mesh) {
  std::vector<double> points;
  std::vector<std::int64_t> triangles;
  if (!readObj(sharedDataDir() + "/meshes/" + name, points, triangles)) return false;
  const Status built = TriangleMesh::build(points, triangles, mesh);
  EXPECT_TRUE(built.ok()) << name << ": " << built.message;
  return built.ok();
}

}  // namespace testing
}  // namespace geodesic
