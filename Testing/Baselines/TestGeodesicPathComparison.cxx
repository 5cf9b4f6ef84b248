// vtkGeodesicPathComparison from C++: in a pipeline against a baseline file
// written and read back, on a perturbed point, and on hand-made polylines
// whose distances are known in closed form.
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkGeodesicPathComparison.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSurfaceGeodesicPath.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace
{
const std::string kData = SURFACEGEODESICS_DATA_DIR;
const std::string kOutput = SURFACEGEODESICS_TEST_OUTPUT_DIR;

bool Contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

// A polyline through `points` (z = 0), without any array.
vtkNew<vtkPolyData> Polyline(const std::vector<std::array<double, 2>>& points)
{
  vtkNew<vtkPolyData> data;
  vtkNew<vtkPoints> p;
  p->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(static_cast<vtkIdType>(points.size()));
  for (const auto& x : points)
  {
    lines->InsertCellPoint(p->InsertNextPoint(x[0], x[1], 0.0));
  }
  data->SetPoints(p);
  data->SetLines(lines);
  return data;
}
} // namespace

// reader -> filter -> comparison, the baseline from a .vtp (inline binary:
// the appended default cannot be read back by Debian 12's VTK 9.2).
TEST(GeodesicPathComparison, PipelineAgainstWrittenBaseline)
{
  vtkNew<vtkXMLPolyDataReader> mesh;
  mesh->SetFileName((kData + "/plane.vtp").c_str());
  vtkNew<vtkSurfaceGeodesicPath> path;
  path->SetInputConnection(mesh->GetOutputPort());
  path->SetStartVertex(0);
  path->SetEndVertex(960);

  const std::string file = kOutput + "/cxx_plane_baseline.vtp";
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(path->GetOutputPort());
  writer->SetFileName(file.c_str());
  writer->SetDataModeToBinary();
  ASSERT_EQ(writer->Write(), 1);

  vtkNew<vtkXMLPolyDataReader> baseline;
  baseline->SetFileName(file.c_str());
  vtkNew<vtkGeodesicPathComparison> comparison;
  comparison->SetInputConnection(0, path->GetOutputPort());
  comparison->SetBaselineConnection(baseline->GetOutputPort());
  comparison->SetHausdorffTolerance(1e-12);
  comparison->SetLengthTolerance(1e-12);
  comparison->Update();
  EXPECT_TRUE(comparison->GetPassed()) << comparison->GetReport();
  EXPECT_EQ(comparison->GetFailedChecks(), 0);
  EXPECT_TRUE(Contains(comparison->GetReport(), "PASS: the result matches the baseline"));
  const vtkIdType n = path->GetOutput()->GetNumberOfPoints();
  EXPECT_EQ(comparison->GetResultNumberOfPoints(), n);
  EXPECT_EQ(comparison->GetBaselineNumberOfPoints(), n);
  EXPECT_EQ(comparison->GetNumberOfCorrespondingPoints(), n);
  EXPECT_LT(comparison->GetHausdorffDistance(), 1e-15);
  // The diagonal of the square [-1, 1]^2.
  EXPECT_NEAR(comparison->GetResultLength(), 2.0 * std::sqrt(2.0), 1e-12);
  vtkDataArray* distance = comparison->GetOutput()->GetPointData()->GetArray("BaselineDistance");
  ASSERT_NE(distance, nullptr);
  EXPECT_EQ(distance->GetNumberOfTuples(), n);
  EXPECT_LT(distance->GetRange()[1], 1e-15);

  // A different end vertex: the pipeline re-runs and the comparison fails.
  path->SetEndVertex(959);
  comparison->Update();
  EXPECT_FALSE(comparison->GetPassed());
  EXPECT_TRUE(comparison->GetFailedChecks() & vtkGeodesicPathComparison::HAUSDORFF);
  EXPECT_TRUE(comparison->GetFailedChecks() & vtkGeodesicPathComparison::LENGTH);
  EXPECT_TRUE(Contains(comparison->GetReport(), "Hausdorff distance: the polylines are "))
    << comparison->GetReport();
  // Vertex 959 is one grid step (2/30) from 960 before jitter: the ends
  // are about that far apart.
  EXPECT_GT(comparison->GetHausdorffDistance(), 0.03);
  EXPECT_LT(comparison->GetHausdorffDistance(), 0.07);
  EXPECT_EQ(comparison->GetOutput()->GetFieldData()->GetArray("BaselineComparisonPassed")
              ->GetTuple1(0), 0.0);
}

