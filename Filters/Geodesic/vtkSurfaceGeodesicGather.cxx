#include "vtkSurfaceGeodesicGather.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataObject.h"
#include "vtkDataSetAttributes.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkMultiProcessController.h"
#include "vtkMultiProcessStream.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <functional>
#include <unordered_map>
#include <vector>

namespace vtksurfacegeodesics
{

namespace
{
// What a piece sends to merge its points by (gathered to rank 0 first, so
// that rank 0 can pick one key for all pieces).
enum KeyKind : int
{
  EmptyPiece = 0,
  Coordinates = 1,
  OriginalPointIds = 2,
  GlobalPointIds = 3
};
const char* const KeyArrayName = "vtkSurfaceGeodesicMergeKey";

// The four cell arrays of a vtkPolyData, in its cell numbering order.
vtkCellArray* GetCells(vtkPolyData* data, int type)
{
  switch (type)
  {
    case 0:
      return data->GetVerts();
    case 1:
      return data->GetLines();
    case 2:
      return data->GetPolys();
    default:
      return data->GetStrips();
  }
}
void SetCells(vtkPolyData* data, int type, vtkCellArray* cells)
{
  switch (type)
  {
    case 0:
      data->SetVerts(cells);
      break;
    case 1:
      data->SetLines(cells);
      break;
    case 2:
      data->SetPolys(cells);
      break;
    default:
      data->SetStrips(cells);
  }
}

// This rank's contribution: points, the four cell arrays without duplicate
// ghost cells, and the merge key as a point array.
vtkSmartPointer<vtkPolyData> MakePieceToSend(vtkPolyData* piece, int& kind)
{
  auto send = vtkSmartPointer<vtkPolyData>::New();
  kind = EmptyPiece;
  if (!piece || piece->GetNumberOfPoints() == 0)
  {
    return send;
  }
  send->SetPoints(piece->GetPoints());
  vtkUnsignedCharArray* ghosts = piece->GetCellGhostArray();
  vtkIdType cellId = 0; // vtkPolyData numbers verts, lines, polys, strips in turn
  for (int type = 0; type < 4; ++type)
  {
    vtkNew<vtkCellArray> kept;
    auto cells = vtk::TakeSmartPointer(GetCells(piece, type)->NewIterator());
    for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell(), ++cellId)
    {
      if (ghosts && (ghosts->GetValue(cellId) & vtkDataSetAttributes::DUPLICATECELL))
      {
        continue; // another rank owns it
      }
      vtkIdType n;
      const vtkIdType* ids;
      cells->GetCurrentCell(n, ids);
      kept->InsertNextCell(n, ids);
    }
    SetCells(send, type, kept);
  }

