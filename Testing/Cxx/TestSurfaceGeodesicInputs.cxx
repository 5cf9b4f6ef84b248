// vtkSurfaceGeodesicPath on the inputs real files give: triangle soups
// (welded by MergeCoincidentPoints, or refused with a hint when it is off),
// datasets other than polydata (their outer surface), surfaces of several
// pieces (the default endpoints), and the text annotation of output port 1.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "FilterTestUtilities.h"

#include "vtkCellArray.h"
#include "vtkContourFilter.h"
#include "vtkDataArray.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataConnectivityFilter.h"
#include "vtkRTAnalyticSource.h"
#include "vtkStringArray.h"
#include "vtkSurfaceGeodesicPath.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

namespace
{

// The surface of [0,1]^3 as 12 triangles, each with its own three points:
// what a reader of a UV-mapped file produces.
vtkSmartPointer<vtkPolyData> CubeSoup()
{
  const double corner[8][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 0 }, { 0, 1, 0 }, { 0, 0, 1 },
    { 1, 0, 1 }, { 1, 1, 1 }, { 0, 1, 1 } };
  const int quads[6][4] = { { 0, 3, 2, 1 }, { 4, 5, 6, 7 }, { 0, 1, 5, 4 }, { 2, 3, 7, 6 },
    { 1, 2, 6, 5 }, { 0, 4, 7, 3 } };
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> triangles;
  for (const auto& q : quads)
  {
    for (const auto& t : { std::array<int, 3>{ q[0], q[1], q[2] }, { q[0], q[2], q[3] } })
    {
      triangles->InsertNextCell(3);
      for (int c : t)
      {
        triangles->InsertCellPoint(points->InsertNextPoint(corner[c]));
      }
    }
  }
  auto soup = vtkSmartPointer<vtkPolyData>::New();
  soup->SetPoints(points);
  soup->SetPolys(triangles);
  return soup;
}

// The last point id of `data` at exactly `x`.
vtkIdType LastPointAt(vtkDataSet* data, const double x[3])
{
  vtkIdType found = -1;
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    double y[3];
    data->GetPoint(i, y);
    if (y[0] == x[0] && y[1] == x[1] && y[2] == x[2])
    {
      found = i;
    }
  }
  return found;
}

std::string AnnotationText(vtkSurfaceGeodesicPath* filter)
{
  vtkTable* table = filter->GetAnnotationOutput();
  auto* column = table ? vtkStringArray::SafeDownCast(table->GetColumnByName("Text")) : nullptr;
  return column && column->GetNumberOfValues() == 1 ? column->GetValue(0) : "<no Text column>";
}

// Each point of `path` is the weighted sum of its ElementVertices, ids of
// `input`, and a face point's ElementId is an input cell holding them.
void CheckIdsReferToInput(vtkPolyData* path, vtkDataSet* input)
{
  vtkDataArray* vertices = path->GetPointData()->GetArray("ElementVertices");
  vtkDataArray* weights = path->GetPointData()->GetArray("ParametricCoordinates");
  vtkDataArray* type = path->GetPointData()->GetArray("ElementType");
  vtkDataArray* element = path->GetPointData()->GetArray("ElementId");
  ASSERT_TRUE(vertices && weights && type && element);
  vtkNew<vtkIdList> cellPoints;
  for (vtkIdType i = 0; i < path->GetNumberOfPoints(); ++i)
  {
    double sum[3] = { 0, 0, 0 }, x[3];
    for (int k = 0; k < 3; ++k)
    {
      const auto v = static_cast<vtkIdType>(vertices->GetComponent(i, k));
      if (v < 0)
      {
        continue;
      }
      ASSERT_LT(v, input->GetNumberOfPoints());
      input->GetPoint(v, x);
      for (int c = 0; c < 3; ++c)
      {
        sum[c] += weights->GetComponent(i, k) * x[c];
      }
    }
    path->GetPoint(i, x);
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_NEAR(sum[c], x[c], 1e-12) << "path point " << i;
    }
    if (type->GetComponent(i, 0) == 2)
    {
      const auto cell = static_cast<vtkIdType>(element->GetComponent(i, 0));
      ASSERT_LT(cell, input->GetNumberOfCells());
      input->GetCellPoints(cell, cellPoints);
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_GE(cellPoints->IsId(static_cast<vtkIdType>(vertices->GetComponent(i, k))), 0)
          << "face point " << i << " lies in input cell " << cell;
      }
    }
  }
}

