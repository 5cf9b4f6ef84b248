// Property-based test of the whole core: random meshes (the generators of
// test_meshes.h, randomly perturbed, with holes, degenerate and needle faces,
// flipped faces, unwelded and pinched vertices, non-manifold flaps and stray
// points) and random end points (vertices, edge points, face points, projected
// coordinates), waypoints and closed loops. Every result must satisfy the
// invariants of path_invariants.h, and every locally shortest claim is
// re-checked independently; every refusal must be one the input explains.
// On each mesh the starts' flips (flip_out.h) also shorten a start path
// between two random vertices, which must stay on the surface.
//
// Reproducing a failure: each case is generated from (master seed, case
// index) alone, and a failing assertion prints both. Run one case with
//   GEODESIC_FUZZ_CASE=<index> ./geodesic_core_tests --gtest_filter='Fuzz.*'
// (it prints the case's mesh and query). GEODESIC_FUZZ_SEED changes the master
// seed and GEODESIC_FUZZ_CASES the number of cases (default 10000).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "edge_path.h"
#include "flip_out.h"
#include "geodesic/geodesic_solver.h"
#include "geodesic/point_welding.h"
#include "input_surface_bounds.h"
#include "path_invariants.h"
#include "path_relaxer.h"
#include "steiner_graph.h"
#include "test_meshes.h"

