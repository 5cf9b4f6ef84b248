/**
 * @class   vtkGeodesicPathComparison
 * @brief   Regression check of a geodesic path against a baseline polyline.
 *
 * Compares a result polyline (input port 0, e.g. the output of
 * vtkSurfaceGeodesicPath) with a baseline polyline (input port 1, e.g. read
 * from a committed .vtp) and decides whether they match:
 *  - point count: equal, or within PointCountTolerance;
 *  - total length: relative difference within LengthTolerance (the polyline
 *    length recomputed from the points; the `GeodesicLength` field data with
 *    UseLengthField);
 *  - Hausdorff distance: the largest distance from either polyline to the
 *    other, within HausdorffTolerance (absolute). It is evaluated at every
 *    vertex and every segment midpoint of each polyline, to the closest point
 *    of the other polyline's segments;
 *  - arrays (CheckArrays): the arrays vtkSurfaceGeodesicPath writes (point
 *    data ArcLength, ElementType, ElementId, ElementVertices,
 *    ParametricCoordinates; field data GeodesicLength, InitialPathLength,
 *    Iterations, LocallyShortest, GloballyShortest) that either input has
 *    must be in both, with
 *    the same number of components. At corresponding points (a result point
 *    and the baseline point within HausdorffTolerance of it, the nearest along
 *    the path when several are), ElementType, ElementId and ElementVertices
 *    must be equal and ArcLength within ArcLengthTolerance; LocallyShortest
 *    and GloballyShortest must be equal.
 *
 * A polyline is the dataset's line cells in order (the legs of a split path
 * join at their shared waypoint); a dataset without line cells is its points
 * in id order.
 *
 * GetPassed() tells the verdict, GetFailedChecks() which checks failed (a
 * bit mask of the Check values), GetReport() explains it in one paragraph:
 * which check failed, by how much, and where along the path (arc length and
 * fraction of the path length) the worst difference is. An empty input fails
 * with a report saying so (a failed vtkSurfaceGeodesicPath run has an empty
 * output; a baseline that cannot be read is empty too. Note that VTK 9.2 on
 * Debian 12 cannot read .vtp files written in the default appended mode:
 * write baselines with vtkXMLPolyDataWriter::SetDataModeToBinary()).
 *
 * Output: a shallow copy of the result with the point array
 * `BaselineDistance` (each point's distance to the baseline polyline) and the
 * field data `BaselineComparisonPassed` (1 or 0) and
 * `BaselineHausdorffDistance`, so that a ParaView user can color the
 * deviation.
 *
 * From C++ or Python without a pipeline: Compare(result, baseline).
 */
#ifndef vtkGeodesicPathComparison_h
#define vtkGeodesicPathComparison_h

#include "SurfaceGeodesicsFiltersModule.h" // for the export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // for the report

class vtkPolyData;