const double kOrigin[3] = { 0, 0, 0 };
const double kFarCorner[3] = { 1, 1, 1 };

} // namespace

TEST(SurfaceGeodesicInputs, CubeSoupIsWelded)
{
  vtkSmartPointer<vtkPolyData> soup = CubeSoup();
  ASSERT_EQ(soup->GetNumberOfPoints(), 36);
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputData(soup);
  EXPECT_TRUE(filter->GetMergeCoincidentPoints()) << "on by default";
  // The last duplicates of the two corners: ids a user could pick.
  filter->SetStartVertex(LastPointAt(soup, kOrigin));
  filter->SetEndVertex(LastPointAt(soup, kFarCorner));
  FilterRun run;
  Execute(filter, run, "cube_soup");
  ASSERT_TRUE(run.Filter->Errors.empty()) << run.Filter->Errors.front();
  vtkPolyData* path = filter->GetOutput();
  EXPECT_NEAR(FieldValue(path, "GeodesicLength"), std::sqrt(5.0), 1e-14);
  CheckPathInvariants(path, soup);
  CheckIdsReferToInput(path, soup);
  // A welded group is represented by its smallest input id.
  vtkDataArray* vertices = path->GetPointData()->GetArray("ElementVertices");
  const auto first = static_cast<vtkIdType>(vertices->GetComponent(0, 0));
  const auto last = static_cast<vtkIdType>(vertices->GetComponent(path->GetNumberOfPoints() - 1, 0));
  EXPECT_EQ(first, 0) << "the first point at the origin";
  double x[3];
  soup->GetPoint(last, x);
  EXPECT_EQ(x[0] + x[1] + x[2], 3.0);
  EXPECT_LT(last, LastPointAt(soup, kFarCorner));
}

TEST(SurfaceGeodesicInputs, CubeSoupWithoutWeldingSaysSoAndNamesTheOption)
{
  vtkSmartPointer<vtkPolyData> soup = CubeSoup();
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputData(soup);
  filter->MergeCoincidentPointsOff();
  filter->SetStartVertex(0);
  filter->SetEndVertex(LastPointAt(soup, kFarCorner));
  FilterRun run;
  Execute(filter, run, "cube_soup_unwelded");
  ExpectEmpty(run);
  EXPECT_TRUE(run.Filter->ErrorContains("different connected components"));
  EXPECT_TRUE(run.Filter->ErrorContains(
    "The input looks like a triangle soup: 28 of its 36 points coincide exactly with another point"));
  EXPECT_TRUE(run.Filter->ErrorContains("turn MergeCoincidentPoints on"));
  EXPECT_EQ(AnnotationText(filter).rfind("No geodesic path: ", 0), 0u) << AnnotationText(filter);

  // Back on: the same filter works, with the topology rebuilt.
  const int builds = filter->GetTopologyBuildCount();
  filter->MergeCoincidentPointsOn();
  filter->Update();
  EXPECT_EQ(filter->GetTopologyBuildCount(), builds + 1);
  EXPECT_NEAR(FieldValue(filter->GetOutput(), "GeodesicLength"), std::sqrt(5.0), 1e-14);
}

TEST(SurfaceGeodesicInputs, SurfaceWithoutDuplicatesGetsNoSoupHint)
{
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputData(MakeSphere(1.0, 16, 8));
  filter->MergeCoincidentPointsOff();
  filter->SetStartVertex(0);
  filter->SetEndVertex(100000);
  FilterRun run;
  Execute(filter, run, "no_soup_hint");
  ExpectEmpty(run);
  EXPECT_TRUE(run.Filter->ErrorContains("is not a point id"));
  EXPECT_FALSE(run.Filter->ErrorContains("soup"));
}