namespace geodesic {
namespace {

using testing::MeshArrays;
using testing::Random;

long envOr(const char* name, long fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::strtol(v, nullptr, 10) : fallback;
}

int below(Random& rng, int n) { return std::min(n - 1, static_cast<int>(rng.uniform() * n)); }

MeshArrays baseMesh(Random& rng, std::ostream& what) {
  const unsigned seed = static_cast<unsigned>(rng.uniform() * 4294967295.0);
  switch (below(rng, 6)) {
    case 0: {
      const int n = 4 + below(rng, 17);
      what << "plane(" << n << ", " << seed << ")";
      return testing::planeWithRandomInteriorVertices(n, seed);
    }
    case 1: {
      const double r = rng.uniform(0.3, 2), h = rng.uniform(0.3, 3);
      const int around = 5 + below(rng, 20), rings = 1 + below(rng, 20);
      const bool open = rng.uniform() < 0.6;
      what << "cylinder(" << r << ", " << h << ", " << around << ", " << rings << ", " << open
           << ")";
      return testing::cylinder(r, h, around, rings, open);
    }
    case 2: {
      const int s = rng.uniform() < 0.1 ? 3 : below(rng, 3);
      what << "icosphere(" << s << ")";
      return testing::icosphere(s);
    }
    case 3: {
      const int n = 2 + below(rng, 19);
      what << "saddle(" << n << ")";
      return testing::saddle(n);
    }
    case 4: {
      const double r = rng.uniform(0.3, 2), h = rng.uniform(0.05, 3);
      const int around = 4 + below(rng, 17), rings = 1 + below(rng, 10);
      what << "cone(" << r << ", " << h << ", " << around << ", " << rings << ")";
      return testing::cone(r, h, around, rings);
    }
    default: {
      const int n = 1 + below(rng, 5);
      what << "cube(" << n << ")";
      return testing::unitCube(n);
    }
  }
}

double meanEdge(const MeshArrays& m) {
  double sum = 0;
  for (int f = 0; f < m.numFaces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      sum += distance(m.point(int(m.triangles[3 * f + k])),
                      m.point(int(m.triangles[3 * f + (k + 1) % 3])));
    }
  }
  return sum / (3.0 * std::max(1, m.numFaces()));
}

int addPoint(MeshArrays& m, const Vec3& p) {
  m.points.insert(m.points.end(), {p.x, p.y, p.z});
  return m.numVertices() - 1;
}

std::int64_t& corner(MeshArrays& m, int f, int k) { return m.triangles[3 * f + k]; }

// One random change to the mesh; appends what it did to `what`.
void mutate(MeshArrays& m, Random& rng, std::ostream& what) {
  if (m.numFaces() < 2) return;
  const double h = meanEdge(m);
  const int f = below(rng, m.numFaces()), k = below(rng, 3);
  const int a = int(corner(m, f, k)), b = int(corner(m, f, (k + 1) % 3)),
            c = int(corner(m, f, (k + 2) % 3));
  switch (below(rng, 11)) {
    case 0: {  // holes: delete random faces (faces, not points: points stay, unreferenced)
      const int count = 1 + below(rng, std::max(1, m.numFaces() / 8));
      for (int i = 0; i < count && m.numFaces() > 1; ++i) {
        const int g = below(rng, m.numFaces());
        m.triangles.erase(m.triangles.begin() + 3 * g, m.triangles.begin() + 3 * g + 3);
      }
      what << " holes(" << count << ")";
      break;
    }
    case 1: {  // degenerate: repeated index, collinear flap, or a T-junction crack
      const int type = below(rng, 3);
      if (type == 0) {
        m.triangles.insert(m.triangles.end(), {a, a, b});
      } else {
        const int mid = addPoint(m, m.point(a) * 0.5 + m.point(b) * 0.5);
        if (type == 1) {
          m.triangles.insert(m.triangles.end(), {a, mid, b});
        } else {  // split face f at the midpoint of ab, leaving the neighbour unsplit
          corner(m, f, (k + 1) % 3) = mid;
          m.triangles.insert(m.triangles.end(), {mid, b, c, a, b, mid});
        }
      }
      what << " degenerate(" << type << ")";
      break;
    }
    case 2: {  // needle: move corner c towards the opposite edge ab
      const Vec3 pa = m.point(a), ab = m.point(b) - pa;
      const double t = rng.uniform(0.05, 0.95);
      const Vec3 foot = pa + ab * t;
      const double scale = std::pow(10.0, -rng.uniform(3, 11));
      const Vec3 q = foot + (m.point(c) - foot) * scale;
      m.points[3 * c] = q.x;
      m.points[3 * c + 1] = q.y;
      m.points[3 * c + 2] = q.z;
      what << " needle(" << scale << ")";
      break;
    }
    case 3: {  // orientation: flip random faces
      int flipped = 0;
      for (int g = 0; g < m.numFaces(); ++g) {
        if (rng.uniform() < 0.3) {
          std::swap(corner(m, g, 1), corner(m, g, 2));
          ++flipped;
        }
      }
      what << " flip(" << flipped << ")";
      break;
    }
    case 4: {  // duplicated point: unweld a vertex in some of its faces
      const int copy = addPoint(m, m.point(a));
      for (int g = 0; g < m.numFaces(); ++g) {
        for (int j = 0; j < 3; ++j) {
          if (corner(m, g, j) == a && rng.uniform() < 0.5) corner(m, g, j) = copy;
        }
      }
      what << " unweld(" << a << ")";
      break;
    }
    case 5: {  // non-manifold edge: a flap on edge ab
      const Vec3 n = cross(m.point(b) - m.point(a), m.point(c) - m.point(a));
      const Vec3 tip = m.point(a) * 0.5 + m.point(b) * 0.5 + n / std::max(1e-300, norm(n)) * h;
      const int t = addPoint(m, tip);
      m.triangles.insert(m.triangles.end(), {a, b, t});
      what << " flap(" << a << "," << b << ")";
      break;
    }
    case 6: {  // pinch: weld a far vertex onto a (a non-manifold vertex)
      const int other = int(corner(m, below(rng, m.numFaces()), 0));
      if (other == a) break;
      for (auto& v : m.triangles) {
        if (v == other) v = a;
      }
      what << " pinch(" << other << "->" << a << ")";
      break;
    }
    case 7: {  // stray points, some with NaN coordinates (allowed when unreferenced)
      const double nan = std::numeric_limits<double>::quiet_NaN();
      addPoint(m, {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)});
      addPoint(m, {nan, 0, std::numeric_limits<double>::infinity()});
      what << " stray";
      break;
    }
    case 8: {  // a face listed twice (same or opposite orientation): a two-sided flap
      const bool flip = rng.uniform() < 0.5;
      m.triangles.insert(m.triangles.end(), {a, flip ? c : b, flip ? b : c});
      what << " twice(" << f << ")";
      break;
    }
    case 9: {  // near copies: a's fan split into copies moved by a few ulps of the mesh
      int copies = 0;
      double size = 0;
      for (double x : m.points) size = std::max(size, std::isfinite(x) ? std::fabs(x) : 0.0);
      for (int g = 0; g < m.numFaces(); ++g) {
        for (int j = 0; j < 3; ++j) {
          if (corner(m, g, j) != a || rng.uniform() < 0.5) continue;
          const double u = 8 * std::numeric_limits<double>::epsilon() * std::max(size, 1e-300);
          corner(m, g, j) = addPoint(m, m.point(a) + Vec3(rng.uniform(-u, u), rng.uniform(-u, u),
                                                          rng.uniform(-u, u)));
          ++copies;
        }
      }
      what << " nearcopies(" << a << "," << copies << ")";
      break;
    }
    default: {
      const double amount = rng.uniform(0.01, 0.4) * h;
      m = testing::perturbed(m, amount, static_cast<unsigned>(rng.uniform() * 4294967295.0));
      what << " perturb(" << amount << ")";
      break;
    }
  }
}

