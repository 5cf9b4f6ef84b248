// Parallel support of vtkSurfaceGeodesicPath, internal to the module (not
// wrapped): when ParaView (pvbatch or pvserver under MPI) splits the surface
// across ranks, a geodesic can cross any piece boundary, so the pieces are
// gathered to rank 0 and the points they share are merged back into one
// connected mesh; rank 0 computes the path, the other ranks output nothing.
#ifndef vtkSurfaceGeodesicGather_h
#define vtkSurfaceGeodesicGather_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <string>

class vtkInformation;
class vtkMultiProcessController;
class vtkPointSet;
class vtkPoints;
class vtkPolyData;

namespace vtksurfacegeodesics
{

class SurfaceGatherer
{
public:
  // The controller to gather over, or nullptr to run serially. Parallel means
  // the global controller has several processes AND the pipeline asks this
  // rank for one piece of several (as ParaView does under MPI); a plain
  // Update() on one rank of an MPI program asks for the whole data (one
  // piece), stays serial and never blocks waiting for the other ranks.
  static vtkMultiProcessController* GetController(vtkInformation* outInfo);

  // Collective (every rank must call it). Sends this rank's piece (null or
  // empty is fine; cells marked as duplicate ghosts are dropped) to rank 0 and
  // returns there the whole surface, its shared points merged; returns
  // nullptr on the other ranks. Points are merged by global point ids when
  // every non-empty piece has them, else by the vtkOriginalPointIds array
  // when every piece has it, else by exactly equal coordinates. When the ids
  // number the whole surface's points 0..N-1 (e.g. D3's global node ids),
  // they become the point ids of the gathered surface. While no rank's piece
  // changed, the previous surface is returned as is (same object and
  // modification time), so the filter's topology cache holds in parallel.
  vtkPolyData* GatherSurface(vtkMultiProcessController* controller, vtkPolyData* piece);

  // Collective. The points of every rank's piece of the Waypoints input, on
  // rank 0 (nullptr elsewhere): those of the one rank that has points; one
  // copy when every non-empty rank has the same points (a source replicated
  // on all ranks); else all of them in rank order (a distributed point set).
  static vtkSmartPointer<vtkPoints> GatherPoints(
    vtkMultiProcessController* controller, vtkPointSet* piece);

  // How the last gather merged the points, on rank 0: "global point ids",
  // "vtkOriginalPointIds" or "coordinates".
  const std::string& GetMergeKey() const { return this->MergeKey; }

private:
  vtkSmartPointer<vtkPolyData> Whole; // rank 0 only
  const vtkPolyData* Piece = nullptr; // compared, never dereferenced
  vtkMTimeType PieceMTime = 0;
  std::string MergeKey;
};

} // namespace vtksurfacegeodesics

#endif