// spot.obj as VTK's OBJ reader gives it: 17,568 points for 5,856 triangles.
TEST(SurfaceGeodesicInputs, SpotFromTheObjReader)
{
  const std::string file = std::string(SURFACEGEODESICS_SHARED_DATA_DIR) + "/meshes/spot.obj";
  if (!std::filesystem::exists(file))
  {
    GTEST_SKIP() << file << " is absent";
  }
  // The file's own coordinates of its vertices 2492 and 1866 (0-based `v`).
  std::vector<std::array<double, 3>> vertices;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
  {
    if (line.rfind("v ", 0) == 0)
    {
      std::istringstream fields(line.substr(2));
      std::array<double, 3> v;
      fields >> v[0] >> v[1] >> v[2];
      vertices.push_back(v);
    }
  }
  ASSERT_GT(vertices.size(), 2492u);
  vtkNew<vtkOBJReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  ASSERT_EQ(reader->GetOutput()->GetNumberOfPoints(), 17568);
  ASSERT_EQ(reader->GetOutput()->GetNumberOfCells(), 5856);
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputConnection(reader->GetOutputPort());
  filter->UseCoordinatesOn();
  filter->SetStartPoint(vertices[2492].data());
  filter->SetEndPoint(vertices[1866].data());
  filter->Update();
  vtkPolyData* path = filter->GetOutput();
  ASSERT_GT(path->GetNumberOfPoints(), 2);
  // The reader rounds the coordinates to 32 bits: within 1e-7 relative of
  // the length on the file's double coordinates.
  const double exact = 0.7015008350379591;
  EXPECT_NEAR(FieldValue(path, "GeodesicLength"), exact, 1e-7 * exact);
  CheckPathInvariants(path, reader->GetOutput());

  // Unwelded, every triangle is its own piece: the error names the option.
  filter->MergeCoincidentPointsOff();
  FilterRun run;
  Execute(filter, run, "spot_unwelded");
  ExpectEmpty(run);
  EXPECT_TRUE(run.Filter->ErrorContains("looks like a triangle soup"));
  EXPECT_TRUE(run.Filter->ErrorContains("MergeCoincidentPoints"));
}

// A 4x4x4 block of hexahedra (unstructured grid) and the same block as image
// data: the path runs on the outer surface, ids are the input's.
TEST(SurfaceGeodesicInputs, VolumeMeshesUseTheirOuterSurface)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(5, 5, 5);
  image->SetSpacing(0.25, 0.25, 0.25);
  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (vtkIdType i = 0; i < image->GetNumberOfPoints(); ++i)
  {
    points->InsertNextPoint(image->GetPoint(i));
  }
  grid->SetPoints(points);
  vtkNew<vtkGenericCell> cell;
  for (vtkIdType c = 0; c < image->GetNumberOfCells(); ++c)
  {
    image->GetCell(c, cell);
    grid->InsertNextCell(cell->GetCellType(), cell->GetPointIds());
  }
  for (vtkDataSet* input : { static_cast<vtkDataSet*>(grid), static_cast<vtkDataSet*>(image) })
  {
    SCOPED_TRACE(input->GetClassName());
    vtkNew<vtkSurfaceGeodesicPath> filter;
    filter->SetInputData(input);
    filter->SetStartVertex(LastPointAt(input, kOrigin));
    filter->SetEndVertex(LastPointAt(input, kFarCorner));
    ASSERT_EQ(filter->GetStartVertex(), 0);
    ASSERT_EQ(filter->GetEndVertex(), 124);
    FilterRun run;
    Execute(filter, run, std::string("volume_") + input->GetClassName());
    ASSERT_TRUE(run.Filter->Errors.empty()) << run.Filter->Errors.front();
    vtkPolyData* path = filter->GetOutput();
    EXPECT_NEAR(FieldValue(path, "GeodesicLength"), std::sqrt(5.0), 1e-12);
    EXPECT_EQ(FieldValue(path, "LocallyShortest"), 1);
    CheckIdsReferToInput(path, input);
  }
}

