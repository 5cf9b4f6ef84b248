#include "FilterTestUtilities.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkExecutive.h"
#include "vtkSphereSource.h"
#include "vtkSurfaceGeodesicPath.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"

void MessageCatcher::Execute(vtkObject*, unsigned long event, void* callData)
{
  const std::string message = callData ? static_cast<const char*>(callData) : "";
  (event == vtkCommand::ErrorEvent ? this->Errors : this->Warnings).push_back(message);
}

void MessageCatcher::Attach(vtkObject* object)
{
  object->AddObserver(vtkCommand::ErrorEvent, this);
  object->AddObserver(vtkCommand::WarningEvent, this);
}

static bool AnyContains(const std::vector<std::string>& messages, const std::string& text)
{
  for (const auto& m : messages)
  {
    if (m.find(text) != std::string::npos)
    {
      return true;
    }
  }
  return false;
}

bool MessageCatcher::ErrorContains(const std::string& text) const
{
  return AnyContains(this->Errors, text);
}

bool MessageCatcher::WarningContains(const std::string& text) const
{
  return AnyContains(this->Warnings, text);
}

std::string TestOutputPath(const std::string& name)
{
  return std::string(SURFACEGEODESICS_TEST_OUTPUT_DIR) + "/" + name;
}

vtkSmartPointer<vtkPolyData> WriteAndRead(vtkPolyData* data, const std::string& name)
{
  const std::string path = TestOutputPath(name);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(data);
  writer->SetFileName(path.c_str());
  writer->SetDataModeToBinary(); // see WriterForReadBack in the header
  EXPECT_EQ(writer->Write(), 1) << path;
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

vtkSmartPointer<vtkPolyData> RunToFile(vtkAlgorithm* algorithm, const std::string& name)
{
  algorithm->Update();
  return WriteAndRead(vtkPolyData::SafeDownCast(algorithm->GetOutputDataObject(0)), name);
}

vtkSmartPointer<vtkPolyData> MakeSphere(double radius, int theta, int phi)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(theta);
  sphere->SetPhiResolution(phi);
  sphere->SetOutputPointsPrecision(vtkAlgorithm::DOUBLE_PRECISION);
  sphere->Update();
  return sphere->GetOutput();
}

double FieldValue(vtkPolyData* data, const char* name)
{
  vtkDataArray* array = data->GetFieldData()->GetArray(name);
  if (!array || array->GetNumberOfTuples() < 1)
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  return array->GetTuple1(0);
}

void CheckPathInvariants(vtkPolyData* path, vtkPolyData* surface, int expectedCells)
{
  const vtkIdType n = path->GetNumberOfPoints();
  ASSERT_GE(n, 2);
  ASSERT_EQ(path->GetNumberOfCells(), expectedCells);
  ASSERT_EQ(path->GetNumberOfLines(), expectedCells);
  EXPECT_EQ(path->GetPoints()->GetDataType(), VTK_DOUBLE);
  vtkIdType covered = 0;
  for (vtkIdType c = 0; c < path->GetNumberOfCells(); ++c)
  {
    EXPECT_EQ(path->GetCellType(c), VTK_POLY_LINE);
    covered += path->GetCell(c)->GetNumberOfPoints();
  }
  // Consecutive legs share their waypoint.
  EXPECT_EQ(covered, n + expectedCells - 1);

  vtkPointData* pd = path->GetPointData();
  vtkDataArray* arc = pd->GetArray("ArcLength");
  vtkDataArray* type = pd->GetArray("ElementType");
  vtkDataArray* id = pd->GetArray("ElementId");
  vtkDataArray* vertices = pd->GetArray("ElementVertices");
  vtkDataArray* weights = pd->GetArray("ParametricCoordinates");
  vtkIdTypeArray* original = vtkIdTypeArray::SafeDownCast(pd->GetArray("vtkOriginalPointIds"));
  ASSERT_NE(original, nullptr) << "vtkOriginalPointIds missing or not a vtkIdTypeArray";
  EXPECT_EQ(original->GetNumberOfTuples(), n);
  ASSERT_NE(arc, nullptr);
  ASSERT_NE(type, nullptr);
  ASSERT_NE(id, nullptr);
  ASSERT_NE(vertices, nullptr);
  ASSERT_NE(weights, nullptr);
  EXPECT_EQ(arc->GetNumberOfTuples(), n);
  EXPECT_EQ(type->GetNumberOfTuples(), n);
  EXPECT_EQ(id->GetNumberOfTuples(), n);
  EXPECT_EQ(vertices->GetNumberOfTuples(), n);
  EXPECT_EQ(vertices->GetNumberOfComponents(), 3);
  EXPECT_EQ(weights->GetNumberOfTuples(), n);
  EXPECT_EQ(weights->GetNumberOfComponents(), 3);

  const double length = FieldValue(path, "GeodesicLength");
  EXPECT_TRUE(std::isfinite(length));
  EXPECT_TRUE(std::isfinite(FieldValue(path, "InitialPathLength")));
  EXPECT_GE(FieldValue(path, "Iterations"), 0);
  const double shortest = FieldValue(path, "LocallyShortest");
  EXPECT_TRUE(shortest == 0 || shortest == 1);
  EXPECT_EQ(arc->GetTuple1(0), 0.0);
  EXPECT_NEAR(arc->GetTuple1(n - 1), length, 1e-12 * std::max(1.0, length));

  double bounds[6];
  surface->GetBounds(bounds);
  const double scale = std::max({ bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4] });
  for (vtkIdType i = 0; i < n; ++i)
  {
    if (i > 0)
    {
      EXPECT_GE(arc->GetTuple1(i), arc->GetTuple1(i - 1));
    }
    const int t = static_cast<int>(type->GetTuple1(i));
    ASSERT_TRUE(t >= 0 && t <= 2) << "point " << i;
    double x[3];
    path->GetPoint(i, x);
    double sum[3] = { 0, 0, 0 };
    double weightSum = 0;
    for (int k = 0; k <= t; ++k)
    {
      const vtkIdType v = static_cast<vtkIdType>(vertices->GetComponent(i, k));
      ASSERT_TRUE(v >= 0 && v < surface->GetNumberOfPoints()) << "point " << i;
      const double w = weights->GetComponent(i, k);
      EXPECT_GE(w, -1e-12);
      EXPECT_LE(w, 1 + 1e-12);
      weightSum += w;
      double p[3];
      surface->GetPoint(v, p);
      for (int j = 0; j < 3; ++j)
      {
        sum[j] += w * p[j];
      }
    }
    for (int k = t + 1; k < 3; ++k)
    {
      EXPECT_EQ(vertices->GetComponent(i, k), -1) << "point " << i;
    }
    EXPECT_NEAR(weightSum, 1.0, 1e-12) << "point " << i;
    for (int j = 0; j < 3; ++j)
    {
      EXPECT_NEAR(sum[j], x[j], 1e-9 * scale) << "point " << i << " component " << j;
    }
    const vtkIdType element = static_cast<vtkIdType>(id->GetTuple1(i));
    if (t == 0)
    {
      EXPECT_EQ(element, static_cast<vtkIdType>(vertices->GetComponent(i, 0)));
      // PyVista's convention: the input point of a vertex, exactly there.
      EXPECT_EQ(original->GetValue(i), element) << "point " << i;
      double p[3];
      surface->GetPoint(element, p);
      EXPECT_EQ(p[0], x[0]);
      EXPECT_EQ(p[1], x[1]);
      EXPECT_EQ(p[2], x[2]);
    }
    else
    {
      EXPECT_EQ(original->GetValue(i), -1) << "point " << i;
      ASSERT_TRUE(element >= 0 && element < surface->GetNumberOfCells()) << "point " << i;
      // The element's cell holds the vertices of the edge or triangle.
      vtkIdList* cellPoints = surface->GetCell(element)->GetPointIds();
      for (int k = 0; k <= t; ++k)
      {
        EXPECT_GE(cellPoints->IsId(static_cast<vtkIdType>(vertices->GetComponent(i, k))), 0)
          << "point " << i;
      }
    }
  }
}

