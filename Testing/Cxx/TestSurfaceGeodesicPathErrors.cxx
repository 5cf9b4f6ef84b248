// Bad inputs: each gives an error (or warning) naming the problem, an empty
// but valid output that a writer accepts, and no pipeline failure.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "FilterTestUtilities.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkSurfaceGeodesicPath.h"
#include "vtkXMLPolyDataWriter.h"

namespace
{
vtkSmartPointer<vtkPolyData> Polygon(std::vector<std::array<double, 3>> xs)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  polys->InsertNextCell(static_cast<int>(xs.size()));
  for (const auto& x : xs)
  {
    polys->InsertCellPoint(points->InsertNextPoint(x.data()));
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(polys);
  return data;
}
} // namespace

TEST(SurfaceGeodesicPathErrors, InputWithoutPolygons)
{
  vtkNew<vtkPoints> points;
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell({ 0, 1 });
  vtkNew<vtkPolyData> input;
  input->SetPoints(points);
  input->SetLines(lines);
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputData(input);
  filter->SetStartVertex(0);
  filter->SetEndVertex(1);
  FilterRun run;
  Execute(filter, run, "no_polygons");
  ExpectEmpty(run);
  EXPECT_TRUE(run.Filter->ErrorContains("has no polygons or triangle strips"));
  EXPECT_TRUE(run.Filter->ErrorContains("its outer surface is used"));
}

TEST(SurfaceGeodesicPathErrors, EmptyInput)
{
  vtkNew<vtkPolyData> input;
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputData(input);
  FilterRun run;
  Execute(filter, run, "empty");
  ExpectEmpty(run);
  EXPECT_TRUE(run.Filter->ErrorContains("0 points, 0 polygons, 0 strips"));
}

TEST(SurfaceGeodesicPathErrors, VerticesAndLinesAreIgnoredWithAWarning)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(1.0, 16, 8);
  vtkNew<vtkCellArray> verts;
  verts->InsertNextCell({ 3 });
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell({ 0, 1 });
  sphere->SetVerts(verts);
  sphere->SetLines(lines);
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputData(sphere);
  filter->SetStartVertex(0);
  filter->SetEndVertex(1);
  FilterRun run;
  Execute(filter, run, "verts_lines");
  EXPECT_TRUE(run.Filter->Errors.empty());
  EXPECT_TRUE(run.Filter->WarningContains("1 vertex and 1 line cells are ignored"));
  CheckPathInvariants(run.Output, sphere);
}

TEST(SurfaceGeodesicPathErrors, VertexIdOutOfRangeThenFixed)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(1.0, 16, 8);
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputData(sphere);
  filter->SetStartVertex(0);
  filter->SetEndVertex(sphere->GetNumberOfPoints());
  FilterRun run;
  Execute(filter, run, "id_out_of_range");
  ExpectEmpty(run);
  EXPECT_TRUE(run.Filter->ErrorContains(
    "EndVertex = " + std::to_string(sphere->GetNumberOfPoints()) + " is not a point id"));
  // The pipeline keeps working once the id is fixed.
  filter->SetEndVertex(1);
  filter->Update();
  CheckPathInvariants(filter->GetOutput(), sphere);
}

TEST(SurfaceGeodesicPathErrors, OneEndpointUnset)
{
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputData(MakeSphere(1.0, 16, 8));
  filter->SetEndVertex(3); // StartVertex stays -1
  FilterRun run;
  Execute(filter, run, "unset");
  ExpectEmpty(run);
  EXPECT_TRUE(run.Filter->ErrorContains("StartVertex = -1 is not a point id"));
  EXPECT_TRUE(run.Filter->ErrorContains("-1 means unset"));
}

