// vtkSurfaceGeodesicPath in real VTK pipelines: reader -> filter -> writer,
// lengths against geometry (planes, spheres) and against the core, and the
// endpoint precedence (what an Update reuses: TestSurfaceGeodesicPathUpdates.cxx).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "FilterTestUtilities.h"

#include "vtkAppendPolyData.h"
#include "vtkCell.h"
#include "vtkCellArray.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkStripper.h"
#include "vtkSurfaceGeodesicPath.h"
#include "vtkTriangleFilter.h"
#include "vtkXMLPolyDataReader.h"

namespace
{
const double kPi = 3.14159265358979323846;

// Point on the unit sphere at latitude/longitude in degrees.
void OnSphere(double latitude, double longitude, double r, double x[3])
{
  const double la = latitude * kPi / 180, lo = longitude * kPi / 180;
  x[0] = r * std::cos(la) * std::cos(lo);
  x[1] = r * std::cos(la) * std::sin(lo);
  x[2] = r * std::sin(la);
}

vtkSmartPointer<vtkPolyData> PointsOnly(const std::vector<std::array<double, 3>>& xs)
{
  vtkNew<vtkPoints> points;
  for (const auto& x : xs)
  {
    points->InsertNextPoint(x.data());
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  return data;
}
} // namespace

// North to south pole of a UV sphere read from a file: the shortest path on
// an inscribed convex polyhedron is at most the great-circle length (the
// nearest-point projection onto a convex body shortens curves).
TEST(SurfaceGeodesicPath, SpherePolesThroughFiles)
{
  WriteAndRead(MakeSphere(1.0, 64, 32), "sphere_64_32.vtp");
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(TestOutputPath("sphere_64_32.vtp").c_str());
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  filter->SetStartVertex(0); // vtkSphereSource: north pole
  filter->SetEndVertex(1);   // south pole
  vtkSmartPointer<vtkPolyData> path = RunToFile(filter, "path_sphere_poles.vtp");
  reader->Update();
  vtkPolyData* surface = reader->GetOutput();
  CheckPathInvariants(path, surface);

  const double length = FieldValue(path, "GeodesicLength");
  EXPECT_LE(length, kPi + 1e-9);
  EXPECT_GT(length, 0.998 * kPi);
  EXPECT_LE(length, FieldValue(path, "InitialPathLength") + 1e-12);
  EXPECT_EQ(FieldValue(path, "LocallyShortest"), 1);
  double first[3], last[3];
  path->GetPoint(0, first);
  path->GetPoint(path->GetNumberOfPoints() - 1, last);
  EXPECT_NEAR(first[2], 1.0, 1e-12);
  EXPECT_NEAR(last[2], -1.0, 1e-12);

  geodesic::GeodesicResult core = CorePath(surface,
    { geodesic::SurfacePoint::atVertex(0), geodesic::SurfacePoint::atVertex(1) }, {});
  ASSERT_TRUE(core.status.ok()) << core.status.message;
  EXPECT_NEAR(length, core.length, 1e-12);
  EXPECT_EQ(path->GetNumberOfPoints(), static_cast<vtkIdType>(core.points.size()));
}

// Two points at latitude 45 degrees, 90 degrees apart: the great circle is
// pi/3 long and leaves the latitude circle, so the edge path is longer.
TEST(SurfaceGeodesicPath, PickedPointsFollowTheGreatCircle)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(32);
  sphere->SetRadius(1.0);
  double a[3], b[3];
  OnSphere(45, 0, 1.0, a);
  OnSphere(45, 90, 1.0, b);
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputConnection(sphere->GetOutputPort());
  filter->UseCoordinatesOn();
  filter->SetStartPoint(a);
  filter->SetEndPoint(b);
  vtkSmartPointer<vtkPolyData> path = RunToFile(filter, "path_sphere_latitude45.vtp");
  CheckPathInvariants(path, sphere->GetOutput());
  EXPECT_EQ(filter->GetEndpointSource(), 4);

