// Helpers of the benchmark tool: vertex-pair CSV files, percentiles, resident
// memory and the JSON result file read by Tools/benchmark/make_table.py.
#pragma once

#include <string>
#include <vector>

namespace geodesic {
namespace bench {

struct VertexPair {
  int source = -1, target = -1;
};

struct PathRecord {
  VertexPair pair;
  double milliseconds = 0;
  double length = 0;
  double initialLength = 0;
  bool ok = false;
  bool certified = false;  // global mode: certified globally shortest
  int iterations = 0;      // relaxation passes (GeodesicResult::iterations)
  std::string error;
};

struct RunInfo {
  std::string method, mesh;
  long long vertices = 0, triangles = 0;
  double loadSeconds = 0, setupSeconds = 0;
  long long memoryBytes = -1, peakRssBytes = -1;
  long long solverMemoryBytes = -1;  // the solver's scratch memory after the paths
  double firstPathMs = -1;           // the untimed warm-up path (lazy setup included)
  long long skipped = 0;             // pairs not run (time budget)
};

// Reads `source`,`target` columns; rows whose `mesh` column (if any) differs
// from meshName are skipped. Fails when no pair is left.
bool readPairs(const std::string& path, const std::string& meshName,
               std::vector<VertexPair>& pairs, std::string& error);
bool writePairs(const std::string& path, const std::string& meshName,
                const std::vector<VertexPair>& pairs);

// Linear interpolation between closest ranks (numpy's default), so that the
// C++ summary and the Python table agree.
double percentile(std::vector<double> values, double q);

// A "VmRSS:" or "VmHWM:" field of /proc/self/status in bytes, -1 if unknown.
long long residentBytes(const char* field);

bool writeJson(const std::string& path, const RunInfo& info,
               const std::vector<PathRecord>& records);

}  // namespace bench
}  // namespace geodesic
