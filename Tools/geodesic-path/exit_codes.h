// The exit statuses of geodesic-path, so that scripts can tell the failures
// apart (the single path and --pairs use the same ones).
#ifndef geodesic_path_exit_codes_h
#define geodesic_path_exit_codes_h

namespace geodesic_path
{

enum ExitCode
{
  Success = 0,
  PathFailed = 1,  // no path (bad endpoint, disconnected, ...); --pairs: for some pair
  UsageError = 2,  // bad command line, or a malformed --pairs file
  ReadFailed = 3,  // the mesh file cannot be read
  WriteFailed = 4, // the output file cannot be written
};

} // namespace geodesic_path

#endif
