// Helpers of the vtkSurfaceGeodesicPath tests: message capture, pipeline
// round trips through files, path invariants and reference lengths computed
// with the core directly.
#pragma once

#include <string>
#include <vector>

#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include "geodesic/geodesic_solver.h"

class vtkAlgorithm;
class vtkObject;
class vtkPolyData;
class vtkSurfaceGeodesicPath;

// Collects the error and warning messages an object emits (instead of
// printing them), so that tests can assert on their text.
class MessageCatcher : public vtkCommand
{
public:
  static MessageCatcher* New() { return new MessageCatcher; }
  void Execute(vtkObject* caller, unsigned long event, void* callData) override;
  void Attach(vtkObject* object);
  bool ErrorContains(const std::string& text) const;
  bool WarningContains(const std::string& text) const;
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
};

// One run of the filter with its messages and those of its executive.
struct FilterRun
{
  vtkSmartPointer<vtkPolyData> Output;
  vtkNew<MessageCatcher> Filter;
  vtkNew<MessageCatcher> Executive;
};

// Runs the filter with messages captured, through a writer downstream (which
// must accept the empty output). The file is not read back: VTK's reader
// complains about files without points.
void Execute(vtkSurfaceGeodesicPath* filter, FilterRun& run, const std::string& name);

// The output of `run` is empty (no points, no cells).
void ExpectEmpty(const FilterRun& run);

// Output directory for files written by the tests.
std::string TestOutputPath(const std::string& name);

// Writes data to a .vtp file with vtkXMLPolyDataWriter and reads it back.
// (WriterForReadBack) The writers use inline binary data: with Debian 12's
// expat (2.5.0-1+deb12u5) VTK 9.2's reader rejects the writer's default,
// base64-encoded appended data ("not well-formed (invalid token)").
vtkSmartPointer<vtkPolyData> WriteAndRead(vtkPolyData* data, const std::string& name);

// Runs `algorithm` and writes its output to `name` (.vtp) with
// vtkXMLPolyDataWriter in the same pipeline; returns the file read back.
vtkSmartPointer<vtkPolyData> RunToFile(vtkAlgorithm* algorithm, const std::string& name);

// A UV sphere of the given radius centred at the origin (vtkSphereSource).
vtkSmartPointer<vtkPolyData> MakeSphere(double radius, int theta, int phi);

// Field data value (first tuple) or NaN if the array is missing.
double FieldValue(vtkPolyData* data, const char* name);

// Checks what every non-empty output must satisfy (gtest assertions):
// one VTK_POLY_LINE cell per leg over all points, double points, sized
// arrays, ArcLength from 0 to GeodesicLength, and each point equal to the
// weighted sum of its ElementVertices on `surface`.
void CheckPathInvariants(vtkPolyData* path, vtkPolyData* surface, int expectedCells = 1);

// Path computed by the core directly on the triangles of `surface` (which
// must hold only triangles; the waypoints are vertices, by input point id),
// on a mesh built as the filter builds it, for comparison with the filter.
geodesic::GeodesicResult CorePath(vtkPolyData* surface,
  const std::vector<geodesic::SurfacePoint>& waypoints, const geodesic::GeodesicOptions& options);

// Great-circle distance between the radial projections of a and b onto the
// sphere of radius r centred at the origin.
double GreatCircle(const double a[3], const double b[3], double r);