  const double gc = GreatCircle(a, b, 1.0);
  EXPECT_NEAR(gc, kPi / 3, 1e-12);
  const double length = FieldValue(path, "GeodesicLength");
  EXPECT_LE(length, gc + 1e-9);
  EXPECT_GT(length, 0.99 * gc);
  EXPECT_LE(length, FieldValue(path, "InitialPathLength") + 1e-12);
  EXPECT_EQ(FieldValue(path, "LocallyShortest"), 1);
  // Picked points are projected, not snapped: the ends lie inside faces.
  vtkDataArray* type = path->GetPointData()->GetArray("ElementType");
  EXPECT_NE(type->GetTuple1(0), 0);
  EXPECT_NE(type->GetTuple1(path->GetNumberOfPoints() - 1), 0);
}

// On a plane the geodesic is the straight segment, whatever the mesh:
// quads (triangulated by the filter) and triangle strips give sqrt(5).
TEST(SurfaceGeodesicPath, PlaneDiagonalIsStraightForQuadsAndStrips)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(0, 0, 0);
  plane->SetPoint1(2, 0, 0);
  plane->SetPoint2(0, 1, 0);
  plane->SetResolution(7, 5);
  plane->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkStripper> stripper;
  stripper->SetInputConnection(triangles->GetOutputPort());
  stripper->Update();
  ASSERT_GT(stripper->GetOutput()->GetNumberOfStrips(), 0);

  vtkAlgorithm* inputs[] = { plane, stripper };
  for (vtkAlgorithm* input : inputs)
  {
    vtkNew<vtkSurfaceGeodesicPath> filter;
    filter->SetInputConnection(input->GetOutputPort());
    filter->UseCoordinatesOn();
    filter->SetStartPoint(0, 0, 0);
    filter->SetEndPoint(2, 1, 0);
    filter->Update();
    vtkPolyData* path = filter->GetOutput();
    CheckPathInvariants(path, vtkPolyData::SafeDownCast(input->GetOutputDataObject(0)));
    EXPECT_NEAR(FieldValue(path, "GeodesicLength"), std::sqrt(5.0), 1e-9);
    EXPECT_GT(FieldValue(path, "InitialPathLength"), std::sqrt(5.0) + 1e-3);
    for (vtkIdType i = 0; i < path->GetNumberOfPoints(); ++i)
    {
      double x[3];
      path->GetPoint(i, x);
      EXPECT_NEAR(x[1], 0.5 * x[0], 1e-9) << "point " << i;
    }
  }
}

TEST(SurfaceGeodesicPath, OutputInitialPathGivesTheEdgePath)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetPoint1(2, 0, 0);
  plane->SetPoint2(0, 1, 0);
  plane->SetOrigin(0, 0, 0);
  plane->SetResolution(7, 5);
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputConnection(plane->GetOutputPort());
  filter->SetStartVertex(0);
  filter->SetEndVertex(8 * 6 - 1);
  filter->OutputInitialPathOn();
  filter->Update();
  vtkPolyData* path = filter->GetOutput();
  CheckPathInvariants(path, plane->GetOutput());
  const double initial = FieldValue(path, "GeodesicLength");
  EXPECT_NEAR(initial, FieldValue(path, "InitialPathLength"), 1e-12);
  vtkDataArray* type = path->GetPointData()->GetArray("ElementType");
  for (vtkIdType i = 0; i < path->GetNumberOfPoints(); ++i)
  {
    EXPECT_EQ(type->GetTuple1(i), 0) << "edge paths run through vertices only";
  }
  filter->OutputInitialPathOff();
  filter->Update();
  EXPECT_NEAR(FieldValue(filter->GetOutput(), "GeodesicLength"), std::sqrt(5.0), 1e-9);
  EXPECT_GT(initial, std::sqrt(5.0) + 1e-3);
}