// Contour of the Wavelet source at 150: 11 pieces. The corners of the bounds
// lie near different pieces; the defaults lie on the largest.
TEST(SurfaceGeodesicInputs, DefaultEndpointsOnTheLargestPiece)
{
  vtkNew<vtkRTAnalyticSource> wavelet;
  vtkNew<vtkContourFilter> contour;
  contour->SetInputConnection(wavelet->GetOutputPort());
  contour->SetValue(0, 150.0);
  contour->Update();
  vtkPolyData* surface = contour->GetOutput();
  vtkNew<vtkPolyDataConnectivityFilter> pieces;
  pieces->SetInputData(surface);
  pieces->SetExtractionModeToAllRegions();
  pieces->ColorRegionsOn();
  pieces->Update();
  ASSERT_EQ(pieces->GetNumberOfExtractedRegions(), 11);
  vtkNew<vtkPolyDataConnectivityFilter> largest;
  largest->SetInputData(surface);
  largest->SetExtractionModeToLargestRegion();
  largest->Update();

  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputConnection(contour->GetOutputPort());
  FilterRun run;
  Execute(filter, run, "wavelet_defaults");
  ASSERT_TRUE(run.Filter->Errors.empty()) << run.Filter->Errors.front();
  EXPECT_EQ(filter->GetEndpointSource(), 6);
  vtkPolyData* path = filter->GetOutput();
  CheckPathInvariants(path, surface);
  const double length = FieldValue(path, "GeodesicLength");
  // Far apart: longer than the largest piece's bounding-box half diagonal.
  const double* b = largest->GetOutput()->GetBounds();
  const double halfDiagonal =
    0.5 * std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
            (b[5] - b[4]) * (b[5] - b[4]));
  EXPECT_GT(length, halfDiagonal);
  // Both ends on the largest piece (its points are a subset of the input's).
  double start[3], end[3];
  path->GetPoint(0, start);
  path->GetPoint(path->GetNumberOfPoints() - 1, end);
  EXPECT_GE(LastPointAt(largest->GetOutput(), start), 0);
  EXPECT_GE(LastPointAt(largest->GetOutput(), end), 0);
  // The same points are the defaults ParaView reads for StartPoint/EndPoint.
  const double* defaultStart = filter->GetDefaultStartPoint();
  const double* defaultEnd = filter->GetDefaultEndPoint();
  for (int c = 0; c < 3; ++c)
  {
    EXPECT_EQ(defaultStart[c], start[c]);
    EXPECT_EQ(defaultEnd[c], end[c]);
  }

  // The corners of the bounds, the old defaults, fail.
  filter->UseCoordinatesOn();
  filter->SetStartPoint(surface->GetBounds()[0], surface->GetBounds()[2], surface->GetBounds()[4]);
  filter->SetEndPoint(surface->GetBounds()[1], surface->GetBounds()[3], surface->GetBounds()[5]);
  FilterRun corners;
  Execute(filter, corners, "wavelet_corners");
  ExpectEmpty(corners);
  EXPECT_TRUE(corners.Filter->ErrorContains("different connected components"));
  EXPECT_FALSE(corners.Filter->ErrorContains("soup")) << "the contour has no coincident points";
}

TEST(SurfaceGeodesicInputs, AnnotationAndMarkerPorts)
{
  vtkNew<vtkPlaneSource> plane; // [-0.5, 0.5]^2, 10x10 quads
  plane->SetResolution(10, 10);
  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputConnection(plane->GetOutputPort());
  filter->SetStartVertex(0);
  filter->SetEndVertex(120);
  EXPECT_TRUE(filter->GetShowLengthAnnotation()) << "on by default";
  filter->Update();
  EXPECT_EQ(AnnotationText(filter), "Geodesic length: 1.41421 (certified globally shortest)");
  // Port 2 marks the start and the end.
  vtkPolyData* markers = filter->GetWaypointMarkersOutput();
  ASSERT_EQ(markers->GetNumberOfPoints(), 2);
  EXPECT_EQ(markers->GetNumberOfVerts(), 2);
  double start[3], end[3];
  markers->GetPoint(0, start);
  markers->GetPoint(1, end);
  EXPECT_DOUBLE_EQ(start[0], -0.5);
  EXPECT_DOUBLE_EQ(start[1], -0.5);
  EXPECT_DOUBLE_EQ(end[0], 0.5);
  EXPECT_DOUBLE_EQ(end[1], 0.5);
  filter->GlobalOff();
  filter->Update();
  EXPECT_EQ(AnnotationText(filter),
    "Geodesic length: 1.41421 (locally shortest, not certified globally shortest)");
  filter->ShowLengthAnnotationOff();
  filter->Update();
  EXPECT_EQ(AnnotationText(filter), "");
  EXPECT_NEAR(FieldValue(filter->GetOutput(), "GeodesicLength"), std::sqrt(2.0), 1e-14);
}