  kind = Coordinates;
  vtkDataArray* ids = piece->GetPointData()->GetGlobalIds();
  int idKind = GlobalPointIds;
  if (!ids)
  {
    ids = piece->GetPointData()->GetArray("vtkOriginalPointIds");
    idKind = OriginalPointIds;
  }
  if (ids && ids->GetNumberOfComponents() == 1 &&
    ids->GetNumberOfTuples() == piece->GetNumberOfPoints())
  {
    vtkNew<vtkIdTypeArray> key;
    key->SetName(KeyArrayName);
    key->SetNumberOfTuples(ids->GetNumberOfTuples());
    for (vtkIdType i = 0; i < ids->GetNumberOfTuples(); ++i)
    {
      key->SetValue(i, static_cast<vtkIdType>(ids->GetComponent(i, 0)));
    }
    send->GetPointData()->AddArray(key);
    kind = idKind;
  }
  return send;
}

// Exact coordinates as a hashable key (bit patterns, with -0 folded into +0).
using CoordinateKey = std::array<std::uint64_t, 3>;
CoordinateKey MakeCoordinateKey(const double x[3])
{
  CoordinateKey key;
  for (int k = 0; k < 3; ++k)
  {
    const double v = x[k] + 0.0;
    std::memcpy(&key[k], &v, sizeof(v));
  }
  return key;
}
struct CoordinateHash
{
  std::size_t operator()(const CoordinateKey& key) const
  {
    std::size_t h = 0;
    for (std::uint64_t v : key)
    {
      h ^= std::hash<std::uint64_t>()(v) + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
    }
    return h;
  }
};

// Rank 0: one surface from the pieces. `useIds` merges by the key array.
vtkSmartPointer<vtkPolyData> MergePieces(const std::vector<vtkPolyData*>& pieces, bool useIds)
{
  // Pass 1: a slot per distinct point, numbered in order of first sight.
  std::unordered_map<vtkIdType, vtkIdType> idSlot;
  std::unordered_map<CoordinateKey, vtkIdType, CoordinateHash> coordinateSlot;
  std::vector<std::vector<vtkIdType>> localToSlot(pieces.size());
  std::vector<std::array<double, 3>> slotPoint;
  for (std::size_t p = 0; p < pieces.size(); ++p)
  {
    vtkPolyData* piece = pieces[p];
    vtkIdTypeArray* key = useIds
      ? vtkIdTypeArray::SafeDownCast(piece->GetPointData()->GetArray(KeyArrayName))
      : nullptr;
    localToSlot[p].resize(piece->GetNumberOfPoints());
    for (vtkIdType i = 0; i < piece->GetNumberOfPoints(); ++i)
    {
      std::array<double, 3> x;
      piece->GetPoint(i, x.data());
      const vtkIdType next = static_cast<vtkIdType>(slotPoint.size());
      const vtkIdType slot = key
        ? idSlot.emplace(key->GetValue(i), next).first->second
        : coordinateSlot.emplace(MakeCoordinateKey(x.data()), next).first->second;
      if (slot == next)
      {
        slotPoint.push_back(x);
      }
      localToSlot[p][i] = slot;
    }
  }
  const vtkIdType numPoints = static_cast<vtkIdType>(slotPoint.size());

  // Ids that number exactly 0..N-1 keep their numbering, so that vertex ids
  // mean the same as on the undistributed surface.
  std::vector<vtkIdType> slotToPoint(numPoints);
  bool dense = useIds;
  for (const auto& entry : idSlot)
  {
    dense = dense && entry.first >= 0 && entry.first < numPoints;
    slotToPoint[entry.second] = entry.first;
  }
  if (!dense)
  {
    for (vtkIdType s = 0; s < numPoints; ++s)
    {
      slotToPoint[s] = s;
    }
  }

  auto whole = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(numPoints);
  for (vtkIdType s = 0; s < numPoints; ++s)
  {
    points->SetPoint(slotToPoint[s], slotPoint[s].data());
  }
  whole->SetPoints(points);

  // Pass 2: the cells of all pieces, verts first, then lines, polys, strips
  // (vtkPolyData's own order, so cell ids run piece by piece within a type).
  std::vector<vtkIdType> ids;
  for (int type = 0; type < 4; ++type)
  {
    vtkNew<vtkCellArray> merged;
    for (std::size_t p = 0; p < pieces.size(); ++p)
    {
      auto cells = vtk::TakeSmartPointer(GetCells(pieces[p], type)->NewIterator());
      for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
      {
        vtkIdType n;
        const vtkIdType* local;
        cells->GetCurrentCell(n, local);
        ids.resize(n);
        for (vtkIdType k = 0; k < n; ++k)
        {
          ids[k] = slotToPoint[localToSlot[p][local[k]]];
        }
        merged->InsertNextCell(n, ids.data());
      }
    }
    SetCells(whole, type, merged);
  }
  return whole;
}
} // namespace

//------------------------------------------------------------------------------
vtkMultiProcessController* SurfaceGatherer::GetController(vtkInformation* outInfo)
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (!controller || controller->GetNumberOfProcesses() < 2 || !outInfo ||
    !outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES()) ||
    !outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()))
  {
    return nullptr;
  }
  // One piece per rank, this rank's: how ParaView drives a parallel pipeline.
  const int pieces = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES());
  const int piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
  if (pieces != controller->GetNumberOfProcesses() || piece != controller->GetLocalProcessId())
  {
    return nullptr;
  }
  return controller;
}