// Port 1 beats Waypoints, which beat WaypointIds, which beat the start/end
// settings; legs share their waypoints.
TEST(SurfaceGeodesicPath, EndpointPrecedenceAndWaypointLegs)
{
  vtkSmartPointer<vtkPolyData> surface = MakeSphere(2.0, 48, 24);
  std::array<double, 3> w0, w1, w2;
  OnSphere(10, 0, 2.0, w0.data());
  OnSphere(20, 60, 2.0, w1.data());
  OnSphere(-10, 120, 2.0, w2.data());
  const double legs = GreatCircle(w0.data(), w1.data(), 2.0) + GreatCircle(w1.data(), w2.data(), 2.0);

  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputData(surface);
  filter->SetStartVertex(0);
  filter->SetEndVertex(1);
  filter->UseCoordinatesOn();
  filter->SetStartPoint(0, 0, 2);
  filter->SetEndPoint(0, 0, -2);
  filter->AddWaypointId(0);
  filter->AddWaypointId(1);
  vtkNew<vtkPoints> waypoints;
  waypoints->InsertNextPoint(w2.data());
  waypoints->InsertNextPoint(w0.data());
  filter->SetWaypoints(waypoints);
  filter->SetWaypointsData(PointsOnly({ w0, w1, w2 }));
  filter->SplitLegsOn();
  filter->Update();
  EXPECT_EQ(filter->GetEndpointSource(), 1);
  CheckPathInvariants(filter->GetOutput(), surface, 2);
  const double length = FieldValue(filter->GetOutput(), "GeodesicLength");
  EXPECT_LE(length, legs + 1e-9);
  EXPECT_GT(length, 0.99 * legs);

  filter->SetWaypointsConnection(nullptr);
  filter->SplitLegsOff();
  filter->Update();
  EXPECT_EQ(filter->GetEndpointSource(), 2);
  CheckPathInvariants(filter->GetOutput(), surface);
  EXPECT_NEAR(FieldValue(filter->GetOutput(), "GeodesicLength"),
    GreatCircle(w2.data(), w0.data(), 2.0), 0.01 * GreatCircle(w2.data(), w0.data(), 2.0));

  // Editing the list the filter holds re-executes it.
  waypoints->SetPoint(0, w1.data());
  waypoints->Modified();
  filter->Update();
  EXPECT_NEAR(FieldValue(filter->GetOutput(), "GeodesicLength"),
    GreatCircle(w1.data(), w0.data(), 2.0), 0.01 * GreatCircle(w1.data(), w0.data(), 2.0));

  filter->RemoveAllWaypoints();
  filter->Update();
  EXPECT_EQ(filter->GetEndpointSource(), 3);
  EXPECT_NEAR(FieldValue(filter->GetOutput(), "GeodesicLength"), 2.0 * kPi, 0.01 * kPi);

  filter->RemoveAllWaypointIds();
  filter->Update();
  EXPECT_EQ(filter->GetEndpointSource(), 4);
  filter->UseCoordinatesOff();
  filter->SetEndVertex(100);
  filter->Update();
  EXPECT_EQ(filter->GetEndpointSource(), 5);
  CheckPathInvariants(filter->GetOutput(), surface);
}

// A closed loop through three points on the equator returns to its start
// and is at most the equator's length.
TEST(SurfaceGeodesicPath, ClosedLoopReturnsToTheFirstWaypoint)
{
  vtkSmartPointer<vtkPolyData> surface = MakeSphere(1.0, 48, 24);
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputData(surface);
  for (double longitude : { 0.0, 120.0, 240.0 })
  {
    double x[3];
    OnSphere(0, longitude, 1.0, x);
    filter->AddWaypoint(x[0], x[1], x[2]);
  }
  filter->ClosedLoopOn();
  filter->Update();
  vtkPolyData* path = filter->GetOutput();
  CheckPathInvariants(path, surface);
  double first[3], last[3];
  path->GetPoint(0, first);
  path->GetPoint(path->GetNumberOfPoints() - 1, last);
  for (int j = 0; j < 3; ++j)
  {
    EXPECT_NEAR(first[j], last[j], 1e-12);
  }
  const double length = FieldValue(path, "GeodesicLength");
  EXPECT_LE(length, 2 * kPi + 1e-9);
  EXPECT_GT(length, 0.99 * 2 * kPi);
}