geodesic::GeodesicResult CorePath(vtkPolyData* surface,
  const std::vector<geodesic::SurfacePoint>& waypoints, const geodesic::GeodesicOptions& options)
{
  std::vector<double> points(3 * surface->GetNumberOfPoints());
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    surface->GetPoint(i, &points[3 * i]);
  }
  std::vector<std::int64_t> triangles;
  auto it = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType npts;
    const vtkIdType* ids;
    it->GetCurrentCell(npts, ids);
    EXPECT_EQ(npts, 3);
    triangles.insert(triangles.end(), ids, ids + 3);
  }
  // The mesh as the filter builds it (its vertices in spatial order), the
  // waypoints' vertex ids (input point ids) translated.
  geodesic::TriangleMesh mesh;
  geodesic::Status status = geodesic::TriangleMesh::build(
    points, triangles, mesh, geodesic::TriangleMesh::VertexOrder::Spatial);
  EXPECT_TRUE(status.ok()) << status.message;
  std::vector<geodesic::SurfacePoint> meshWaypoints;
  for (const geodesic::SurfacePoint& p : waypoints)
  {
    EXPECT_EQ(p.kind, geodesic::SurfacePoint::Kind::Vertex) << "CorePath takes vertex ids";
    meshWaypoints.push_back(geodesic::SurfacePoint::atVertex(mesh.meshVertex(p.id)));
  }
  geodesic::GeodesicSolver solver(mesh);
  return solver.computePath(meshWaypoints, options);
}

double GreatCircle(const double a[3], const double b[3], double r)
{
  const double na = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  const double nb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
  double c = (a[0] * b[0] + a[1] * b[1] + a[2] * b[2]) / (na * nb);
  c = std::max(-1.0, std::min(1.0, c));
  return r * std::acos(c);
}

void Execute(vtkSurfaceGeodesicPath* filter, FilterRun& run, const std::string& name)
{
  run.Filter->Attach(filter);
  run.Executive->Attach(filter->GetExecutive());
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(filter->GetOutputPort());
  writer->SetFileName(TestOutputPath("error_" + name + ".vtp").c_str());
  EXPECT_EQ(writer->Write(), 1);
  run.Output = filter->GetOutput();
  // RequestData returned 1: the executive reports no failure.
  EXPECT_TRUE(run.Executive->Errors.empty());
}

void ExpectEmpty(const FilterRun& run)
{
  ASSERT_NE(run.Output, nullptr);
  EXPECT_EQ(run.Output->GetNumberOfPoints(), 0);
  EXPECT_EQ(run.Output->GetNumberOfCells(), 0);
  // As vtkDijkstraGraphGeodesicPath leaves it: code written like VTK's own
  // test of that class reads GetPoints()->GetNumberOfPoints().
  ASSERT_NE(run.Output->GetPoints(), nullptr);
  EXPECT_EQ(run.Output->GetPoints()->GetNumberOfPoints(), 0);
  ASSERT_NE(run.Output->GetLines(), nullptr);
  EXPECT_EQ(run.Output->GetLines()->GetNumberOfCells(), 0);
  EXPECT_EQ(run.Output->GetPointData()->GetNumberOfArrays(), 0);
  EXPECT_EQ(run.Output->GetFieldData()->GetNumberOfArrays(), 0);
}
