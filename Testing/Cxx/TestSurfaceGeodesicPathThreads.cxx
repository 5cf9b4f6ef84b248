// vtkSurfaceGeodesicPath's NumberOfThreads: the legs of a path through
// several waypoints (and of a closed loop) run in parallel, and the output is
// the same, to the last bit, on 1, 2 and all threads, with SplitLegs on and
// off: points, cells, every point and field array; and it is the path the
// core's computePath gives through all the waypoints at once. A path of one
// leg relaxes its two starts at once on two threads, with the same output.
#include <gtest/gtest.h>

#include <cstring>

#include "FilterTestUtilities.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSurfaceGeodesicPath.h"

namespace
{

bool SameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void ExpectSameArrays(vtkFieldData* expected, vtkFieldData* actual, const std::string& what)
{
  ASSERT_EQ(expected->GetNumberOfArrays(), actual->GetNumberOfArrays()) << what;
  for (int i = 0; i < expected->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* e = expected->GetArray(i);
    ASSERT_NE(e, nullptr) << what;
    vtkDataArray* a = actual->GetArray(e->GetName());
    ASSERT_NE(a, nullptr) << what << ": no array " << e->GetName();
    ASSERT_EQ(e->GetNumberOfValues(), a->GetNumberOfValues()) << what << " " << e->GetName();
    for (vtkIdType k = 0; k < e->GetNumberOfValues(); ++k)
    {
      const int c = e->GetNumberOfComponents();
      ASSERT_TRUE(SameBits(e->GetComponent(k / c, k % c), a->GetComponent(k / c, k % c)))
        << what << " " << e->GetName() << "[" << k << "]";
    }
  }
}

// Points, polyline cells, point data and field data, bit for bit.
void ExpectSameOutput(vtkPolyData* expected, vtkPolyData* actual, const std::string& what)
{
  ASSERT_GT(expected->GetNumberOfPoints(), 0) << what;
  ASSERT_EQ(expected->GetNumberOfPoints(), actual->GetNumberOfPoints()) << what;
  for (vtkIdType i = 0; i < expected->GetNumberOfPoints(); ++i)
  {
    double e[3], a[3];
    expected->GetPoint(i, e);
    actual->GetPoint(i, a);
    for (int k = 0; k < 3; ++k)
    {
      ASSERT_TRUE(SameBits(e[k], a[k])) << what << ": point " << i;
    }
  }
  ASSERT_EQ(expected->GetNumberOfLines(), actual->GetNumberOfLines()) << what;
  vtkNew<vtkIdList> e, a;
  for (vtkIdType cell = 0; cell < expected->GetNumberOfCells(); ++cell)
  {
    expected->GetCellPoints(cell, e);
    actual->GetCellPoints(cell, a);
    ASSERT_EQ(e->GetNumberOfIds(), a->GetNumberOfIds()) << what << ": cell " << cell;
    for (vtkIdType k = 0; k < e->GetNumberOfIds(); ++k)
    {
      ASSERT_EQ(e->GetId(k), a->GetId(k)) << what << ": cell " << cell;
    }
  }
  ExpectSameArrays(expected->GetPointData(), actual->GetPointData(), what + ", point data");
  ExpectSameArrays(expected->GetFieldData(), actual->GetFieldData(), what + ", field data");
}

vtkSmartPointer<vtkPolyData> RunWithThreads(vtkSurfaceGeodesicPath* filter, int threads)
{
  filter->SetNumberOfThreads(threads);
  filter->Update();
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->DeepCopy(filter->GetOutput());
  return output;
}

} // namespace

