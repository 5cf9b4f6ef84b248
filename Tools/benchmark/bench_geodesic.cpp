// Benchmark of the geodesic core on one OBJ mesh: topology build time and
// memory, then per-path time, length and initial edge-path length for vertex
// pairs read from a CSV or generated (random far-apart pairs, fixed seed).
//
//   bench_geodesic --mesh FILE.obj [--pairs PAIRS.csv [--mesh-name NAME]]
//                  [--random N] [--seed S] [--vertex-limit M] [--write-pairs OUT.csv]
//                  [--json OUT.json] [--start edges|faces|best] [--global] [--budget S]
//                  [--quiet] [--threads N [--rounds R]] [--leg-threads N]
//                  [--record-as METHOD] [--no-flips]
//
// --global measures the certified global mode (GeodesicOptions::global): the
// status column then says whether each path was certified, and the summary
// gives the exact search's windows and peak memory. --budget S stops after
// the path that ends S seconds into the timed paths; the rest are counted as
// skipped.
//
// --threads N is the batch mode (bench_batch.h): instead of timing each
// path, the pairs run as one batch (geodesic::computePaths) on 1 thread and
// on N threads, R rounds (default 3), and it prints the pairs per second of
// both and their ratio.
//
// --leg-threads N sets GeodesicOptions::legThreads (default 1): with 2, each
// path relaxes its two starts at the same time, as the VTK filter does on a
// machine with two or more cores. --record-as names the method in the JSON
// (default ours, or ours-global). --no-flips relaxes the starts without
// shortening it by flips first (GeodesicOptions::flipStarts = false, where
// the measured core has the option).
//
// PAIRS.csv has a header with `source` and `target` columns (0-based vertex
// ids of the file); when it also has a `mesh` column, only the rows naming
// this mesh (NAME, default the file name of --mesh) are used. Without
// --pairs, N random pairs are made: a random surface vertex (with id < M when
// --vertex-limit is given), then the farthest (Euclidean) of 64 random
// vertices of its component.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bench_batch.h"
#include "bench_stats.h"
#include "geodesic/geodesic_solver.h"
#include "geodesic/triangle_mesh.h"
#include "mesh_io.h"

namespace {

using Clock = std::chrono::steady_clock;
using geodesic::bench::VertexPair;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

struct Args {
  std::string mesh, pairs, meshName, writePairs, json, start = "best";
  int random = 20;
  unsigned seed = 7;
  long long vertexLimit = -1;
  bool quiet = false;
  bool global = false;
  double budget = 0;  // seconds; 0: no limit
  int threads = 0;    // batch mode on this many threads; 0: per-path timing
  int rounds = 3;
  int legThreads = 1;  // GeodesicOptions::legThreads
  bool flips = true;   // GeodesicOptions::flipStarts
  std::string recordAs;  // the method name in the JSON (default ours / ours-global)
};

bool parseArgs(int argc, char** argv, Args& a) {
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= argc) return false;
      out = argv[++i];
      return true;
    };
    std::string v;
    if (k == "--mesh") {
      if (!value(a.mesh)) return false;
    } else if (k == "--pairs") {
      if (!value(a.pairs)) return false;
    } else if (k == "--mesh-name") {
      if (!value(a.meshName)) return false;
    } else if (k == "--write-pairs") {
      if (!value(a.writePairs)) return false;
    } else if (k == "--json") {
      if (!value(a.json)) return false;
    } else if (k == "--start") {
      if (!value(a.start)) return false;
    } else if (k == "--random") {
      if (!value(v)) return false;
      a.random = std::stoi(v);
    } else if (k == "--seed") {
      if (!value(v)) return false;
      a.seed = static_cast<unsigned>(std::stoul(v));
    } else if (k == "--vertex-limit") {
      if (!value(v)) return false;
      a.vertexLimit = std::stoll(v);
    } else if (k == "--quiet") {
      a.quiet = true;
    } else if (k == "--global") {
      a.global = true;
    } else if (k == "--threads") {
      if (!value(v)) return false;
      a.threads = std::stoi(v);
      if (a.threads < 1) return false;
    } else if (k == "--no-flips") {
      a.flips = false;
    } else if (k == "--record-as") {
      if (!value(a.recordAs)) return false;
    } else if (k == "--leg-threads") {
      if (!value(v)) return false;
      a.legThreads = std::stoi(v);
      if (a.legThreads < 1) return false;
    } else if (k == "--rounds") {
      if (!value(v)) return false;
      a.rounds = std::stoi(v);
      if (a.rounds < 1) return false;
    } else if (k == "--budget") {
      if (!value(v)) return false;
      a.budget = std::stod(v);
    } else {
      std::fprintf(stderr, "bench_geodesic: unknown argument '%s'\n", k.c_str());
      return false;
    }
  }
  return !a.mesh.empty() && (a.start == "best" || a.start == "edges" || a.start == "faces");
}