SurfacePoint randomPoint(const TriangleMesh& mesh, GeodesicSolver& solver, Random& rng,
                         std::ostream& what) {
  const double r = rng.uniform();
  if (r < 0.25) {
    const int v = below(rng, mesh.numVertices());
    what << " v" << v;
    return SurfacePoint::atVertex(v);
  }
  if (r < 0.45) {
    const int e = below(rng, mesh.numEdges());
    const double u = rng.uniform();
    const double t = u < 0.1 ? 0.0 : (u < 0.2 ? 1.0 : rng.uniform());
    what << " e" << e << "@" << t;
    return SurfacePoint::onEdge(e, t);
  }
  if (r < 0.7) {
    const int f = below(rng, mesh.numFaces());
    double w[3] = {rng.uniform(), rng.uniform(), rng.uniform()};
    const double u = rng.uniform();
    if (u < 0.2) w[below(rng, 3)] = 0;
    if (u < 0.05) w[(below(rng, 3))] = 0;
    double s = w[0] + w[1] + w[2];
    if (!(s > 0)) w[0] = s = 1;
    what << " f" << f << "(" << w[0] / s << "," << w[1] / s << "," << w[2] / s << ")";
    return SurfacePoint::inFace(f, w[0] / s, w[1] / s, w[2] / s);
  }
  // A coordinate anywhere in the (enlarged) bounding box, projected.
  Vec3 lo(1e300, 1e300, 1e300), hi(-1e300, -1e300, -1e300);
  for (int f = 0; f < mesh.numFaces(); ++f) {
    for (int v : mesh.faceVertices(f)) {
      const Vec3& p = mesh.position(v);
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
  }
  const Vec3 pad = (hi - lo) * 0.25;
  lo -= pad;
  hi += pad;
  // Braces: the three draws happen in order (a constructor's arguments would not).
  const Vec3 x{rng.uniform(lo.x, hi.x), rng.uniform(lo.y, hi.y), rng.uniform(lo.z, hi.z)};
  SurfacePoint p;
  const Status s = solver.projectToSurface(x, p);
  what << " proj(" << x.x << "," << x.y << "," << x.z << ")";
  return s.ok() ? p : SurfacePoint::atVertex(mesh.faceVertices(0)[0]);
}

// The global length against independent bounds, leg by leg: at least the
// straight line, at most the local mode's length and at most the shortest
// path in a Steiner graph on the same faces (both are real surface paths);
// every leg certified.
std::string checkGlobal(const TriangleMesh& mesh, GeodesicSolver& solver,
                        const std::vector<SurfacePoint>& ring, const GeodesicOptions& options,
                        const GeodesicResult& r, long index) {
  std::ostringstream why;
  why.precision(17);
  // Uncertified only for what the mesh leaves out of the input's surface;
  // the bounds below hold on the mesh either way.
  if (!r.globallyShortest && !testing::leftOutSurfaceExplains(mesh, r)) {
    why << "not certified: " << r.notGloballyShortestReason;
    return why.str();
  }
  GeodesicOptions local = options;
  local.global = false;
  local.closedLoop = false;
  GeodesicOptions global = local;
  global.global = true;
  double straight = 0;
  for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
    const GeodesicResult leg = solver.computePath({ring[i], ring[i + 1]}, global);
    const GeodesicResult other = solver.computePath({ring[i], ring[i + 1]}, local);
    const double line = distance(positionOf(mesh, ring[i]), positionOf(mesh, ring[i + 1]));
    straight += line;
    const double slack = 1e-12 * (1 + leg.length);
    if (leg.length < line - slack) why << "leg " << i << " shorter than the straight line; ";
    if (leg.length > other.length + slack) why << "leg " << i << " longer than the local mode; ";
    // The Steiner graph is quadratic per face: on every fourth case.
    if (index % 4 == 0) {
      const double steiner = testing::steinerDistance(mesh, ring[i], ring[i + 1], 3);
      if (leg.length > steiner + slack) {
        why << "leg " << i << " " << leg.length << " longer than the Steiner graph's "
            << steiner << "; ";
      }
    }
  }
  if (r.length < straight - 1e-12 * (1 + r.length)) why << "shorter than the straight lines";
  return why.str();
}