// start == end, as a loop over all pairs of a point set reaches it: one
// point (a one-point polyline, as vtkDijkstraGraphGeodesicPath gives), of
// length 0, certified, without an error or a warning; a waypoint repeated
// right after itself is skipped.
TEST(SurfaceGeodesicPath, StartEqualsEndIsOnePointAndRepeatsAreSkipped)
{
  vtkSmartPointer<vtkPolyData> surface = MakeSphere(1.0, 16, 8);
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputData(surface);
  filter->SetStartVertex(5);
  filter->SetEndVertex(5);
  FilterRun run;
  Execute(filter, run, "start_equals_end");
  EXPECT_TRUE(run.Filter->Errors.empty());
  EXPECT_TRUE(run.Filter->Warnings.empty());
  vtkPolyData* path = run.Output;
  ASSERT_EQ(path->GetNumberOfPoints(), 1);
  ASSERT_EQ(path->GetNumberOfCells(), 1);
  EXPECT_EQ(path->GetCellType(0), VTK_POLY_LINE);
  EXPECT_EQ(path->GetCell(0)->GetNumberOfPoints(), 1);
  double x[3], expected[3];
  path->GetPoint(0, x);
  surface->GetPoint(5, expected);
  for (int j = 0; j < 3; ++j)
  {
    EXPECT_EQ(x[j], expected[j]);
  }
  EXPECT_EQ(FieldValue(path, "GeodesicLength"), 0.0);
  EXPECT_EQ(FieldValue(path, "LocallyShortest"), 1.0);
  EXPECT_EQ(FieldValue(path, "GloballyShortest"), 1.0);
  vtkPointData* pd = path->GetPointData();
  EXPECT_EQ(pd->GetArray("ArcLength")->GetTuple1(0), 0.0);
  EXPECT_EQ(pd->GetArray("ElementType")->GetTuple1(0), 0.0);
  EXPECT_EQ(pd->GetArray("vtkOriginalPointIds")->GetTuple1(0), 5.0);
  EXPECT_EQ(filter->GetWaypointMarkersOutput()->GetNumberOfPoints(), 1);

  // The same point given twice as coordinates.
  filter->UseCoordinatesOn();
  filter->SetStartPoint(expected);
  filter->SetEndPoint(expected);
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 1);
  EXPECT_EQ(FieldValue(filter->GetOutput(), "GeodesicLength"), 0.0);

  // Repeated waypoint ids: the path of the distinct ones, leg for leg.
  filter->UseCoordinatesOff();
  filter->SplitLegsOn();
  filter->SetStartVertex(3);
  filter->SetEndVertex(40);
  filter->Update();
  vtkNew<vtkPolyData> once;
  once->DeepCopy(filter->GetOutput());
  for (vtkIdType id : { 3, 3, 40, 40, 40 })
  {
    filter->AddWaypointId(id);
  }
  filter->Update();
  vtkPolyData* repeated = filter->GetOutput();
  CheckPathInvariants(repeated, surface);
  ASSERT_EQ(repeated->GetNumberOfPoints(), once->GetNumberOfPoints());
  EXPECT_EQ(FieldValue(repeated, "GeodesicLength"), FieldValue(once, "GeodesicLength"));
  EXPECT_EQ(FieldValue(repeated, "GloballyShortest"), 1.0);
}