TEST(SurfaceGeodesicPathErrors, NonFiniteCoordinate)
{
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputData(MakeSphere(1.0, 16, 8));
  filter->UseCoordinatesOn();
  filter->SetStartPoint(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  filter->SetEndPoint(0, 0, 1);
  FilterRun run;
  Execute(filter, run, "nan_point");
  ExpectEmpty(run);
  EXPECT_TRUE(run.Filter->ErrorContains("StartPoint = (nan, 0, 0) is not a finite coordinate"));
}

TEST(SurfaceGeodesicPathErrors, WaypointsInputWithTooFewPoints)
{
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputData(MakeSphere(1.0, 16, 8));
  vtkNew<vtkPolyData> none;
  filter->SetWaypointsData(none);
  FilterRun run;
  Execute(filter, run, "port1_empty");
  ExpectEmpty(run);
  EXPECT_TRUE(run.Filter->ErrorContains("The Waypoints input (port 1) has no points"));

  vtkNew<vtkPoints> one;
  one->InsertNextPoint(0, 0, 2);
  vtkNew<vtkPolyData> single;
  single->SetPoints(one);
  filter->SetWaypointsData(single);
  FilterRun run1;
  Execute(filter, run1, "port1_single");
  ExpectEmpty(run1);
  EXPECT_TRUE(
    run1.Filter->ErrorContains("the Waypoints input (port 1) gives 1 waypoint; a path needs at least two"));
}

TEST(SurfaceGeodesicPathErrors, EndpointsOnDifferentComponents)
{
  vtkNew<vtkSphereSource> a;
  vtkNew<vtkSphereSource> b;
  b->SetCenter(3, 0, 0);
  vtkNew<vtkAppendPolyData> both;
  both->AddInputConnection(a->GetOutputPort());
  both->AddInputConnection(b->GetOutputPort());
  both->Update();
  const vtkIdType n = both->GetOutput()->GetNumberOfPoints();
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputConnection(both->GetOutputPort());
  filter->SetStartVertex(0);
  filter->SetEndVertex(n - 1);
  FilterRun run;
  Execute(filter, run, "disconnected");
  ExpectEmpty(run);
  EXPECT_TRUE(run.Filter->ErrorContains("Cannot compute a path through StartVertex/EndVertex"));
}

TEST(SurfaceGeodesicPathErrors, PointNotOnAnyPolygon)
{
  vtkSmartPointer<vtkPolyData> triangle = Polygon({ { { 0, 0, 0 } }, { { 1, 0, 0 } }, { { 0, 1, 0 } } });
  triangle->GetPoints()->InsertNextPoint(5, 5, 5);
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputData(triangle);
  filter->SetStartVertex(0);
  filter->SetEndVertex(3);
  FilterRun run;
  Execute(filter, run, "isolated_point");
  ExpectEmpty(run);
  EXPECT_TRUE(run.Filter->ErrorContains("EndVertex = 3 is a point that no polygon uses"));
}

TEST(SurfaceGeodesicPathErrors, OnlyDegenerateTriangles)
{
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputData(Polygon({ { { 0, 0, 0 } }, { { 1, 0, 0 } }, { { 2, 0, 0 } } }));
  filter->SetStartVertex(0);
  filter->SetEndVertex(2);
  FilterRun run;
  Execute(filter, run, "degenerate");
  ExpectEmpty(run);
  EXPECT_TRUE(run.Filter->ErrorContains("degenerate"));
}

TEST(SurfaceGeodesicPathErrors, NonFiniteSurfacePoint)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputData(Polygon({ { { 0, 0, 0 } }, { { 1, 0, 0 } }, { { nan, 1, 0 } } }));
  filter->SetStartVertex(0);
  filter->SetEndVertex(1);
  FilterRun run;
  Execute(filter, run, "nan_surface");
  ExpectEmpty(run);
  EXPECT_TRUE(run.Filter->ErrorContains("The input surface is not a valid triangle mesh"));
}

// Written like VTK's own test of vtkDijkstraGraphGeodesicPath, which reads
// GetOutput()->GetPoints()->GetNumberOfPoints() after an update: a failed
// update after a good one leaves empty points and lines on the path and the
// markers outputs, not null points and not the previous path.
TEST(SurfaceGeodesicPathErrors, FailedUpdateLeavesEmptyPointsAsVtkDijkstraDoes)
{
  vtkSmartPointer<vtkPolyData> sphere = MakeSphere(1.0, 16, 8);
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputData(sphere);
  filter->SetStartVertex(0);
  filter->SetEndVertex(1);
  filter->Update();
  ASSERT_GT(filter->GetOutput()->GetPoints()->GetNumberOfPoints(), 1);
  filter->SetEndVertex(sphere->GetNumberOfPoints());
  FilterRun run;
  Execute(filter, run, "after_good_update");
  ExpectEmpty(run);
  EXPECT_EQ(run.Filter->Errors.size(), 1u);
  EXPECT_EQ(filter->GetOutput()->GetPoints()->GetNumberOfPoints(), 0);
  EXPECT_EQ(filter->GetOutput()->GetPoints()->GetDataType(), VTK_DOUBLE);
  vtkPolyData* markers = filter->GetWaypointMarkersOutput();
  ASSERT_NE(markers->GetPoints(), nullptr);
  EXPECT_EQ(markers->GetPoints()->GetNumberOfPoints(), 0);
  EXPECT_EQ(markers->GetNumberOfCells(), 0);
  // A closed loop through one point is an error too.
  filter->AddWaypointId(4);
  filter->AddWaypointId(4);
  filter->ClosedLoopOn();
  FilterRun loop;
  Execute(filter, loop, "loop_one_point");
  ExpectEmpty(loop);
  EXPECT_TRUE(loop.Filter->ErrorContains(
    "a closed loop needs at least two distinct points; all 2 waypoints are the same surface point"));
}