// No leg between two vertices is longer than the shortest path along the
// input's own edges (input_surface_bounds.h: unwelded, every triangle's
// edges, zero-length ones included), unless the mesh left a piece of the
// input out (lostFaces: a wire or a flat triangle it could not keep); and
// a certified one is no longer than the Steiner bound on those triangles.
std::string checkInputEdgeBound(const MeshArrays& input, const TriangleMesh& mesh,
                                const std::vector<SurfacePoint>& stops,
                                const GeodesicOptions& options, const GeodesicResult& r,
                                long index, int& checked) {
  if (!r.status.ok() || !mesh.lostFaces().empty()) return "";
  std::vector<SurfacePoint> ring = stops;
  if (options.closedLoop) ring.push_back(stops.front());
  if (r.legStarts.size() + 1 != ring.size()) return "";  // stops merged: legs unknown
  for (std::size_t i = 0; i + 1 < ring.size(); ++i) {
    if (ring[i].kind != SurfacePoint::Kind::Vertex || ring[i + 1].kind != SurfacePoint::Kind::Vertex)
      continue;
    const std::size_t first = r.legStarts[i];
    const std::size_t last = i + 1 < r.legStarts.size() ? r.legStarts[i + 1] : r.points.size() - 1;
    double leg = 0;
    for (std::size_t k = first; k < last; ++k) leg += distance(r.points[k].position, r.points[k + 1].position);
    const double edges =
        testing::edgeGraphDistances(input.points, input.triangles, ring[i].id)[ring[i + 1].id];
    ++checked;
    if (leg > edges * (1 + 1e-9) + 1e-9 * mesh.longestEdge()) {
      std::ostringstream why;
      why.precision(17);
      why << "leg " << i << " " << leg << " longer than the input's edge path " << edges;
      return why.str();
    }
    // Certified: no longer than a path over the input's own triangles (this
    // Steiner graph, quadratic per face and kept in maps, costs as much as
    // the rest of the case: on every 32nd).
    if (r.globallyShortest && index % 32 == 0) {
      const double steiner = testing::steinerGraphDistances(input.points, input.triangles,
                                                            ring[i].id, 2)[ring[i + 1].id];
      if (leg > steiner * (1 + 1e-9) + 1e-9 * mesh.longestEdge()) {
        std::ostringstream why;
        why.precision(17);
        why << "leg " << i << " certified " << leg << " longer than the Steiner bound on the "
            << "input's triangles " << steiner;
        return why.str();
      }
    }
  }
  return "";
}

struct Outcome {
  std::string failure;  // empty: every check passed
  bool converged = true;
  int flipOutsShortened = 0;  // 0 or 1: checkFlipOut's path was shortened
  int edgeBoundLegs = 0;      // legs checked against the input's edge path
};

