// surfacegeodesics._core: the geodesic core for Python (nanobind). One Mesh
// object holds the topology and the solver, so that many queries reuse them;
// the checks and sentences are those of geodesic/front_end.h, shared with the
// VTK filter. Errors raise ValueError; the GIL is released while the core
// works. The Python modules around it (surfacegeodesics.mesh, .vtk_filter)
// give the user-facing API.
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/array.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/tuple.h>
#include <nanobind/stl/vector.h>

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "geodesic/batch_paths.h"
#include "geodesic/default_endpoints.h"
#include "geodesic/front_end.h"
#include "geodesic/geodesic_solver.h"
#include "geodesic/point_welding.h"
#include "geodesic/polygon_triangulation.h"

namespace nb = nanobind;

namespace {

using PointsIn = nb::ndarray<const double, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;
using TrianglesIn = nb::ndarray<const std::int64_t, nb::shape<-1, 3>, nb::c_contig, nb::device::cpu>;
using IdsIn = nb::ndarray<const std::int64_t, nb::ndim<1>, nb::c_contig, nb::device::cpu>;
// (label for messages, is a coordinate, vertex id, coordinate)
using Waypoint = std::tuple<std::string, bool, long long, std::array<double, 3>>;

// A numpy array that owns `values` (moved to the heap), `columns` per row.
template <typename T>
nb::object toNumpy(std::vector<T>&& values, std::size_t columns) {
  auto* owned = new std::vector<T>(std::move(values));
  nb::capsule owner(owned, [](void* p) noexcept { delete static_cast<std::vector<T>*>(p); });
  const std::size_t rows = columns ? owned->size() / columns : 0;
  if (columns == 1) {
    return nb::cast(nb::ndarray<nb::numpy, T>(owned->data(), {rows}, owner));
  }
  return nb::cast(nb::ndarray<nb::numpy, T>(owned->data(), {rows, columns}, owner));
}

template <typename T, std::size_t N>
std::vector<T> flatten(const std::vector<std::array<T, N>>& rows) {
  std::vector<T> flat;
  flat.reserve(rows.size() * N);
  for (const auto& row : rows) {
    flat.insert(flat.end(), row.begin(), row.end());
  }
  return flat;
}

class Mesh {
 public:
  Mesh(PointsIn points, TrianglesIn triangles) {
    std::vector<double> flatPoints(points.data(), points.data() + points.size());
    std::vector<std::int64_t> flatTriangles(triangles.data(), triangles.data() + triangles.size());
    geodesic::Status status;
    {
      nb::gil_scoped_release release;
      status = geodesic::buildFrontEndMesh(flatPoints, flatTriangles, mesh_, warnings_);
      if (status.ok()) {
        batch_ = std::make_unique<geodesic::PathBatch>(mesh_);
      }
    }
    if (!status.ok()) {
      throw nb::value_error(status.message.c_str());
    }
  }

  int numVertices() const { return mesh_.numVertices(); }
  int numFaces() const { return mesh_.numFaces(); }
  const std::vector<std::string>& warnings() const { return warnings_; }

  // geodesic::findDefaultEndpoints: two vertices far apart on the largest
  // connected piece, (-1, -1) for a mesh without faces.
  std::tuple<int, int> defaultEndpoints() const {
    const geodesic::DefaultEndpoints ends = geodesic::findDefaultEndpoints(mesh_);
    if (ends.start == geodesic::TriangleMesh::kNone) {
      return {-1, -1};
    }
    // As input point ids, as the vertex-id waypoints are given.
    return {static_cast<int>(mesh_.inputVertex(ends.start)), static_cast<int>(mesh_.inputVertex(ends.end))};
  }

  // With coincident points welded (weld_coincident_points), vertex-id
  // waypoints stand for the vertex of their representative, as in the filter.
  void setWelding(IdsIn representative) {
    representative_.assign(representative.data(), representative.data() + representative.size());
  }

