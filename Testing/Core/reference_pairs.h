// The exact lengths of fixed vertex pairs in ../shared/data/reference (empty
// when the shared data is absent; tests then skip).
#pragma once

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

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

}  // namespace testing
}  // namespace geodesic
