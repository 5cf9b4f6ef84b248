// The pairs file of `geodesic-path MESH --pairs FILE.csv`: one path per line,
// given by a header and comma-separated fields. The header names the
// columns; the endpoints are either point ids (columns `source` and
// `target`) or coordinates projected onto the surface (`source_x`,
// `source_y`, `source_z`, `target_x`, `target_y`, `target_z`); other columns
// are ignored, and the columns may come in any order. Blank lines are
// skipped. Anything else that is not a well-formed line is an error naming
// the line, so that a typo never silently drops or shifts a pair.
#ifndef geodesic_path_pairs_csv_h
#define geodesic_path_pairs_csv_h

#include <array>
#include <string>
#include <vector>

namespace geodesic_path
{

struct EndpointPair
{
  int Line = 0; // 1-based line of the file
  long long Source = -1, Target = -1;            // with ids
  std::array<double, 3> SourcePoint{}, TargetPoint{}; // with coordinates
};

struct PairsFile
{
  bool Coordinates = false; // the columns give coordinates, not ids
  std::vector<EndpointPair> Pairs;
};

// Reads `path`; on failure returns false with one sentence in `error`
// ("'pairs.csv' line 3: 'x' in column target is not a point id ...").
bool ReadPairsFile(const std::string& path, PairsFile& pairs, std::string& error);

} // namespace geodesic_path

#endif
