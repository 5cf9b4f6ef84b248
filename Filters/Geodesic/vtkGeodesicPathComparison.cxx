#include "vtkGeodesicPathComparison.h"

#include "vtkGeodesicPathComparisonGeometry.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkGeodesicPathComparison);

using vtkgeodesiccomparison::Format;
using vtkgeodesiccomparison::FormatPoint;
using vtkgeodesiccomparison::Path;

namespace
{
// The arrays vtkSurfaceGeodesicPath writes.
const char* const kPointArrays[] = { "ArcLength", "ElementType", "ElementId", "ElementVertices",
  "ParametricCoordinates" };
const char* const kFieldArrays[] = { "GeodesicLength", "InitialPathLength", "Iterations",
  "LocallyShortest", "GloballyShortest" };
// Point arrays whose values must be equal at corresponding points.
const char* const kEqualArrays[] = { "ElementType", "ElementId", "ElementVertices" };

struct Outcome
{
  const char* Name;
  bool Passed;
  std::string Text; // a clause: what was measured, and on failure by how much and where
};

// "at arc length 1.23 of 2.83 (43% along the result)"
std::string Along(double arc, double length, const char* whose)
{
  const double percent = length > 0.0 ? 100.0 * arc / length : 0.0;
  return "at arc length " + Format("%.6g", arc) + " of " + Format("%.6g", length) + " (" +
    Format("%.1f", percent) + "% along the " + whose + ")";
}

std::string ElementValue(vtkDataArray* a, vtkIdType i)
{
  std::string s;
  for (int c = 0; c < a->GetNumberOfComponents(); ++c)
  {
    s += (c ? " " : "") + Format("%.0f", a->GetComponent(i, c));
  }
  if (a->GetNumberOfComponents() > 1)
  {
    s = "(" + s + ")";
  }
  if (std::string(a->GetName()) == "ElementType")
  {
    const int t = static_cast<int>(a->GetComponent(i, 0));
    s += t == 0 ? " (vertex)" : (t == 1 ? " (edge)" : (t == 2 ? " (face)" : ""));
  }
  return s;
}

bool SameTuple(vtkDataArray* a, vtkIdType i, vtkDataArray* b, vtkIdType j)
{
  for (int c = 0; c < a->GetNumberOfComponents(); ++c)
  {
    if (a->GetComponent(i, c) != b->GetComponent(j, c))
    {
      return false;
    }
  }
  return true;
}

std::string Join(const std::vector<std::string>& parts, const char* separator)
{
  std::string s;
  for (std::size_t i = 0; i < parts.size(); ++i)
  {
    s += (i ? separator : "") + parts[i];
  }
  return s;
}
} // namespace

vtkGeodesicPathComparison::vtkGeodesicPathComparison()
{
  this->SetNumberOfInputPorts(2);
  this->Reset();
}

vtkGeodesicPathComparison::~vtkGeodesicPathComparison() = default;

void vtkGeodesicPathComparison::SetBaselineConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkGeodesicPathComparison::SetBaselineData(vtkDataObject* data)
{
  this->SetInputData(1, data);
}

bool vtkGeodesicPathComparison::Compare(vtkPolyData* result, vtkPolyData* baseline)
{
  this->SetInputData(0, result);
  this->SetInputData(1, baseline);
  this->Update();
  return this->Passed;
}