  // The path through `waypoints`; `source` names them in errors, as the
  // filter does ("StartVertex/EndVertex", "Waypoints", ...).
  nb::dict compute(const std::vector<Waypoint>& waypoints, const std::string& source,
                   bool closedLoop, bool relax, bool global, int maxIterations,
                   double lengthTolerance, nb::object progress, int threads) {
    geodesic::GeodesicOptions options;
    options.maxIterations = maxIterations;
    options.lengthTolerance = lengthTolerance;
    options.closedLoop = closedLoop;
    options.relax = relax;
    options.global = global && relax;  // as the filter: no global mode for the initial path
    // The legs run on `threads` threads (batch_paths.h), the progress
    // callback on this one only.
    geodesic::BatchOptions batchOptions;
    batchOptions.threads = threads;
    if (!progress.is_none()) {
      // Called from the solver without the GIL: take it for the callback.
      batchOptions.progress = [progress](double fraction) {
        nb::gil_scoped_acquire acquire;
        return nb::cast<bool>(progress(fraction));
      };
    }
    geodesic::GeodesicResult result;
    std::string error;
    {
      // One query at a time on this mesh: the solver's scratch (and the
      // projection's) is not shared between threads. The GIL goes first, so
      // that a thread waiting here does not hold it from the progress
      // callback of the query running.
      nb::gil_scoped_release release;
      std::lock_guard<std::mutex> oneQuery(queryMutex_);
      std::vector<geodesic::SurfacePoint> points;
      for (const Waypoint& w : waypoints) {
        const std::string& label = std::get<0>(w);
        const geodesic::Status status =
            std::get<1>(w) ? geodesic::addCoordinateWaypoint(batch_->solver(), std::get<3>(w).data(), label, points)
                           : geodesic::addVertexWaypoint(mesh_, std::get<2>(w), label, points, standsFor(std::get<2>(w)));
        if (!status.ok()) {
          error = status.message;
          break;
        }
      }
      if (error.empty() && points.size() < 2) {
        error = geodesic::tooFewWaypointsMessage(source, points.size());
      }
      if (error.empty()) {
        result = batch_->computePaths({{points, options}}, batchOptions).front();
      }
    }
    if (!error.empty()) {
      throw nb::value_error(error.c_str());
    }
    const bool notConverged = result.status.code == geodesic::StatusCode::NotConverged;
    if (!result.status.ok() && !notConverged) {
      throw nb::value_error(geodesic::pathFailureMessage(source, result.status).c_str());
    }
    // Cancelled: no path, and the caller raises this error (without the
    // advice of a path the iteration cap stopped).
    const bool cancelled = notConverged && result.points.empty();
    nb::dict d = toDict(result, notConverged && !cancelled);
    const bool uncertified = options.global && !result.globallyShortest && !result.points.empty();
    d["global_warning"] = uncertified ? nb::cast(geodesic::notGloballyShortestWarning(result)) : nb::none();
    if (cancelled) {
      d["error"] = "The path for " + source + " was cancelled by the progress callback: no path was computed.";
    }
    return d;
  }

 private:
  long long standsFor(long long id) const {
    const bool inRange = id >= 0 && id < mesh_.numVertices();
    return inRange && !representative_.empty() ? representative_[id] : -1;
  }

  nb::dict toDict(const geodesic::GeodesicResult& result, bool notConverged) const {
    geodesic::PathElements elements = geodesic::describePath(result, mesh_);
    std::vector<double> positions;
    positions.reserve(3 * result.points.size());
    for (const geodesic::PathPoint& p : result.points) {
      positions.insert(positions.end(), {p.position.x, p.position.y, p.position.z});
    }
    nb::dict d;
    d["points"] = toNumpy(std::move(positions), 3);
    d["element_type"] = toNumpy(std::move(elements.type), 1);
    d["element"] = toNumpy(std::move(elements.element), 1);
    d["element_vertices"] = toNumpy(flatten(elements.vertices), 3);
    d["weights"] = toNumpy(flatten(elements.weights), 3);
    d["arc_length"] = toNumpy(std::move(elements.arcLength), 1);
    d["leg_starts"] = toNumpy(std::vector<std::int64_t>(result.legStarts.begin(), result.legStarts.end()), 1);
    d["length"] = result.length;
    d["initial_length"] = result.initialLength;
    d["iterations"] = result.iterations;
    d["locally_shortest"] = result.locallyShortest;
    d["not_shortest_reason"] = result.notShortestReason;
    d["globally_shortest"] = result.globallyShortest;
    d["not_globally_shortest_reason"] = result.notGloballyShortestReason;
    d["warning"] = notConverged ? nb::cast(geodesic::notConvergedWarning(result)) : nb::none();
    return d;
  }