// Meshes shipped in Data/ (written by Tools/generate_data.py): the
// invariants, and the same length as the core on the same triangles.
TEST(SurfaceGeodesicPath, DataMeshesMatchTheCore)
{
  namespace fs = std::filesystem;
  int tested = 0;
  if (fs::is_directory(SURFACEGEODESICS_DATA_DIR))
  {
    for (const auto& entry : fs::directory_iterator(SURFACEGEODESICS_DATA_DIR))
    {
      const std::string ext = entry.path().extension().string();
      vtkSmartPointer<vtkAlgorithm> reader;
      if (ext == ".vtp")
      {
        auto xml = vtkSmartPointer<vtkXMLPolyDataReader>::New();
        xml->SetFileName(entry.path().string().c_str());
        reader = xml;
      }
      else if (ext == ".obj")
      {
        auto obj = vtkSmartPointer<vtkOBJReader>::New();
        obj->SetFileName(entry.path().string().c_str());
        reader = obj;
      }
      else
      {
        continue;
      }
      SCOPED_TRACE(entry.path().string());
      vtkNew<vtkTriangleFilter> triangles; // so that the core sees the same triangles
      triangles->SetInputConnection(reader->GetOutputPort());
      triangles->PassVertsOff();
      triangles->PassLinesOff();
      triangles->Update();
      vtkPolyData* surface = triangles->GetOutput();
      if (surface->GetNumberOfPolys() == 0)
      {
        // A file the reader cannot load (see WriterForReadBack in
        // FilterTestUtilities.h about appended base64 data) must not pass.
        ADD_FAILURE() << "no polygons read from " << entry.path();
        continue;
      }
      // From the first point used by a face to the point farthest from it.
      vtkIdType start = surface->GetPolys()->GetData()->GetValue(1);
      double s[3], x[3];
      surface->GetPoint(start, s);
      vtkIdType end = start;
      double best = -1;
      for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
      {
        surface->GetPoint(i, x);
        const double d = vtkMath::Distance2BetweenPoints(s, x);
        if (d > best)
        {
          best = d;
          end = i;
        }
      }
      geodesic::GeodesicOptions global;
      global.global = true; // the filter's default
      geodesic::GeodesicResult core = CorePath(surface,
        { geodesic::SurfacePoint::atVertex(static_cast<int>(start)),
          geodesic::SurfacePoint::atVertex(static_cast<int>(end)) },
        global);
      vtkNew<vtkSurfaceGeodesicPath> filter;
      filter->SetInputConnection(triangles->GetOutputPort());
      filter->SetStartVertex(start);
      filter->SetEndVertex(end);
      vtkNew<MessageCatcher> messages;
      messages->Attach(filter);
      vtkSmartPointer<vtkPolyData> path =
        RunToFile(filter, "path_" + entry.path().stem().string() + ".vtp");
      if (!core.status.ok())
      {
        // Disconnected meshes: the filter must say so and output nothing.
        EXPECT_EQ(path->GetNumberOfPoints(), 0);
        EXPECT_FALSE(messages->Errors.empty());
        continue;
      }
      CheckPathInvariants(path, surface);
      EXPECT_NEAR(FieldValue(path, "GeodesicLength"), core.length, 1e-12 * (1 + core.length));
      EXPECT_TRUE(core.globallyShortest) << core.notGloballyShortestReason;
      EXPECT_EQ(FieldValue(path, "GloballyShortest"), 1.0);
      EXPECT_LE(FieldValue(path, "GeodesicLength"), FieldValue(path, "InitialPathLength") + 1e-12);
      EXPECT_GE(FieldValue(path, "GeodesicLength"), std::sqrt(best) - 1e-12);
      ++tested;
    }
  }
  if (tested == 0)
  {
    GTEST_SKIP() << "no .vtp/.obj meshes in " << SURFACEGEODESICS_DATA_DIR;
  }
}

// Writes the path the Python tests recompute (Testing/Python/TestConsistency.py).
TEST(Reference, WritesPathForPython)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(24);
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputConnection(sphere->GetOutputPort());
  filter->UseCoordinatesOn();
  filter->SetStartPoint(0.8, -0.3, 0.5);
  filter->SetEndPoint(-0.6, 0.7, -0.4);
  vtkSmartPointer<vtkPolyData> path = RunToFile(filter, "reference_cxx.vtp");
  CheckPathInvariants(path, sphere->GetOutput());
}