// The mesh in the vertex order the front ends build (TriangleMesh::
// VertexOrder::Spatial) where the measured core has it (older commits do
// not): the filter's speed, and pairs name input points either way.
template <class Mesh>
auto buildMesh(const std::vector<double>& points, const std::vector<std::int64_t>& triangles,
               Mesh& mesh, int) -> decltype(Mesh::build(points, triangles, mesh, Mesh::VertexOrder::Spatial)) {
  return Mesh::build(points, triangles, mesh, Mesh::VertexOrder::Spatial);
}
template <class Mesh>
geodesic::Status buildMesh(const std::vector<double>& points,
                           const std::vector<std::int64_t>& triangles, Mesh& mesh, long) {
  return Mesh::build(points, triangles, mesh);
}
template <class Mesh>
auto meshVertexOf(const Mesh& mesh, long long point, int) -> decltype(mesh.meshVertex(point)) {
  return mesh.meshVertex(point);
}
template <class Mesh>
int meshVertexOf(const Mesh&, long long point, long) {
  return static_cast<int>(point);
}
// A pair of input point ids as mesh vertices (an id out of range is kept:
// the solver reports it).
VertexPair meshPair(const geodesic::TriangleMesh& mesh, const VertexPair& pair) {
  auto vertex = [&](int point) {
    return point >= 0 && point < mesh.numVertices() ? meshVertexOf(mesh, point, 0) : point;
  };
  return {vertex(pair.source), vertex(pair.target)};
}

std::vector<VertexPair> randomPairs(const geodesic::TriangleMesh& mesh, int count, unsigned seed,
                                    long long limit) {
  std::vector<int> surface;
  const int n = limit > 0 ? static_cast<int>(std::min<long long>(limit, mesh.numVertices()))
                          : mesh.numVertices();
  for (int point = 0; point < n; ++point) {  // input point ids
    if (mesh.vertexFace(meshVertexOf(mesh, point, 0)) != geodesic::TriangleMesh::kNone) {
      surface.push_back(point);
    }
  }
  std::vector<VertexPair> pairs;
  if (surface.size() < 2) return pairs;
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, surface.size() - 1);
  while (static_cast<int>(pairs.size()) < count) {
    const int a = surface[pick(rng)];
    int best = -1;
    double bestDistance = -1;
    for (int c = 0; c < 64; ++c) {
      const int b = surface[pick(rng)];
      const int va = meshVertexOf(mesh, a, 0), vb = meshVertexOf(mesh, b, 0);
      if (b == a || mesh.component(vb) != mesh.component(va)) continue;
      const double d = geodesic::norm2(mesh.position(vb) - mesh.position(va));
      if (d > bestDistance) bestDistance = d, best = b;
    }
    if (best >= 0) pairs.push_back({a, best});
  }
  return pairs;
}

// GeodesicSolver::memoryBytes() where the measured core has it (older
// commits do not), else -1.
template <class Solver>
auto solverBytes(const Solver& s, int) -> decltype(static_cast<long long>(s.memoryBytes())) {
  return static_cast<long long>(s.memoryBytes());
}
template <class Solver>
long long solverBytes(const Solver&, long) {
  return -1;
}

// GeodesicOptions::flipStarts where the measured core has it (older commits
// do not: they never flip).
template <class Options>
auto setFlips(Options& o, bool flips, int) -> decltype(void(o.flipStarts = flips)) {
  o.flipStarts = flips;
}
template <class Options>
void setFlips(Options&, bool, long) {}

std::string baseName(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

}  // namespace