class SURFACEGEODESICSFILTERS_EXPORT vtkGeodesicPathComparison : public vtkPolyDataAlgorithm
{
public:
  static vtkGeodesicPathComparison* New();
  vtkTypeMacro(vtkGeodesicPathComparison, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /**
   * The checks, as bits of GetFailedChecks().
   */
  enum Check
  {
    INPUT = 1,       // an input is missing or empty
    POINT_COUNT = 2, // the point counts differ by more than PointCountTolerance
    LENGTH = 4,      // the total lengths differ by more than LengthTolerance
    HAUSDORFF = 8,   // the polylines are farther apart than HausdorffTolerance
    ARRAYS = 16      // a filter array is missing or differs
  };

  ///@{
  /**
   * The baseline polyline (input port 1). The result is input port 0
   * (SetInputConnection / SetInputData).
   */
  void SetBaselineConnection(vtkAlgorithmOutput* output);
  void SetBaselineData(vtkDataObject* data);
  ///@}

  /**
   * Compares `result` with `baseline` (sets both inputs and updates);
   * returns GetPassed().
   */
  bool Compare(vtkPolyData* result, vtkPolyData* baseline);

  ///@{
  /**
   * Largest allowed difference of the point counts. Default 0 (equal).
   */
  vtkSetClampMacro(PointCountTolerance, int, 0, VTK_INT_MAX);
  vtkGetMacro(PointCountTolerance, int);
  ///@}

  ///@{
  /**
   * Largest allowed |result - baseline| / baseline of the total length.
   * Default 1e-6.
   */
  vtkSetClampMacro(LengthTolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(LengthTolerance, double);
  ///@}

  ///@{
  /**
   * Largest allowed Hausdorff distance between the polylines, in the units of
   * the points. Also the distance within which a result point corresponds to
   * a baseline point for the array comparison. Default 1e-6.
   */
  vtkSetClampMacro(HausdorffTolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(HausdorffTolerance, double);
  ///@}

  ///@{
  /**
   * Largest allowed difference of ArcLength at corresponding points. Default
   * 1e-6.
   */
  vtkSetClampMacro(ArcLengthTolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(ArcLengthTolerance, double);
  ///@}

  ///@{
  /**
   * Compare the arrays vtkSurfaceGeodesicPath writes. Default on; turn it off
   * for polylines from elsewhere.
   */
  vtkSetMacro(CheckArrays, bool);
  vtkGetMacro(CheckArrays, bool);
  vtkBooleanMacro(CheckArrays, bool);
  ///@}

  ///@{
  /**
   * Take the total lengths from the `GeodesicLength` field data instead of
   * recomputing them from the points (falls back to the recomputed length
   * when an input lacks the field). Default off: the points are the truth,
   * and a pipeline after the filter may move them without updating the field.
   */
  vtkSetMacro(UseLengthField, bool);
  vtkGetMacro(UseLengthField, bool);
  vtkBooleanMacro(UseLengthField, bool);
  ///@}

  ///@{
  /**
   * The verdict of the last comparison, the failed checks (bits of Check) and
   * the one-paragraph explanation (starts with "PASS:" or "FAIL:").
   */
  vtkGetMacro(Passed, bool);
  vtkGetMacro(FailedChecks, int);
  const char* GetReport() const { return this->Report.c_str(); }
  ///@}

  ///@{
  /**
   * Measurements of the last comparison.
   */
  vtkGetMacro(ResultNumberOfPoints, vtkIdType);
  vtkGetMacro(BaselineNumberOfPoints, vtkIdType);
  vtkGetMacro(ResultLength, double);
  vtkGetMacro(BaselineLength, double);
  vtkGetMacro(RelativeLengthDifference, double); // (result - baseline) / baseline
  vtkGetMacro(HausdorffDistance, double);
  /** Arc length, along the polyline it lies on, of the worst deviation. */
  vtkGetMacro(HausdorffArcLength, double);
  /** True when the worst deviation is a baseline sample (far from the result). */
  vtkGetMacro(HausdorffOnBaseline, bool);
  vtkGetMacro(MaximumArcLengthDifference, double);
  /** How many result points correspond to a baseline point. */
  vtkGetMacro(NumberOfCorrespondingPoints, vtkIdType);
  ///@}

protected:
  vtkGeodesicPathComparison();
  ~vtkGeodesicPathComparison() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation* request, vtkInformationVector** inputVector,
    vtkInformationVector* outputVector) override;

  int PointCountTolerance = 0;
  double LengthTolerance = 1e-6;
  double HausdorffTolerance = 1e-6;
  double ArcLengthTolerance = 1e-6;
  bool CheckArrays = true;
  bool UseLengthField = false;

  bool Passed = false;
  int FailedChecks = 0;
  std::string Report;
  vtkIdType ResultNumberOfPoints = 0;
  vtkIdType BaselineNumberOfPoints = 0;
  double ResultLength = 0.0;
  double BaselineLength = 0.0;
  double RelativeLengthDifference = 0.0;
  double HausdorffDistance = 0.0;
  double HausdorffArcLength = 0.0;
  bool HausdorffOnBaseline = false;
  double MaximumArcLengthDifference = 0.0;
  vtkIdType NumberOfCorrespondingPoints = 0;

private:
  vtkGeodesicPathComparison(const vtkGeodesicPathComparison&) = delete;
  void operator=(const vtkGeodesicPathComparison&) = delete;

  void Reset();
};

#endif