int vtkGeodesicPathComparison::FillInputPortInformation(int port, vtkInformation* info)
{
  (void)port; // port 0 the result, port 1 the baseline: both polydata
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

void vtkGeodesicPathComparison::Reset()
{
  this->Passed = false;
  this->FailedChecks = INPUT;
  this->Report = "FAIL: no comparison has run yet.";
  this->ResultNumberOfPoints = this->BaselineNumberOfPoints = 0;
  this->ResultLength = this->BaselineLength = this->RelativeLengthDifference = 0.0;
  this->HausdorffDistance = this->HausdorffArcLength = 0.0;
  this->HausdorffOnBaseline = false;
  this->MaximumArcLengthDifference = 0.0;
  this->NumberOfCorrespondingPoints = 0;
}

int vtkGeodesicPathComparison::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  this->Reset();
  vtkPolyData* result = vtkPolyData::GetData(inputVector[0]);
  vtkPolyData* baseline = vtkPolyData::GetData(inputVector[1]);
  vtkPolyData* output = vtkPolyData::GetData(outputVector);
  if (result)
  {
    output->ShallowCopy(result);
  }
  auto finish = [&](const std::vector<Outcome>& outcomes) {
    std::vector<std::string> failed, passed, names;
    for (const Outcome& o : outcomes)
    {
      (o.Passed ? passed : failed).push_back(o.Text);
      if (!o.Passed)
      {
        names.push_back(o.Name);
      }
    }
    this->Passed = failed.empty();
    if (this->Passed)
    {
      this->Report = "PASS: the result matches the baseline: " + Join(passed, "; ") + ".";
    }
    else
    {
      this->Report = "FAIL: the result differs from the baseline in " +
        std::to_string(failed.size()) + " of " + std::to_string(outcomes.size()) + " checks (" +
        Join(names, ", ") + "). " + Join(failed, " ") +
        (passed.empty() ? std::string() : " Passed: " + Join(passed, "; ") + ".");
    }
    vtkNew<vtkIntArray> passedArray;
    passedArray->SetName("BaselineComparisonPassed");
    passedArray->InsertNextValue(this->Passed ? 1 : 0);
    output->GetFieldData()->AddArray(passedArray);
    vtkNew<vtkDoubleArray> hausdorff;
    hausdorff->SetName("BaselineHausdorffDistance");
    hausdorff->InsertNextValue(this->HausdorffDistance);
    output->GetFieldData()->AddArray(hausdorff);
    return 1;
  };

  this->FailedChecks = 0;
  this->ResultNumberOfPoints = result ? result->GetNumberOfPoints() : 0;
  this->BaselineNumberOfPoints = baseline ? baseline->GetNumberOfPoints() : 0;
  if (!result || !baseline || this->ResultNumberOfPoints == 0 ||
    this->BaselineNumberOfPoints == 0)
  {
    std::vector<std::string> what;
    if (!result || this->ResultNumberOfPoints == 0)
    {
      what.push_back(std::string("the result is ") + (result ? "empty (0 points)" : "missing") +
        " (did the filter report an error?)");
    }
    if (!baseline || this->BaselineNumberOfPoints == 0)
    {
      what.push_back(std::string("the baseline is ") +
        (baseline ? "empty (0 points)" : "missing") +
        ": was it read? (VTK 9.2 on Debian 12 cannot read .vtp written in appended mode; write "
        "baselines with SetDataModeToBinary())");
    }
    this->FailedChecks = INPUT;
    return finish({ { "input", false, "Input: " + Join(what, "; ") + "." } });
  }

  const Path rPath = vtkgeodesiccomparison::ExtractPath(result);
  const Path bPath = vtkgeodesiccomparison::ExtractPath(baseline);
  std::vector<Outcome> outcomes;

  // Point count.
  {
    const vtkIdType nr = this->ResultNumberOfPoints, nb = this->BaselineNumberOfPoints;
    const vtkIdType d = nr > nb ? nr - nb : nb - nr;
    Outcome o{ "point count", d <= this->PointCountTolerance, "" };
    if (d == 0)
    {
      o.Text = "point count " + std::to_string(nr) + " in both";
    }
    else
    {
      o.Text = "point count " + std::to_string(nr) + " in the result and " + std::to_string(nb) +
        " in the baseline, " + std::to_string(d) + (nr > nb ? " more" : " fewer") +
        " (tolerance " + std::to_string(this->PointCountTolerance) + ")";
      if (!o.Passed)
      {
        o.Text = "Point count: the result has " + std::to_string(nr) + " points, the baseline " +
          std::to_string(nb) + ": " + std::to_string(d) + (nr > nb ? " more" : " fewer") +
          ", more than the tolerance of " + std::to_string(this->PointCountTolerance) + ".";
      }
    }
    outcomes.push_back(o);
    this->FailedChecks |= o.Passed ? 0 : POINT_COUNT;
  }

  // Total length.
  {
    vtkDataArray* rField = result->GetFieldData()->GetArray("GeodesicLength");
    vtkDataArray* bField = baseline->GetFieldData()->GetArray("GeodesicLength");
    const bool fromField = this->UseLengthField && rField && bField &&
      rField->GetNumberOfTuples() > 0 && bField->GetNumberOfTuples() > 0;
    const double r = fromField ? rField->GetComponent(0, 0) : rPath.Length;
    const double b = fromField ? bField->GetComponent(0, 0) : bPath.Length;
    this->ResultLength = r;
    this->BaselineLength = b;
    double rel = b != 0.0 ? (r - b) / b : (r == 0.0 ? 0.0 : std::numeric_limits<double>::infinity());
    this->RelativeLengthDifference = rel;
    const bool ok = std::fabs(rel) <= this->LengthTolerance;
    const std::string source = fromField ? " (GeodesicLength field data)" : "";
    Outcome o{ "total length", ok, "" };
    if (ok)
    {
      o.Text = "total length " + Format("%.10g", r) + source + ", relative difference " +
        Format("%.3g", rel) + " (tolerance " + Format("%.3g", this->LengthTolerance) + ")";
    }
    else
    {
      o.Text = "Total length: the result's " + Format("%.10g", r) + " differs from the baseline's " +
        Format("%.10g", b) + source + " by " + Format("%.3g", rel) +
        " relative, more than the tolerance " + Format("%.3g", this->LengthTolerance) +
        ": the result is " + (r < b ? "shorter" : "longer") + " by " +
        Format("%.3g", std::fabs(r - b)) + ".";
    }
    outcomes.push_back(o);
    this->FailedChecks |= ok ? 0 : LENGTH;
  }

  // Hausdorff distance, both ways; and each result point's distance.
  {
    const auto fromResult = vtkgeodesiccomparison::MaximumDeviation(rPath, bPath);
    const auto fromBaseline = vtkgeodesiccomparison::MaximumDeviation(bPath, rPath);
    const bool onBaseline = fromBaseline.Distance > fromResult.Distance;
    const auto& worst = onBaseline ? fromBaseline : fromResult;
    this->HausdorffDistance = worst.Distance;
    this->HausdorffArcLength = worst.Arc;
    this->HausdorffOnBaseline = onBaseline;
    const bool ok = worst.Distance <= this->HausdorffTolerance;
    Outcome o{ "Hausdorff distance", ok, "" };
    if (ok)
    {
      o.Text = "Hausdorff distance " + Format("%.3g", worst.Distance) + " (tolerance " +
        Format("%.3g", this->HausdorffTolerance) + ")";
    }
    else
    {
      const char* whose = onBaseline ? "baseline" : "result";
      const char* other = onBaseline ? "result" : "baseline";
      const std::string sample = worst.PointId >= 0
        ? std::string(whose) + " point " + std::to_string(worst.PointId)
        : "the midpoint of a " + std::string(whose) + " segment";
      o.Text = "Hausdorff distance: the polylines are " + Format("%.3g", worst.Distance) +
        " apart, more than the tolerance " + Format("%.3g", this->HausdorffTolerance) +
        ". The worst deviation is " + sample + " " + FormatPoint(worst.Where) + ", " +
        Along(worst.Arc, onBaseline ? bPath.Length : rPath.Length, whose) + ", " +
        Format("%.3g", worst.Distance) + " from the " + other + ", whose closest point is " +
        Along(worst.ArcOnOther, onBaseline ? rPath.Length : bPath.Length, other) + ".";
    }
    outcomes.push_back(o);
    this->FailedChecks |= ok ? 0 : HAUSDORFF;

    vtkNew<vtkDoubleArray> distance;
    distance->SetName("BaselineDistance");
    distance->SetNumberOfTuples(this->ResultNumberOfPoints);
    for (vtkIdType i = 0; i < this->ResultNumberOfPoints; ++i)
    {
      vtkgeodesiccomparison::Point x;
      result->GetPoint(i, x.data());
      distance->SetValue(i, vtkgeodesiccomparison::DistanceToPath(x, bPath).Distance);
    }
    output->GetPointData()->AddArray(distance);
  }

  if (!this->CheckArrays)
  {
    return finish(outcomes);
  }

  // Arrays: presence and shape.
  std::vector<std::string> problems;
  vtkPointData* rpd = result->GetPointData();
  vtkPointData* bpd = baseline->GetPointData();
  int compared = 0;
  auto presence = [&](vtkFieldData* r, vtkFieldData* b, const char* name, const char* kind) {
    vtkDataArray* ra = r->GetArray(name);
    vtkDataArray* ba = b->GetArray(name);
    if (!ra && !ba)
    {
      return false;
    }
    if (!ra || !ba)
    {
      problems.push_back(std::string("the ") + kind + " array " + name + " is missing from the " +
        (ra ? "baseline" : "result"));
      return false;
    }
    if (ra->GetNumberOfComponents() != ba->GetNumberOfComponents())
    {
      problems.push_back(std::string(name) + " has " +
        std::to_string(ra->GetNumberOfComponents()) + " components in the result and " +
        std::to_string(ba->GetNumberOfComponents()) + " in the baseline");
      return false;
    }
    ++compared;
    return true;
  };
  for (const char* name : kPointArrays)
  {
    presence(rpd, bpd, name, "point");
  }
  for (const char* name : kFieldArrays)
  {
    const std::string flag = name;
    if (presence(result->GetFieldData(), baseline->GetFieldData(), name, "field") &&
      (flag == "LocallyShortest" || flag == "GloballyShortest"))
    {
      vtkDataArray* ra = result->GetFieldData()->GetArray(name);
      vtkDataArray* ba = baseline->GetFieldData()->GetArray(name);
      if (ra->GetNumberOfTuples() > 0 && ba->GetNumberOfTuples() > 0 &&
        ra->GetComponent(0, 0) != ba->GetComponent(0, 0))
      {
        problems.push_back(flag + " is " + Format("%.0f", ra->GetComponent(0, 0)) +
          " in the result and " + Format("%.0f", ba->GetComponent(0, 0)) + " in the baseline");
      }
    }
  }

  // Corresponding points: a baseline point within HausdorffTolerance of the
  // result point; of several (a closed loop's ends), the nearest along the path.
  std::vector<vtkIdType> match(static_cast<std::size_t>(this->ResultNumberOfPoints), -1);
  for (vtkIdType i = 0; i < this->ResultNumberOfPoints; ++i)
  {
    double x[3], y[3];
    result->GetPoint(i, x);
    const double arc = rPath.ArcAtPoint(i);
    double bestArc = std::numeric_limits<double>::infinity();
    for (vtkIdType j = 0; j < this->BaselineNumberOfPoints; ++j)
    {
      baseline->GetPoint(j, y);
      const double d = std::sqrt(vtkMath::Distance2BetweenPoints(x, y));
      const double da = std::fabs(bPath.ArcAtPoint(j) - arc);
      if (d <= this->HausdorffTolerance && da < bestArc)
      {
        bestArc = da;
        match[i] = j;
      }
    }
    this->NumberOfCorrespondingPoints += match[i] >= 0 ? 1 : 0;
  }

  // Values at corresponding points.
  for (const char* name : kEqualArrays)
  {
    vtkDataArray* ra = rpd->GetArray(name);
    vtkDataArray* ba = bpd->GetArray(name);
    if (!ra || !ba || ra->GetNumberOfComponents() != ba->GetNumberOfComponents())
    {
      continue; // reported above
    }
    vtkIdType differing = 0, first = -1;
    for (vtkIdType i = 0; i < this->ResultNumberOfPoints; ++i)
    {
      if (match[i] >= 0 && !SameTuple(ra, i, ba, match[i]))
      {
        first = differing++ == 0 ? i : first;
      }
    }
    if (differing > 0)
    {
      problems.push_back(std::string(name) + " differs at " + std::to_string(differing) +
        " of " + std::to_string(this->NumberOfCorrespondingPoints) +
        " corresponding points, first at result point " + std::to_string(first) + " " +
        Along(rPath.ArcAtPoint(first), rPath.Length, "result") + ": result " +
        ElementValue(ra, first) + ", baseline " + ElementValue(ba, match[first]));
    }
  }
  vtkDataArray* ra = rpd->GetArray("ArcLength");
  vtkDataArray* ba = bpd->GetArray("ArcLength");
  if (ra && ba && ra->GetNumberOfComponents() == 1 && ba->GetNumberOfComponents() == 1)
  {
    vtkIdType worst = -1;
    for (vtkIdType i = 0; i < this->ResultNumberOfPoints; ++i)
    {
      if (match[i] >= 0)
      {
        const double d = std::fabs(ra->GetComponent(i, 0) - ba->GetComponent(match[i], 0));
        if (worst < 0 || d > this->MaximumArcLengthDifference)
        {
          this->MaximumArcLengthDifference = d;
          worst = i;
        }
      }
    }
    if (this->MaximumArcLengthDifference > this->ArcLengthTolerance)
    {
      problems.push_back("ArcLength differs by up to " +
        Format("%.3g", this->MaximumArcLengthDifference) + " (tolerance " +
        Format("%.3g", this->ArcLengthTolerance) + "), at result point " + std::to_string(worst) +
        " " + Along(rPath.ArcAtPoint(worst), rPath.Length, "result"));
    }
  }

  Outcome o{ "arrays", problems.empty(), "" };
  const std::string matched = std::to_string(this->NumberOfCorrespondingPoints) + " of " +
    std::to_string(this->ResultNumberOfPoints) + " result points correspond to baseline points";
  if (o.Passed)
  {
    o.Text = compared == 0 ? std::string("no filter arrays in either input")
                           : std::to_string(compared) + " filter arrays in both, agreeing where " +
        matched;
  }
  else
  {
    o.Text = "Arrays: " + Join(problems, "; ") + " (" + matched + ").";
  }
  outcomes.push_back(o);
  this->FailedChecks |= o.Passed ? 0 : ARRAYS;
  return finish(outcomes);
}

void vtkGeodesicPathComparison::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PointCountTolerance: " << this->PointCountTolerance << "\n";
  os << indent << "LengthTolerance: " << this->LengthTolerance << "\n";
  os << indent << "HausdorffTolerance: " << this->HausdorffTolerance << "\n";
  os << indent << "ArcLengthTolerance: " << this->ArcLengthTolerance << "\n";
  os << indent << "CheckArrays: " << this->CheckArrays << "\n";
  os << indent << "UseLengthField: " << this->UseLengthField << "\n";
  os << indent << "Passed: " << this->Passed << "\n";
  os << indent << "FailedChecks: " << this->FailedChecks << "\n";
  os << indent << "Report: " << this->Report << "\n";
}
