// `geodesic-path MESH --pairs FILE.csv`: one path per pair of the file
// (pairs_csv.h), computed as one batch on all cores (geodesic::computePaths,
// with the filter's topology, welding and endpoint checks), written as CSV:
//   line,length,initial_length,iterations,locally_shortest,globally_shortest,points,status,message
// one row per pair, in the file's order: `line` is the pair's line in the
// pairs file, `status` ok, not_converged (a path, but the relaxation stopped
// at its cap) or error (no path: the numbers are empty), `message` why
// (quoted; also set for a global path that could not be certified).
#ifndef geodesic_path_pairs_mode_h
#define geodesic_path_pairs_mode_h

#include "pairs_csv.h"

#include <string>

class vtkDataSet;

namespace geodesic_path
{

struct PairsSettings
{
  std::string Output; // CSV file; "" writes to stdout
  int Threads = 0;    // 0: all cores
  bool Global = true;
  bool Initial = false;     // the initial edge paths
  int MaxIterations = -1;   // -1: the filter's default
  double Tolerance = -1.0;  // -1: the filter's default (0)
};

// Computes the paths of `pairs` on `surface`; returns the exit code: Success
// when every pair has a path, PathFailed when some has none (or the surface
// has no usable triangles), WriteFailed when the output cannot be written.
int RunPairs(vtkDataSet* surface, const PairsFile& pairs, const PairsSettings& settings);

} // namespace geodesic_path

#endif