// The flips of the starts (flip_out.h), which the solver uses only on long
// start paths, run here on every case's mesh from either start between two
// random vertices: the result keeps the end points, lies on the surface
// (valid points, testing::checkPoint; consecutive points in one face) and is
// no longer than the start path; a refusal leaves the path as it was.
std::string checkFlipOut(const TriangleMesh& mesh, Random& rng, int& shortened) {
  const int a = below(rng, mesh.numVertices()), b = below(rng, mesh.numVertices());
  if (a == b || mesh.vertexFace(a) == TriangleMesh::kNone ||
      mesh.vertexFace(b) == TriangleMesh::kNone || mesh.component(a) != mesh.component(b))
    return "";
  // Either start: the shortest edge path or the path with links across edges.
  const bool acrossFaces = rng.uniform() < 0.5;
  EdgePathSearch search(mesh);
  std::vector<SurfacePoint> path;
  double edgeLength = 0;
  if (!search.shortestPath(SurfacePoint::atVertex(a), SurfacePoint::atVertex(b), path, edgeLength,
                           acrossFaces)
           .ok())
    return "flip-out: no edge path between vertices of one component";
  const std::vector<SurfacePoint> before = path;
  const double lengthBefore = PathRelaxer::length(mesh, path);
  FlipOutShortener flipOut(mesh);
  const JointOrder order =
      rng.uniform() < 0.5 ? JointOrder::AlongThePath : JointOrder::SmallestAngleFirst;
  const FlipOutReport report = flipOut.shorten(path, 100000, order, {});
  if (!report.shortened) {
    if (path.size() != before.size()) return "flip-out: a refusal changed the path";
    return "";
  }
  if (path.front().kind != SurfacePoint::Kind::Vertex || path.front().id != a ||
      path.back().kind != SurfacePoint::Kind::Vertex || path.back().id != b)
    return "flip-out: the end points moved";
  for (std::size_t i = 0; i < path.size(); ++i) {
    const std::string bad = testing::checkPoint(mesh, path[i]);
    if (!bad.empty()) return "flip-out: point " + std::to_string(i) + ": " + bad;
    if (i > 0 && !shareFace(mesh, path[i - 1], path[i]))
      return "flip-out: consecutive points in no common face";
  }
  const double lengthAfter = PathRelaxer::length(mesh, path);
  // Exactly: shorten checks the traced length itself.
  if (!(lengthAfter <= lengthBefore)) return "flip-out: the path got longer";
  shortened = 1;
  return "";
}