//------------------------------------------------------------------------------
vtkPolyData* SurfaceGatherer::GatherSurface(
  vtkMultiProcessController* controller, vtkPolyData* piece)
{
  const int rank = controller->GetLocalProcessId();
  const int size = controller->GetNumberOfProcesses();

  // Gather again only if some rank's piece changed (each rank compares its
  // own piece: modification times are not comparable across processes).
  int changed = (!piece || piece != this->Piece || piece->GetMTime() != this->PieceMTime ||
                  (rank == 0 && !this->Whole))
    ? 1
    : 0;
  int anyChanged = changed;
  controller->AllReduce(&changed, &anyChanged, 1, vtkCommunicator::MAX_OP);
  this->Piece = piece;
  this->PieceMTime = piece ? piece->GetMTime() : 0;
  if (!anyChanged)
  {
    return rank == 0 ? this->Whole.Get() : nullptr;
  }

  int kind = EmptyPiece;
  vtkSmartPointer<vtkPolyData> send = MakePieceToSend(piece, kind);
  std::vector<int> kinds(size, EmptyPiece);
  controller->Gather(&kind, kinds.data(), 1, 0);
  std::vector<vtkSmartPointer<vtkDataObject>> received;
  controller->Gather(send, received, 0);
  if (rank != 0)
  {
    this->Whole = nullptr;
    return nullptr;
  }

  // Ids only if every non-empty piece has the same kind of ids.
  int common = EmptyPiece;
  std::vector<vtkPolyData*> pieces;
  for (int r = 0; r < size && r < static_cast<int>(received.size()); ++r)
  {
    vtkPolyData* data = vtkPolyData::SafeDownCast(received[r]);
    if (kinds[r] == EmptyPiece || !data || data->GetNumberOfPoints() == 0)
    {
      continue;
    }
    pieces.push_back(data);
    common = (common == EmptyPiece || common == kinds[r]) ? kinds[r] : Coordinates;
  }
  const bool useIds = common == GlobalPointIds || common == OriginalPointIds;
  this->MergeKey = common == GlobalPointIds ? "global point ids"
    : common == OriginalPointIds           ? "vtkOriginalPointIds"
                                           : "coordinates";
  this->Whole = MergePieces(pieces, useIds);
  return this->Whole;
}

//------------------------------------------------------------------------------
vtkSmartPointer<vtkPoints> SurfaceGatherer::GatherPoints(
  vtkMultiProcessController* controller, vtkPointSet* piece)
{
  vtkMultiProcessStream send;
  const vtkIdType n = piece && piece->GetPoints() ? piece->GetNumberOfPoints() : 0;
  send << static_cast<vtkTypeInt64>(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double x[3];
    piece->GetPoint(i, x);
    send << x[0] << x[1] << x[2];
  }
  std::vector<vtkMultiProcessStream> received;
  controller->Gather(send, received, 0);
  if (controller->GetLocalProcessId() != 0)
  {
    return nullptr;
  }

  std::vector<std::vector<double>> perRank;
  for (vtkMultiProcessStream& stream : received)
  {
    vtkTypeInt64 count = 0;
    stream >> count;
    std::vector<double> coordinates(3 * static_cast<std::size_t>(count));
    for (double& c : coordinates)
    {
      stream >> c;
    }
    if (count > 0)
    {
      perRank.push_back(std::move(coordinates));
    }
  }
  bool replicated = !perRank.empty();
  for (const std::vector<double>& coordinates : perRank)
  {
    replicated = replicated && coordinates == perRank.front();
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  for (std::size_t r = 0; r < (replicated ? 1 : perRank.size()); ++r)
  {
    for (std::size_t i = 0; i + 2 < perRank[r].size(); i += 3)
    {
      points->InsertNextPoint(perRank[r][i], perRank[r][i + 1], perRank[r][i + 2]);
    }
  }
  return points;
}

} // namespace vtksurfacegeodesics