int main(int argc, char** argv) {
  Args args;
  if (!parseArgs(argc, argv, args)) {
    std::fprintf(stderr,
                 "usage: %s --mesh FILE.obj [--pairs PAIRS.csv [--mesh-name NAME]] [--random N]"
                 " [--seed S] [--vertex-limit M] [--write-pairs OUT.csv] [--json OUT.json]"
                 " [--start edges|faces|best] [--global] [--budget S] [--quiet]"
                 " [--threads N [--rounds R]] [--leg-threads N] [--record-as METHOD]"
                 " [--no-flips]\n",
                 argv[0]);
    return 2;
  }
  const std::string meshName = args.meshName.empty() ? baseName(args.mesh) : args.meshName;

  std::vector<double> points;
  std::vector<std::int64_t> triangles;
  std::string error;
  auto t0 = Clock::now();
  if (!geodesic::bench::readObj(args.mesh, points, triangles, error)) {
    std::fprintf(stderr, "bench_geodesic: %s\n", error.c_str());
    return 1;
  }
  const double loadSeconds = secondsSince(t0);
  const long long rssBeforeBuild = geodesic::bench::residentBytes("VmRSS:");

  geodesic::TriangleMesh mesh;
  t0 = Clock::now();
  const geodesic::Status built = buildMesh(points, triangles, mesh, 0);
  const double buildSeconds = secondsSince(t0);
  if (!built.ok()) {
    std::fprintf(stderr, "bench_geodesic: %s: %s\n", args.mesh.c_str(), built.message.c_str());
    return 1;
  }
  const long long rssAfterBuild = geodesic::bench::residentBytes("VmRSS:");
  const double bytesPerTriangle = double(mesh.memoryBytes()) / std::max(1, mesh.numFaces());
  std::printf("mesh %s: %d vertices, %d triangles, %d edges (%d boundary, %d non-manifold)\n",
              meshName.c_str(), mesh.numVertices(), mesh.numFaces(), mesh.numEdges(),
              mesh.boundaryEdges(), mesh.nonManifoldEdges());
  std::printf("load %.3f s, topology build %.3f s (%.3f s per 1M triangles)\n", loadSeconds,
              buildSeconds, buildSeconds * 1e6 / std::max(1, mesh.numFaces()));
  std::printf("topology memory %.1f MB (%.1f bytes/triangle), RSS growth in build %.1f MB\n",
              mesh.memoryBytes() / 1e6, bytesPerTriangle, (rssAfterBuild - rssBeforeBuild) / 1e6);

  std::vector<VertexPair> pairs;
  if (!args.pairs.empty()) {
    if (!geodesic::bench::readPairs(args.pairs, meshName, pairs, error)) {
      std::fprintf(stderr, "bench_geodesic: %s\n", error.c_str());
      return 1;
    }
  } else {
    pairs = randomPairs(mesh, args.random, args.seed, args.vertexLimit);
  }
  if (!args.writePairs.empty() && !geodesic::bench::writePairs(args.writePairs, meshName, pairs)) {
    std::fprintf(stderr, "bench_geodesic: cannot write %s\n", args.writePairs.c_str());
    return 1;
  }

  std::vector<VertexPair> meshPairs;
  for (const VertexPair& pair : pairs) meshPairs.push_back(meshPair(mesh, pair));

  geodesic::GeodesicOptions options;
  options.start = args.start == "edges"   ? geodesic::StartPath::Edges
                  : args.start == "faces" ? geodesic::StartPath::AcrossFaces
                                          : geodesic::StartPath::BestOfBoth;
  options.global = args.global;
  options.legThreads = args.legThreads;
  setFlips(options, args.flips, 0);
  if (args.threads > 0) {
    return geodesic::bench::runBatchBenchmark(mesh, meshPairs, options, args.threads, args.rounds);
  }
  t0 = Clock::now();
  geodesic::GeodesicSolver solver(mesh);
  const double solverSeconds = secondsSince(t0);
  // The initial-path search's graph (vertex order, edge and across-face
  // arcs) is precomputation too: timed here, not inside the first path.
  t0 = Clock::now();
  solver.searchGraph();
  const double graphSeconds = secondsSince(t0);
  std::printf("search graph build %.3f s (%.3f s per 1M triangles)\n", graphSeconds,
              graphSeconds * 1e6 / std::max(1, mesh.numFaces()));
  std::vector<geodesic::bench::PathRecord> records;
  double firstPathMs = -1;
  long long windows = 0;
  if (!pairs.empty()) {
    // Warm-up, untimed in the table but reported: the solver's scratch memory
    // is touched and lazily built search data (links across faces) is made.
    t0 = Clock::now();
    solver.computePath({geodesic::SurfacePoint::atVertex(meshPairs[0].source),
                        geodesic::SurfacePoint::atVertex(meshPairs[0].target)},
                       options);
    firstPathMs = secondsSince(t0) * 1e3;
  }
  std::printf("solver construction %.3f s, first (warm-up) path %.3f ms\n", solverSeconds,
              firstPathMs);
  if (!args.quiet) std::printf("%5s %9s %9s %10s %20s %20s %5s %s\n", "pair", "source", "target",
                               "time_ms", "length", "initial_length", "iter", "status");
  const auto timedStart = Clock::now();
  long long skipped = 0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    if (args.budget > 0 && secondsSince(timedStart) > args.budget) {
      skipped = static_cast<long long>(pairs.size() - i);
      std::printf("budget of %.0f s spent: %lld pairs skipped\n", args.budget, skipped);
      break;
    }
    t0 = Clock::now();
    const geodesic::GeodesicResult r =
        solver.computePath({geodesic::SurfacePoint::atVertex(meshPairs[i].source),
                            geodesic::SurfacePoint::atVertex(meshPairs[i].target)},
                           options);
    geodesic::bench::PathRecord rec;
    rec.pair = pairs[i];
    rec.milliseconds = secondsSince(t0) * 1e3;
    rec.ok = r.status.ok() || r.status.code == geodesic::StatusCode::NotConverged;
    rec.length = r.length;
    rec.initialLength = r.initialLength;
    rec.error = r.status.message;
    rec.certified = r.globallyShortest;
    rec.iterations = r.iterations;
    windows += r.globalWindows;
    records.push_back(rec);
    if (!args.quiet) {
      const char* status = !r.status.ok()          ? r.status.message.c_str()
                           : args.global && r.globallyShortest ? "ok(certified)"
                           : args.global                        ? "ok(not certified)"
                           : r.locallyShortest                  ? "ok"
                                                                : "ok(not locally shortest)";
      std::printf("%5zu %9d %9d %10.3f %20.15g %20.15g %5d %s\n", i, rec.pair.source,
                  rec.pair.target, rec.milliseconds, rec.length, rec.initialLength, r.iterations,
                  status);
    }
  }
  std::vector<double> times;
  for (const auto& rec : records) times.push_back(rec.milliseconds);
  const long long peak = geodesic::bench::residentBytes("VmHWM:");
  const long long solverMemory = solverBytes(solver, 0);
  std::printf("paths %zu: median %.3f ms, p90 %.3f ms; peak RSS %.1f MB\n", records.size(),
              geodesic::bench::percentile(times, 50), geodesic::bench::percentile(times, 90),
              peak / 1e6);
  if (args.global) {
    int certified = 0;
    for (const auto& rec : records) certified += rec.certified;
    std::printf("global: %d of %zu certified, %.0f windows per path\n", certified, records.size(),
                records.empty() ? 0.0 : double(windows) / records.size());
  }
  if (solverMemory >= 0) {
    std::printf("solver memory %.1f MB (%.1f bytes/triangle); topology + solver %.1f bytes/triangle\n",
                solverMemory / 1e6, double(solverMemory) / std::max(1, mesh.numFaces()),
                double(solverMemory + mesh.memoryBytes()) / std::max(1, mesh.numFaces()));
  }

  if (!args.json.empty()) {
    geodesic::bench::RunInfo info;
    info.method = !args.recordAs.empty() ? args.recordAs : (args.global ? "ours-global" : "ours");
    info.mesh = meshName;
    info.vertices = mesh.numVertices();
    info.triangles = mesh.numFaces();
    info.loadSeconds = loadSeconds;
    info.setupSeconds = buildSeconds + graphSeconds;  // topology + precomputation
    info.memoryBytes = static_cast<long long>(mesh.memoryBytes());
    info.peakRssBytes = peak;
    info.solverMemoryBytes = solverMemory;
    info.firstPathMs = firstPathMs;
    info.skipped = skipped;
    if (!geodesic::bench::writeJson(args.json, info, records)) {
      std::fprintf(stderr, "bench_geodesic: cannot write %s\n", args.json.c_str());
      return 1;
    }
  }
  return 0;
}
