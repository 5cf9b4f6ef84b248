// The global mode through the VTK filter: on by default, the GloballyShortest
// field data, GlobalOff() for the local geodesic, progress events during the
// exact search and cancellation with AbortExecuteOn().
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTriangleFilter.h"
#include "vtkXMLPolyDataReader.h"

#include "FilterTestUtilities.h"
#include "vtkSurfaceGeodesicPath.h"

namespace
{
// Data/terrain.vtp between the picks of the baseline case terrain_picked:
// the local geodesic is 0.4% longer than the shortest path.
vtkSmartPointer<vtkSurfaceGeodesicPath> TerrainPath(vtkXMLPolyDataReader* reader)
{
  reader->SetFileName((std::string(SURFACEGEODESICS_DATA_DIR) + "/terrain.vtp").c_str());
  auto filter = vtkSmartPointer<vtkSurfaceGeodesicPath>::New();
  filter->SetInputConnection(reader->GetOutputPort());
  filter->UseCoordinatesOn();
  filter->SetStartPoint(1.2, 1.5, 2.0);
  filter->SetEndPoint(8.7, 8.1, 2.0);
  return filter;
}
}

TEST(SurfaceGeodesicPathGlobal, OnByDefaultAndCertified)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  auto filter = TerrainPath(reader);
  EXPECT_TRUE(filter->GetGlobal());
  vtkNew<MessageCatcher> messages;
  messages->Attach(filter);
  vtkSmartPointer<vtkPolyData> global = RunToFile(filter, "terrain_global.vtp");
  EXPECT_TRUE(messages->Errors.empty());
  EXPECT_TRUE(messages->Warnings.empty());
  CheckPathInvariants(global, reader->GetOutput());
  EXPECT_EQ(FieldValue(global, "GloballyShortest"), 1.0);
  EXPECT_EQ(FieldValue(global, "LocallyShortest"), 1.0);

  filter->GlobalOff();
  vtkSmartPointer<vtkPolyData> local = RunToFile(filter, "terrain_local.vtp");
  CheckPathInvariants(local, reader->GetOutput());
  EXPECT_EQ(FieldValue(local, "GloballyShortest"), 0.0);
  EXPECT_EQ(FieldValue(local, "LocallyShortest"), 1.0);
  // The local geodesic is longer, by 0.0491 (the baseline cases).
  EXPECT_NEAR(FieldValue(local, "GeodesicLength") - FieldValue(global, "GeodesicLength"),
    11.53054859 - 11.48147516, 1e-7);
  // Switching the mode back reuses the topology and gives the same path.
  filter->GlobalOn();
  filter->Update();
  EXPECT_EQ(FieldValue(filter->GetOutput(), "GeodesicLength"), FieldValue(global, "GeodesicLength"));
  EXPECT_EQ(filter->GetTopologyBuildCount(), 1);
}

TEST(SurfaceGeodesicPathGlobal, ProgressEventsAndAbort)
{
  // A bumpy 120 x 120 grid, corner to corner: the exact search runs long
  // enough to report progress several times.
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(120, 120);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(plane->GetOutputPort());
  triangles->Update();
  vtkNew<vtkPolyData> bumpy;
  bumpy->DeepCopy(triangles->GetOutput());
  for (vtkIdType i = 0; i < bumpy->GetNumberOfPoints(); ++i)
  {
    double x[3];
    bumpy->GetPoint(i, x);
    x[2] = 0.03 * std::sin(25 * x[0]) * std::cos(21 * x[1]);
    bumpy->GetPoints()->SetPoint(i, x);
  }
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputData(bumpy);
  filter->SetStartVertex(0);
  filter->SetEndVertex(121 * 121 - 1);
  std::vector<double> progress;
  vtkNew<vtkCallbackCommand> onProgress;
  onProgress->SetClientData(&progress);
  onProgress->SetCallback([](vtkObject*, unsigned long, void* client, void* call) {
    static_cast<std::vector<double>*>(client)->push_back(*static_cast<double*>(call));
  });
  filter->AddObserver(vtkCommand::ProgressEvent, onProgress);
  filter->Update();
  EXPECT_GT(FieldValue(filter->GetOutput(), "GeodesicLength"), std::sqrt(2.0));
  EXPECT_EQ(FieldValue(filter->GetOutput(), "GloballyShortest"), 1.0);
  int during = 0;
  for (std::size_t i = 0; i < progress.size(); ++i)
  {
    EXPECT_GE(progress[i], i ? progress[i - 1] : 0.0);
    during += progress[i] > 0.05 && progress[i] < 0.95;
  }
  EXPECT_GE(during, 3);
  EXPECT_EQ(progress.back(), 1.0);

  // Abort from a progress observer during the exact search: empty output, no error.
  vtkNew<vtkCallbackCommand> abort;
  abort->SetCallback([](vtkObject* caller, unsigned long, void*, void* call) {
    if (*static_cast<double*>(call) > 0.5)
    {
      static_cast<vtkSurfaceGeodesicPath*>(caller)->AbortExecuteOn();
    }
  });
  filter->AddObserver(vtkCommand::ProgressEvent, abort);
  vtkNew<MessageCatcher> messages;
  messages->Attach(filter);
  filter->SetEndVertex(121 * 121 - 2); // a new request
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_TRUE(messages->Errors.empty());
}