TEST(SurfaceGeodesicPathThreads, LegsInParallelGiveTheSameOutput)
{
  vtkSmartPointer<vtkPolyData> surface = MakeSphere(1.0, 48, 24);
  const std::vector<vtkIdType> ids = { 0, 300, 700, 1, 1000, 450 };
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputData(surface);
  EXPECT_EQ(filter->GetNumberOfThreads(), 0);
  for (vtkIdType id : ids)
  {
    filter->AddWaypointId(id);
  }
  for (bool global : { true, false })
  {
    for (bool loop : { false, true })
    {
      for (bool split : { true, false })
      {
        filter->SetGlobal(global);
        filter->SetClosedLoop(loop);
        filter->SetSplitLegs(split);
        const std::string what = std::string(global ? "global" : "local") +
          (loop ? ", loop" : "") + (split ? ", split legs" : "");
        vtkSmartPointer<vtkPolyData> one = RunWithThreads(filter, 1);
        const int legs = static_cast<int>(ids.size()) - (loop ? 0 : 1);
        CheckPathInvariants(one, surface, split ? legs : 1);
        ExpectSameOutput(one, RunWithThreads(filter, 2), what + ", 2 threads");
        ExpectSameOutput(one, RunWithThreads(filter, 0), what + ", all cores");
        ExpectSameOutput(one, RunWithThreads(filter, 7), what + ", 7 threads");

        // The core's computePath through all the waypoints at once.
        std::vector<geodesic::SurfacePoint> waypoints;
        for (vtkIdType id : ids)
        {
          waypoints.push_back(geodesic::SurfacePoint::atVertex(static_cast<int>(id)));
        }
        geodesic::GeodesicOptions options;
        options.global = global;
        options.closedLoop = loop;
        const geodesic::GeodesicResult core = CorePath(surface, waypoints, options);
        ASSERT_TRUE(core.status.ok()) << core.status.message;
        ASSERT_EQ(static_cast<vtkIdType>(core.points.size()), one->GetNumberOfPoints()) << what;
        EXPECT_TRUE(SameBits(core.length, FieldValue(one, "GeodesicLength"))) << what;
        EXPECT_EQ(core.iterations, FieldValue(one, "Iterations")) << what;
        EXPECT_EQ(core.globallyShortest ? 1.0 : 0.0, FieldValue(one, "GloballyShortest")) << what;
      }
    }
  }
  EXPECT_EQ(filter->GetTopologyBuildCount(), 1);
}

// A path of one leg: with two threads or more, its two start paths are
// relaxed at once (GeodesicOptions::legThreads); the output stays the same.
TEST(SurfaceGeodesicPathThreads, OneLegOnTwoThreadsGivesTheSameOutput)
{
  vtkSmartPointer<vtkPolyData> surface = MakeSphere(1.0, 96, 48);
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputData(surface);
  for (bool global : { false, true })
  {
    filter->SetGlobal(global);
    // From the north pole (point 0) to the south pole and to points of the
    // southern half (point 2 + 46 i + j is meridian i, ring j of 46).
    for (vtkIdType end : { 1, 502, 2346, 3717 })
    {
      filter->SetStartVertex(0);
      filter->SetEndVertex(end);
      const std::string what =
        std::string(global ? "global" : "local") + ", 0 to " + std::to_string(end);
      vtkSmartPointer<vtkPolyData> one = RunWithThreads(filter, 1);
      CheckPathInvariants(one, surface, 1);
      ExpectSameOutput(one, RunWithThreads(filter, 2), what + ", 2 threads");
      ExpectSameOutput(one, RunWithThreads(filter, 0), what + ", all cores");
    }
  }
  EXPECT_EQ(filter->GetTopologyBuildCount(), 1);
}

TEST(SurfaceGeodesicPathThreads, BadLegFailsOnAnyThreadCount)
{
  // The sphere and a separate square: the leg to the square is disconnected.
  vtkSmartPointer<vtkPolyData> surface = MakeSphere(1.0, 16, 8);
  const vtkIdType first = surface->GetNumberOfPoints();
  surface->GetPoints()->InsertNextPoint(5, 0, 0);
  surface->GetPoints()->InsertNextPoint(6, 0, 0);
  surface->GetPoints()->InsertNextPoint(5, 1, 0);
  const vtkIdType triangle[3] = { first, first + 1, first + 2 };
  surface->GetPolys()->InsertNextCell(3, triangle);
  std::vector<std::string> errors;
  for (int threads : { 1, 2 })
  {
    vtkNew<vtkSurfaceGeodesicPath> filter;
    filter->SetInputData(surface);
    filter->SetNumberOfThreads(threads);
    for (vtkIdType id : { vtkIdType(0), vtkIdType(20), first, vtkIdType(40) })
    {
      filter->AddWaypointId(id);
    }
    FilterRun run;
    Execute(filter, run, "disconnected leg, " + std::to_string(threads) + " threads");
    ExpectEmpty(run);
    EXPECT_FALSE(run.Filter->Errors.empty());
    if (threads == 1)
    {
      errors = run.Filter->Errors;
    }
    else
    {
      EXPECT_EQ(errors, run.Filter->Errors);
    }
  }
}

TEST(SurfaceGeodesicPathThreads, AbortStopsAllLegs)
{
  vtkSmartPointer<vtkPolyData> surface = MakeSphere(1.0, 96, 48);
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputData(surface);
  filter->SetNumberOfThreads(2);
  for (vtkIdType id : { 0, 2000, 1, 3000, 4000, 100 })
  {
    filter->AddWaypointId(id);
  }
  vtkNew<vtkCallbackCommand> abort;
  abort->SetClientData(filter.Get());
  abort->SetCallback([](vtkObject*, unsigned long, void* data, void*) {
    static_cast<vtkSurfaceGeodesicPath*>(data)->AbortExecuteOn();
  });
  filter->AddObserver(vtkCommand::ProgressEvent, abort);
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
}
