#include "bench_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace geodesic {
namespace bench {

namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
    cells.push_back(cell);
  }
  return cells;
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string jsonNumber(double x) {
  if (!std::isfinite(x)) return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

}  // namespace

bool readPairs(const std::string& path, const std::string& meshName,
               std::vector<VertexPair>& pairs, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = "cannot open " + path;
    return false;
  }
  std::string line;
  if (!std::getline(in, line)) {
    error = path + " is empty";
    return false;
  }
  const std::vector<std::string> header = splitCsv(line);
  auto column = [&](const char* name) {
    const auto it = std::find(header.begin(), header.end(), name);
    return it == header.end() ? -1 : static_cast<int>(it - header.begin());
  };
  const int meshColumn = column("mesh"), sourceColumn = column("source"),
            targetColumn = column("target");
  if (sourceColumn < 0 || targetColumn < 0) {
    error = path + " needs 'source' and 'target' columns in its header";
    return false;
  }
  pairs.clear();
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = splitCsv(line);
    if (cells.size() <= static_cast<std::size_t>(std::max(sourceColumn, targetColumn))) continue;
    if (meshColumn >= 0 && (static_cast<int>(cells.size()) <= meshColumn ||
                            cells[meshColumn] != meshName)) {
      continue;
    }
    pairs.push_back({std::stoi(cells[sourceColumn]), std::stoi(cells[targetColumn])});
  }
  if (pairs.empty()) {
    error = path + " has no vertex pair for mesh '" + meshName + "'";
    return false;
  }
  return true;
}

bool writePairs(const std::string& path, const std::string& meshName,
                const std::vector<VertexPair>& pairs) {
  std::ofstream out(path);
  out << "mesh,source,target\n";
  for (const VertexPair& p : pairs) out << meshName << ',' << p.source << ',' << p.target << '\n';
  return static_cast<bool>(out);
}

double percentile(std::vector<double> values, double q) {
  if (values.empty()) return std::nan("");
  std::sort(values.begin(), values.end());
  const double rank = q / 100.0 * (values.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(rank));
  const std::size_t hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (rank - lo) * (values[hi] - values[lo]);
}

long long residentBytes(const char* field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  const std::string key = field;
  while (std::getline(in, line)) {
    if (line.compare(0, key.size(), key) == 0) {
      return std::stoll(line.substr(key.size())) * 1024;  // the value is in kB
    }
  }
  return -1;
}

bool writeJson(const std::string& path, const RunInfo& info,
               const std::vector<PathRecord>& records) {
  std::ofstream out(path);
  out << "{\"method\": " << jsonString(info.method) << ", \"mesh\": " << jsonString(info.mesh)
      << ", \"vertices\": " << info.vertices << ", \"triangles\": " << info.triangles
      << ", \"load_s\": " << jsonNumber(info.loadSeconds)
      << ", \"setup_s\": " << jsonNumber(info.setupSeconds)
      << ", \"memory_bytes\": " << info.memoryBytes << ", \"peak_rss_bytes\": " << info.peakRssBytes
      << ", \"solver_memory_bytes\": " << info.solverMemoryBytes
      << ", \"first_path_ms\": " << jsonNumber(info.firstPathMs)
      << ", \"skipped\": " << info.skipped << ", \"note\": \"\",\n \"pairs\": [";
  for (std::size_t i = 0; i < records.size(); ++i) {
    const PathRecord& r = records[i];
    out << (i ? ",\n  " : "\n  ") << "{\"source\": " << r.pair.source
        << ", \"target\": " << r.pair.target << ", \"time_ms\": " << jsonNumber(r.milliseconds)
        << ", \"length\": " << (r.ok ? jsonNumber(r.length) : "null")
        << ", \"initial_length\": " << jsonNumber(r.initialLength)
        << ", \"ok\": " << (r.ok ? "true" : "false")
        << ", \"certified\": " << (r.certified ? "true" : "false")
        << ", \"iterations\": " << r.iterations
        << ", \"error\": " << jsonString(r.error)
        << "}";
  }
  out << "]}\n";
  return static_cast<bool>(out);
}

}  // namespace bench
}  // namespace geodesic