TEST(GeodesicPathComparison, PointMovedOffThePlane)
{
  vtkNew<vtkXMLPolyDataReader> mesh;
  mesh->SetFileName((kData + "/plane.vtp").c_str());
  vtkNew<vtkSurfaceGeodesicPath> path;
  path->SetInputConnection(mesh->GetOutputPort());
  path->SetStartVertex(0);
  path->SetEndVertex(960);
  path->Update();
  vtkNew<vtkPolyData> moved;
  moved->DeepCopy(path->GetOutput());
  const vtkIdType k = moved->GetNumberOfPoints() / 3;
  double x[3];
  moved->GetPoint(k, x);
  moved->GetPoints()->SetPoint(k, x[0], x[1], x[2] + 1e-3);

  vtkNew<vtkGeodesicPathComparison> comparison;
  EXPECT_FALSE(comparison->Compare(moved, path->GetOutput()));
  EXPECT_EQ(comparison->GetFailedChecks(),
    vtkGeodesicPathComparison::HAUSDORFF | vtkGeodesicPathComparison::LENGTH);
  EXPECT_NEAR(comparison->GetHausdorffDistance(), 1e-3, 1e-15);
  EXPECT_FALSE(comparison->GetHausdorffOnBaseline());
  const std::string report = comparison->GetReport();
  EXPECT_TRUE(Contains(report, "the polylines are 0.001 apart, more than the tolerance 1e-06"))
    << report;
  EXPECT_TRUE(Contains(report, "result point " + std::to_string(k) + " ")) << report;
  // The same path against itself, after the check: passes again.
  EXPECT_TRUE(comparison->Compare(path->GetOutput(), path->GetOutput())) << comparison->GetReport();
}

// Result: (0,0) (1,0) (2,0). Baseline: (0,0) (1,0.5) (2,0). The farthest
// sample is the baseline's corner, 0.5 above the result, sqrt(1.25) along
// the baseline; the result's middle vertex is 0.5 / sqrt(1.25) from it.
TEST(GeodesicPathComparison, KnownDistancesWithoutArrays)
{
  auto result = Polyline({ { 0, 0 }, { 1, 0 }, { 2, 0 } });
  auto baseline = Polyline({ { 0, 0 }, { 1, 0.5 }, { 2, 0 } });
  vtkNew<vtkGeodesicPathComparison> comparison;
  comparison->SetLengthTolerance(0.2);
  comparison->SetHausdorffTolerance(0.4);
  EXPECT_FALSE(comparison->Compare(result, baseline));
  EXPECT_EQ(comparison->GetFailedChecks(), vtkGeodesicPathComparison::HAUSDORFF)
    << comparison->GetReport();
  EXPECT_NEAR(comparison->GetHausdorffDistance(), 0.5, 1e-15);
  EXPECT_TRUE(comparison->GetHausdorffOnBaseline());
  EXPECT_NEAR(comparison->GetHausdorffArcLength(), std::sqrt(1.25), 1e-15);
  EXPECT_NEAR(comparison->GetBaselineLength(), 2.0 * std::sqrt(1.25), 1e-15);
  EXPECT_NEAR(comparison->GetRelativeLengthDifference(), 2.0 / (2.0 * std::sqrt(1.25)) - 1.0, 1e-15);
  const std::string report = comparison->GetReport();
  EXPECT_TRUE(Contains(report, "The worst deviation is baseline point 1 (1, 0.5, 0), at arc "
                               "length 1.11803 of 2.23607 (50.0% along the baseline), 0.5 from "
                               "the result"))
    << report;
  EXPECT_TRUE(Contains(report, "no filter arrays in either input")) << report;
  vtkDataArray* distance = comparison->GetOutput()->GetPointData()->GetArray("BaselineDistance");
  ASSERT_NE(distance, nullptr);
  EXPECT_NEAR(distance->GetTuple1(1), 0.5 / std::sqrt(1.25), 1e-15);

  comparison->SetHausdorffTolerance(0.5);
  EXPECT_TRUE(comparison->Compare(result, baseline)) << comparison->GetReport();
  // Point counts: tolerated differences.
  auto longer = Polyline({ { 0, 0 }, { 0.5, 0 }, { 1, 0 }, { 2, 0 } });
  EXPECT_FALSE(comparison->Compare(longer, baseline));
  EXPECT_EQ(comparison->GetFailedChecks(), vtkGeodesicPathComparison::POINT_COUNT);
  comparison->SetPointCountTolerance(1);
  EXPECT_TRUE(comparison->Compare(longer, baseline)) << comparison->GetReport();
}

TEST(GeodesicPathComparison, EmptyAndMissingInputs)
{
  auto line = Polyline({ { 0, 0 }, { 1, 0 } });
  vtkNew<vtkPolyData> empty;
  vtkNew<vtkGeodesicPathComparison> comparison;
  EXPECT_FALSE(comparison->Compare(line, empty));
  EXPECT_EQ(comparison->GetFailedChecks(), vtkGeodesicPathComparison::INPUT);
  EXPECT_TRUE(Contains(comparison->GetReport(), "the baseline is empty (0 points)"))
    << comparison->GetReport();
  EXPECT_TRUE(Contains(comparison->GetReport(), "SetDataModeToBinary()"));
  EXPECT_FALSE(comparison->Compare(empty, empty));
  EXPECT_TRUE(Contains(comparison->GetReport(), "the result is empty (0 points)"));
}