Outcome runCase(unsigned master, long index, bool verbose) {
  Random rng(master * 2654435761u + static_cast<unsigned>(index) * 40503u + 1u);
  std::ostringstream what;
  what.precision(17);
  MeshArrays arrays = baseMesh(rng, what);
  const int mutations = below(rng, 4);
  for (int i = 0; i < mutations; ++i) mutate(arrays, rng, what);
  Outcome out;
  auto fail = [&](const std::string& why) {
    out.failure = why + "\n  case: " + what.str();
    return out;
  };
  // Half the cases welded as the front ends do (the default MergeTolerance):
  // near copies then join; the input's own arrays stay for the bound below.
  std::vector<std::int64_t> triangles = arrays.triangles;
  if (rng.uniform() < 0.5) {
    const PointWelding welding = weldCoincidentPoints(
        arrays.points, absoluteMergeTolerance(arrays.points, kDefaultMergeTolerance));
    applyWelding(welding, triangles);
    what << " welded(" << welding.weldedPoints << ")";
  }
  TriangleMesh mesh;
  const Status built = TriangleMesh::build(arrays.points, triangles, mesh);
  if (!built.ok()) {
    // Only possible refusal here: every face deleted or degenerate.
    if (built.code != StatusCode::InvalidMesh || built.message.empty())
      return fail("bad build status");
    return out;
  }
  GeodesicSolver solver(mesh);
  std::vector<SurfacePoint> stops;
  const int count = rng.uniform() < 0.7 ? 2 : 3 + below(rng, 3);
  what << " |";
  for (int i = 0; i < count; ++i) stops.push_back(randomPoint(mesh, solver, rng, what));
  GeodesicOptions options;
  options.closedLoop = rng.uniform() < 0.15;
  const double u = rng.uniform();
  options.maxIterations =
      u < 0.02 ? -below(rng, 3) : (u < 0.15 ? 1 + below(rng, 5) : (u < 0.3 ? 50 : 1000));
  options.start = static_cast<StartPath>(below(rng, 3));
  options.relax = rng.uniform() < 0.95;
  const double tol = rng.uniform();
  options.lengthTolerance =
      tol < 0.1 ? 1e-6 : (tol < 0.12 ? std::numeric_limits<double>::quiet_NaN() : 0);
  // Drawn last, so that every case keeps the mesh and query it had before.
  options.global = rng.uniform() < 0.4;
  what << " | loop " << options.closedLoop << " cap " << options.maxIterations << " start "
       << int(options.start) << " relax " << options.relax << " tol " << options.lengthTolerance
       << " global " << options.global;
  if (verbose) std::printf("%s\n", what.str().c_str());

  const GeodesicResult r = solver.computePath(stops, options);
  if (verbose) {
    std::printf("status %d '%s', %zu points, length %.17g, initial %.17g, passes %d, shortest %d\n",
                int(r.status.code), r.status.message.c_str(), r.points.size(), r.length,
                r.initialLength, r.iterations, int(r.locallyShortest));
    const char* kinds[] = {"vertex", "edge", "face"};
    for (const PathPoint& p : r.points) {
      std::printf("  %s %d (%.17g, %.17g, %.17g) at (%.17g, %.17g, %.17g)\n",
                  kinds[int(p.where.kind)], p.where.id, p.where.coords[0], p.where.coords[1],
                  p.where.coords[2], p.position.x, p.position.y, p.position.z);
    }
  }
  const std::string broken = testing::checkResult(mesh, stops, options.closedLoop, r);
  if (!broken.empty()) return fail(broken);
  const std::string longer = checkInputEdgeBound(arrays, mesh, stops, options, r, index,
                                                 out.edgeBoundLegs);
  if (!longer.empty()) return fail(longer);
  // Its random vertices are drawn after the query's.
  const std::string flipBroken = checkFlipOut(mesh, rng, out.flipOutsShortened);
  if (!flipBroken.empty()) return fail(flipBroken);

  // Which refusals the input explains. A waypoint at the same surface point
  // as the one before it adds no leg (GeodesicSolver::pathStops): the ring
  // is of the others. Coincident points are the same point only within a
  // common face (the copies of an unwelded point are not).
  auto same = [&](const SurfacePoint& a, const SurfacePoint& b) {
    return distance(positionOf(mesh, a), positionOf(mesh, b)) == 0 && shareFace(mesh, a, b);
  };
  bool unused = false, apart = false;
  std::vector<SurfacePoint> ring;
  for (const SurfacePoint& p : stops) {
    unused |= p.kind == SurfacePoint::Kind::Vertex && mesh.vertexFace(p.id) == TriangleMesh::kNone;
    if (unused) continue;
    const SurfacePoint stop = simplify(mesh, p);
    if (ring.empty() || !same(ring.back(), stop)) ring.push_back(stop);
  }
  if (options.closedLoop && ring.size() > 1 && same(ring.back(), ring.front())) ring.pop_back();
  // All one point: a loop through it is refused, a path is that point.
  const bool onePoint = !unused && ring.size() == 1;
  if (options.closedLoop && !ring.empty()) ring.push_back(ring.front());
  for (std::size_t i = 0; !unused && i + 1 < ring.size(); ++i) {
    const SurfacePoint& a = ring[i];
    const SurfacePoint& b = ring[i + 1];
    const int va = a.kind == SurfacePoint::Kind::Vertex
                       ? a.id
                       : (a.kind == SurfacePoint::Kind::Edge ? mesh.edgeVertices(a.id)[0]
                                                             : mesh.faceVertices(a.id)[0]);
    const int vb = b.kind == SurfacePoint::Kind::Vertex
                       ? b.id
                       : (b.kind == SurfacePoint::Kind::Edge ? mesh.edgeVertices(b.id)[0]
                                                             : mesh.faceVertices(b.id)[0]);
    apart |= mesh.component(va) != mesh.component(vb);
  }
  if (!r.status.ok()) {
    const bool explained =
        (r.status.code == StatusCode::InvalidEndpoint && (unused || (onePoint && options.closedLoop))) ||
                           (r.status.code == StatusCode::Disconnected && apart && !unused);
    if (!explained) return fail("unexplained refusal: " + r.status.message);
    return out;
  }
  if (unused) return fail("a point off the surface was accepted");
  if (onePoint && options.closedLoop) return fail("a closed loop through one point was accepted");
  if (apart) return fail("a path joined two components");
  if (onePoint) return out;  // checkResult found the one point, of length 0
  const int legs = static_cast<int>(ring.size()) - 1;
  // Two relaxations per leg (two starts), and in the global mode the polish
  // of a path the exact search found.
  const int relaxationsPerLeg = options.global ? 3 : 2;
  if (r.iterations > relaxationsPerLeg * legs * std::max(0, options.maxIterations))
    return fail("iteration cap exceeded");
  if (options.relax && r.locallyShortest) {
    const std::string notShortest = testing::checkLocallyShortest(mesh, r);
    if (!notShortest.empty()) return fail("claimed locally shortest, but " + notShortest);
  }
  out.converged = r.locallyShortest || !options.relax || options.maxIterations < 1000 ||
                  options.lengthTolerance > 0;
  if (options.global && options.relax) {
    const std::string broken = checkGlobal(mesh, solver, ring, options, r, index);
    if (!broken.empty()) return fail(broken);
  }
  // The solver's scratch memory must not leak state between queries.
  if (index % 8 == 0) {
    const GeodesicResult again = solver.computePath(stops, options);
    if (again.length != r.length || again.points.size() != r.points.size()) {
      return fail("the same query gave a different answer the second time");
    }
  }
  return out;
}

