// What an Update of vtkSurfaceGeodesicPath redoes and what it reuses: the
// topology is built once while only endpoints or options change, and the
// last outputs' objects (points, cells, arrays) are refilled only when
// nobody else holds them (vtkSurfaceGeodesicOutputReuse.h).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "FilterTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkStringArray.h"
#include "vtkSurfaceGeodesicPath.h"
#include "vtkTable.h"

namespace
{
// `filter` on a 32 x 16 `sphere` from vertex 0 to 1, updated.
void UpdateSpherePath(vtkSphereSource* sphere, vtkSurfaceGeodesicPath* filter)
{
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(16);
  filter->SetInputConnection(sphere->GetOutputPort());
  filter->SetStartVertex(0);
  filter->SetEndVertex(1);
  filter->Update();
}
} // namespace

// Changing only endpoints or options reuses the topology; a new input
// modification time rebuilds it.
TEST(SurfaceGeodesicPath, TopologyIsBuiltOnceWhileOnlyEndpointsChange)
{
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkSurfaceGeodesicPath> filter;
  UpdateSpherePath(sphere, filter);
  EXPECT_EQ(filter->GetTopologyBuildCount(), 1);
  const double poles = FieldValue(filter->GetOutput(), "GeodesicLength");

  filter->SetEndVertex(20);
  filter->Update();
  EXPECT_EQ(filter->GetTopologyBuildCount(), 1);
  EXPECT_LT(FieldValue(filter->GetOutput(), "GeodesicLength"), poles);

  filter->UseCoordinatesOn();
  filter->SetStartPoint(1, 0, 0);
  filter->SetEndPoint(0, 1, 0);
  filter->ClosedLoopOn();
  filter->Update();
  filter->AddWaypointId(5);
  filter->AddWaypointId(40);
  filter->Update();
  EXPECT_EQ(filter->GetEndpointSource(), 3);
  EXPECT_EQ(filter->GetTopologyBuildCount(), 1);

  sphere->SetThetaResolution(33);
  filter->Update();
  EXPECT_EQ(filter->GetTopologyBuildCount(), 2);
  filter->Update();
  EXPECT_EQ(filter->GetTopologyBuildCount(), 2);
}

// An Update that only moves the end points refills the previous output's
// arrays when nobody else holds them (their creation was most of the
// output's cost), and never touches those someone holds: a shallow copy
// downstream, or a reference kept to an array.
TEST(SurfaceGeodesicPath, AnUpdateRefillsOnlyTheObjectsNobodyElseHolds)
{
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkSurfaceGeodesicPath> filter;
  UpdateSpherePath(sphere, filter);
  auto arrayOf = [&](const char* name) { return filter->GetOutput()->GetPointData()->GetArray(name); };
  auto annotation = [&]() {
    return vtkStringArray::SafeDownCast(filter->GetAnnotationOutput()->GetColumnByName("Text"))->GetValue(0);
  };
  vtkDataArray* firstArcLength = arrayOf("ArcLength");
  vtkPoints* firstPoints = filter->GetOutput()->GetPoints();
  const std::string firstText = annotation();

  filter->SetEndVertex(20);
  filter->Update();
  EXPECT_EQ(arrayOf("ArcLength"), firstArcLength);
  EXPECT_EQ(filter->GetOutput()->GetPoints(), firstPoints);
  vtkDataArray* arcLength = arrayOf("ArcLength");
  const double length = FieldValue(filter->GetOutput(), "GeodesicLength");
  EXPECT_EQ(arcLength->GetTuple1(arcLength->GetNumberOfTuples() - 1), length);
  EXPECT_NE(annotation(), firstText);
  CheckPathInvariants(filter->GetOutput(), sphere->GetOutput());

  // Held: a reference to ArcLength, a shallow copy of the output and of the
  // Endpoints output (as a downstream filter keeps them).
  vtkSmartPointer<vtkDataArray> held = arcLength;
  std::vector<double> heldValues;
  for (vtkIdType i = 0; i < held->GetNumberOfTuples(); ++i)
  {
    heldValues.push_back(held->GetTuple1(i));
  }
  vtkNew<vtkPolyData> copy, markersCopy;
  copy->ShallowCopy(filter->GetOutput());
  markersCopy->ShallowCopy(filter->GetWaypointMarkersOutput());
  const vtkIdType copyPoints = copy->GetNumberOfPoints();
  double lastPoint[3], lastMarker[3];
  copy->GetPoint(copyPoints - 1, lastPoint);
  markersCopy->GetPoint(1, lastMarker);

  filter->SetEndVertex(300);
  filter->Update();
  EXPECT_NE(arrayOf("ArcLength"), held.Get());
  EXPECT_NE(filter->GetOutput()->GetPoints(), copy->GetPoints());
  EXPECT_NE(filter->GetWaypointMarkersOutput()->GetPoints(), markersCopy->GetPoints());
  ASSERT_EQ(held->GetNumberOfTuples(), static_cast<vtkIdType>(heldValues.size()));
  for (vtkIdType i = 0; i < held->GetNumberOfTuples(); ++i)
  {
    EXPECT_EQ(held->GetTuple1(i), heldValues[i]);
  }
  ASSERT_EQ(copy->GetNumberOfPoints(), copyPoints);
  EXPECT_EQ(copy->GetPoint(copyPoints - 1)[0], lastPoint[0]);
  EXPECT_EQ(copy->GetPoint(copyPoints - 1)[2], lastPoint[2]);
  EXPECT_EQ(markersCopy->GetPoint(1)[0], lastMarker[0]);
  EXPECT_EQ(FieldValue(copy, "GeodesicLength"), length);
  EXPECT_NE(FieldValue(filter->GetOutput(), "GeodesicLength"), length);
  CheckPathInvariants(filter->GetOutput(), sphere->GetOutput());
}

