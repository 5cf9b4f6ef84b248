// The mesh topology of vtkSurfaceGeodesicPath's input, internal to the module
// (not wrapped): the surface of any vtkDataSet as a geodesic::TriangleMesh
// with the input's own point ids, exact duplicates welded, and the solvers on
// it (a batch: one per thread), rebuilt only when the input or the welding
// setting changes.
#ifndef vtkSurfaceGeodesicTopology_h
#define vtkSurfaceGeodesicTopology_h

#include "vtkType.h"

#include "geodesic/batch_paths.h"
#include "geodesic/geodesic_solver.h"
#include "geodesic/point_welding.h"
#include "geodesic/triangle_mesh.h"

#include <memory>
#include <string>
#include <vector>

class vtkDataSet;

namespace vtksurfacegeodesics
{

class SurfaceTopology
{
public:
  // Rebuilds the topology when `input` (compared by identity and
  // modification time), `mergeCoincidentPoints` or `mergeTolerance` (relative
  // to the box's diagonal) changed since the last call; returns true if it
  // did, with the build's warnings appended to `warnings`. A failed build
  // leaves BuildError() set.
  bool Update(vtkDataSet* input, bool mergeCoincidentPoints, double mergeTolerance,
    std::vector<std::string>& warnings);

  // Why the current input has no usable topology ("" when it has one).
  const std::string& BuildError() const { return this->Error; }

  // Valid when BuildError() is empty. Vertex ids are the input's point ids.
  const geodesic::TriangleMesh& Mesh() const { return this->MeshData; }
  // The solvers of the legs, kept between updates; Solver() is the calling
  // thread's (the batch's first).
  geodesic::PathBatch& Batch() { return *this->BatchData; }
  geodesic::GeodesicSolver& Solver() { return this->BatchData->solver(); }

  // The input cell of mesh face `face`.
  vtkIdType InputCell(int face) const
  {
    return this->TriangleCells[this->MeshData.inputTriangle(face)];
  }

  // The input's own point id of the corner of mesh face `face` at mesh vertex
  // `vertex`: after welding, the face's cell names it by one of the welded
  // ids, which is what the user sees in that cell.
  vtkIdType InputCorner(int face, int vertex) const;

  // The point whose vertex stands for input point `id` in the mesh: `id`
  // itself, or, when welding merged it, the first input point at the same
  // coordinates. `id` must be in range.
  vtkIdType Representative(vtkIdType id) const
  {
    return this->Welding.representative.empty() ? id : this->Welding.representative[id];
  }

  // Input points that coincide with an earlier point (within the tolerance
  // when welding is on, exactly when it is off), and the point count: a soup has most points doubled.
  vtkIdType CoincidentPoints() const { return this->Coincident; }
  vtkIdType NumberOfPoints() const { return this->MeshData.numVertices(); }

  // When welding is off and the input has coincident points, the sentence
  // that says the input looks like a triangle soup and names the option;
  // else "".
  std::string SoupHint() const;

private:
  // The solvers refer to MeshData: they are destroyed before MeshData is rebuilt.
  std::unique_ptr<geodesic::PathBatch> BatchData;
  geodesic::TriangleMesh MeshData;
  std::vector<vtkIdType> TriangleCells;
  geodesic::PointWelding Welding; // empty when welding is off
  std::vector<std::int64_t> InputTriangles; // before welding; empty when it changed nothing
  vtkIdType Coincident = 0;
  std::string Error;
  const vtkDataSet* Input = nullptr; // compared, never dereferenced
  vtkMTimeType InputMTime = 0;
  bool Merge = true;
  double Tolerance = 0;
};

} // namespace vtksurfacegeodesics

#endif