TEST(Fuzz, RandomMeshesAndEndPointsKeepEveryInvariant) {
  const unsigned master = static_cast<unsigned>(envOr("GEODESIC_FUZZ_SEED", 20240607));
  const long only = envOr("GEODESIC_FUZZ_CASE", -1);
  const long cases = only >= 0 ? 1 : envOr("GEODESIC_FUZZ_CASES", 10000);
  int failures = 0, unconverged = 0, flipOutsShortened = 0, edgeBoundLegs = 0;
  double slowest = 0;
  long slowestCase = -1;
  const auto begin = std::chrono::steady_clock::now();
  for (long n = 0; n < cases && failures < 20; ++n) {
    const long index = only >= 0 ? only : n;
    const auto t0 = std::chrono::steady_clock::now();
    const Outcome o = runCase(master, index, only >= 0);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (seconds > slowest) {
      slowest = seconds;
      slowestCase = index;
    }
    flipOutsShortened += o.flipOutsShortened;
    edgeBoundLegs += o.edgeBoundLegs;
    if (!o.converged) {
      ++unconverged;
      ADD_FAILURE() << "case " << index << " (GEODESIC_FUZZ_SEED=" << master
                    << " GEODESIC_FUZZ_CASE=" << index << "): not converged in 1000 passes";
    }
    if (!o.failure.empty()) {
      ++failures;
      ADD_FAILURE() << "case " << index << " (GEODESIC_FUZZ_SEED=" << master
                    << " GEODESIC_FUZZ_CASE=" << index << "): " << o.failure;
    }
  }
  const double total =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  std::printf("[fuzz] %ld cases, seed %u, %.2f s; slowest case %ld took %.3f s; %d start paths "
              "shortened by flips; %d legs no longer than the input's edge path\n", cases, master,
              total, slowestCase, slowest, flipOutsShortened, edgeBoundLegs);
  // A case that takes this long is a hang in the making, not a slow machine.
  EXPECT_LT(slowest, 5.0) << "case " << slowestCase;
  EXPECT_EQ(unconverged, 0);
  // The flip-out check must not become vacuous (every path refused).
  if (cases >= 1000) EXPECT_GT(flipOutsShortened, cases / 10);
}

}  // namespace
}  // namespace geodesic