  geodesic::TriangleMesh mesh_;
  std::unique_ptr<geodesic::PathBatch> batch_;  // its solvers refer to mesh_
  std::vector<std::string> warnings_;
  std::vector<std::int64_t> representative_;  // empty: no welding
  std::mutex queryMutex_;
};

// geodesic::weldCoincidentPoints: (representative of each point, welded count).
// `tolerance`: relative to the diagonal of the points' box (MergeTolerance).
std::tuple<nb::object, std::int64_t> weldPoints(PointsIn points, double tolerance) {
  std::vector<double> flat(points.data(), points.data() + points.size());
  geodesic::PointWelding welding;
  {
    nb::gil_scoped_release release;
    welding = geodesic::weldCoincidentPoints(flat, geodesic::absoluteMergeTolerance(flat, tolerance));
  }
  return {toNumpy(std::move(welding.representative), 1), welding.weldedPoints};
}

// geodesic::applyWelding: the triangles with every corner replaced by its representative.
nb::object applyWelding(IdsIn representative, TrianglesIn triangles) {
  geodesic::PointWelding welding;
  welding.representative.assign(representative.data(), representative.data() + representative.size());
  std::vector<std::int64_t> flat(triangles.data(), triangles.data() + triangles.size());
  geodesic::applyWelding(welding, flat);
  return toNumpy(std::move(flat), 3);
}

// geodesic::triangulatePolygons on a VTK cell array (offsets, connectivity):
// (triangles, polygon of each triangle, fanned, skipped), the C++ filter's triangles.
std::tuple<nb::object, nb::object, std::int64_t, std::int64_t> triangulatePolygons(
    PointsIn points, IdsIn offsets, IdsIn connectivity) {
  // The core trusts its cell array: one that would read past its
  // connectivity is refused here.
  const std::int64_t* o = offsets.data();
  bool valid = offsets.size() > 0 && o[0] >= 0 && o[offsets.size() - 1] <= static_cast<std::int64_t>(connectivity.size());
  for (std::size_t p = 1; valid && p < offsets.size(); ++p) valid = o[p] >= o[p - 1];
  if (!valid) {
    throw nb::value_error("The cell array's offsets do not index its connectivity: they must rise from 0 to at most its length.");
  }
  geodesic::PolygonTriangles out;
  {
    nb::gil_scoped_release release;
    out = geodesic::triangulatePolygons(points.data(), static_cast<std::int64_t>(points.shape(0)),
                                        offsets.data(), offsets.size() - 1, connectivity.data());
  }
  return {toNumpy(std::move(out.triangles), 3), toNumpy(std::move(out.polygon), 1), out.fanned, out.skipped};
}

}  // namespace

NB_MODULE(_core, m) {
  m.doc() = "The SurfaceGeodesics core (C++17) for Python; use surfacegeodesics.GeodesicMesh.";
  // A filter held by a VTK or ParaView pipeline still owns its Mesh when
  // the interpreter exits (pvpython does not free its proxies): not a leak
  // worth a warning.
  nb::set_leak_warnings(false);
  m.def("no_surface_message", &geodesic::noSurfaceMessage,
        "The filter's error for an input without polygons or strips.");
  m.def("length_annotation_text", &geodesic::lengthAnnotationText, nb::arg("length"),
        nb::arg("globally_shortest"), nb::arg("locally_shortest"),
        "The filter's length annotation: 'Geodesic length: L (verdict)'.");
  m.def("fanned_polygons_warning", &geodesic::fannedPolygonsWarning,
        "The filter's warning for polygons ear clipping refused (fanned).");
  m.def("weld_coincident_points", &weldPoints, nb::arg("points"), nb::arg("tolerance") = 0.0,
        "(representative, welded): the smallest index of the points welded with each point (within "
        "`tolerance` times the box's diagonal; 0: exactly equal coordinates).");
  m.attr("DEFAULT_MERGE_TOLERANCE") = geodesic::kDefaultMergeTolerance;
  m.def("apply_welding", &applyWelding, nb::arg("representative"), nb::arg("triangles"),
        "The triangles with their corners welded to the representatives.");
  m.def("triangulate_polygons", &triangulatePolygons, nb::arg("points"), nb::arg("offsets"),
        nb::arg("connectivity"),
        "(triangles, polygon, fanned, skipped): the polygons of a cell array ear-clipped (fanned if refused).");
  nb::class_<Mesh>(m, "Mesh")
      .def(nb::init<PointsIn, TrianglesIn>(), nb::arg("points"), nb::arg("triangles"))
      .def_prop_ro("num_vertices", &Mesh::numVertices)
      .def_prop_ro("num_faces", &Mesh::numFaces)
      .def_prop_ro("warnings", &Mesh::warnings)
      .def("set_welding", &Mesh::setWelding, nb::arg("representative"))
      .def("default_endpoints", &Mesh::defaultEndpoints)
      .def("compute", &Mesh::compute, nb::arg("waypoints"), nb::arg("source"),
           nb::arg("closed_loop"), nb::arg("relax"), nb::arg("global_"), nb::arg("max_iterations"),
           nb::arg("length_tolerance"), nb::arg("progress").none(), nb::arg("threads") = 0);
}