// The cell array is refilled in place only when its offsets and
// connectivity are free too: one kept alone (as a numpy view of it keeps it,
// without its cell array) keeps its values.
TEST(SurfaceGeodesicPath, AnUpdateLeavesAHeldConnectivityArrayAlone)
{
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkSurfaceGeodesicPath> filter;
  UpdateSpherePath(sphere, filter);
  filter->SetEndVertex(20);
  filter->Update();
  vtkSmartPointer<vtkDataArray> held = filter->GetOutput()->GetLines()->GetConnectivityArray();
  std::vector<double> heldValues;
  for (vtkIdType i = 0; i < held->GetNumberOfTuples(); ++i)
  {
    heldValues.push_back(held->GetTuple1(i));
  }

  filter->SetEndVertex(300);
  filter->Update();
  EXPECT_NE(filter->GetOutput()->GetLines()->GetConnectivityArray(), held.Get());
  ASSERT_EQ(held->GetNumberOfTuples(), static_cast<vtkIdType>(heldValues.size()));
  for (vtkIdType i = 0; i < held->GetNumberOfTuples(); ++i)
  {
    EXPECT_EQ(held->GetTuple1(i), heldValues[i]);
  }
  CheckPathInvariants(filter->GetOutput(), sphere->GetOutput());
}

// An output array its holder renames (to null too) is neither looked up by
// its old name nor reused: the next Update makes a new one.
TEST(SurfaceGeodesicPath, AnArrayRenamedByItsHolderIsLeftAlone)
{
  vtkNew<vtkSphereSource> sphere;
  vtkNew<vtkSurfaceGeodesicPath> filter;
  UpdateSpherePath(sphere, filter);
  vtkSmartPointer<vtkDataArray> held = filter->GetOutput()->GetPointData()->GetArray("ArcLength");
  held->SetName(nullptr);
  const vtkIdType heldTuples = held->GetNumberOfTuples();

  filter->SetEndVertex(300);
  filter->Update();
  vtkDataArray* arcLength = filter->GetOutput()->GetPointData()->GetArray("ArcLength");
  ASSERT_NE(arcLength, nullptr);
  EXPECT_NE(arcLength, held.Get());
  EXPECT_EQ(held->GetName(), nullptr);
  EXPECT_EQ(held->GetNumberOfTuples(), heldTuples);
  CheckPathInvariants(filter->GetOutput(), sphere->GetOutput());
}
