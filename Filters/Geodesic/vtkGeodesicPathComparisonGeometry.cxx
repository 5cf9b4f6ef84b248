#include "vtkGeodesicPathComparisonGeometry.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace vtkgeodesiccomparison
{

namespace
{
constexpr std::size_t kNone = static_cast<std::size_t>(-1);

double Distance(const Point& a, const Point& b)
{
  const double d[3] = { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
  return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
}

// Closest point of segment [a, b] to x, as the parameter t in [0, 1].
double ClosestParameter(const Point& x, const Point& a, const Point& b)
{
  const double ab[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const double ax[3] = { x[0] - a[0], x[1] - a[1], x[2] - a[2] };
  const double ab2 = ab[0] * ab[0] + ab[1] * ab[1] + ab[2] * ab[2];
  if (ab2 <= 0.0)
  {
    return 0.0; // a degenerate segment is its first point
  }
  const double t = (ax[0] * ab[0] + ax[1] * ab[1] + ax[2] * ab[2]) / ab2;
  return t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
}

void Append(Path& path, vtkPolyData* data, vtkIdType id, bool newSegment)
{
  Point x;
  data->GetPoint(id, x.data());
  const std::size_t index = path.Points.size();
  double arc = 0.0;
  if (index > 0)
  {
    arc = path.Arc.back() + (newSegment ? Distance(path.Points.back(), x) : 0.0);
    if (newSegment)
    {
      path.Segments.push_back({ index - 1, index });
    }
  }
  path.Points.push_back(x);
  path.PointIds.push_back(id);
  path.Arc.push_back(arc);
  if (path.PathIndex[id] == kNone)
  {
    path.PathIndex[id] = index;
  }
}
} // namespace

double Path::ArcAtPoint(vtkIdType id) const
{
  if (id < 0 || static_cast<std::size_t>(id) >= this->PathIndex.size() ||
    this->PathIndex[id] == kNone)
  {
    return 0.0;
  }
  return this->Arc[this->PathIndex[id]];
}

Path ExtractPath(vtkPolyData* data)
{
  Path path;
  const vtkIdType n = data ? data->GetNumberOfPoints() : 0;
  path.PathIndex.assign(static_cast<std::size_t>(n), kNone);
  if (n == 0)
  {
    return path;
  }
  vtkCellArray* lines = data->GetLines();
  if (!lines || lines->GetNumberOfCells() == 0)
  {
    // A bare point list: the points in id order are the path.
    for (vtkIdType id = 0; id < n; ++id)
    {
      Append(path, data, id, id > 0);
    }
  }
  else
  {
    auto it = vtk::TakeSmartPointer(lines->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType count;
      const vtkIdType* ids;
      it->GetCurrentCell(count, ids);
      for (vtkIdType k = 0; k < count; ++k)
      {
        if (ids[k] < 0 || ids[k] >= n)
        {
          continue; // a corrupt cell: skip the id rather than read out of range
        }
        // The first point of a cell either continues the path (the previous
        // cell ended there: do not repeat it) or starts a new piece, joined
        // to the path without a segment.
        if (k == 0 && !path.PointIds.empty() && path.PointIds.back() == ids[0])
        {
          continue;
        }
        Append(path, data, ids[k], k > 0);
      }
    }
  }
  path.Length = path.Arc.empty() ? 0.0 : path.Arc.back();
  return path;
}

Closest DistanceToPath(const Point& x, const Path& path)
{
  Closest best;
  best.Distance = std::numeric_limits<double>::infinity();
  if (path.Segments.empty())
  {
    for (std::size_t i = 0; i < path.Points.size(); ++i)
    {
      const double d = Distance(x, path.Points[i]);
      if (d < best.Distance)
      {
        best.Distance = d;
        best.Arc = path.Arc[i];
      }
    }
    return best;
  }
  for (const auto& s : path.Segments)
  {
    const Point& a = path.Points[s[0]];
    const Point& b = path.Points[s[1]];
    double t = ClosestParameter(x, a, b);
    // The ends exactly (a + (b - a) need not round to b), and the midpoint:
    // never closer than the segment, but exact, so that identical polylines
    // are 0 apart rather than a rounding error apart.
    const Point m = { 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]) };
    double d = t <= 0.0 ? Distance(x, a) : (t >= 1.0 ? Distance(x, b) : -1.0);
    if (d < 0.0)
    {
      const Point c = { a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]),
        a[2] + t * (b[2] - a[2]) };
      d = Distance(x, c);
    }
    const double dm = Distance(x, m);
    if (dm <= d)
    {
      d = dm;
      t = 0.5;
    }
    if (d < best.Distance)
    {
      best.Distance = d;
      best.Arc = path.Arc[s[0]] + t * (path.Arc[s[1]] - path.Arc[s[0]]);
    }
  }
  return best;
}

Deviation MaximumDeviation(const Path& from, const Path& to)
{
  Deviation worst;
  worst.Distance = -1.0;
  auto consider = [&](const Point& x, double arc, vtkIdType id) {
    const Closest c = DistanceToPath(x, to);
    if (c.Distance > worst.Distance)
    {
      worst.Distance = c.Distance;
      worst.Arc = arc;
      worst.ArcOnOther = c.Arc;
      worst.Where = x;
      worst.PointId = id;
    }
  };
  for (std::size_t i = 0; i < from.Points.size(); ++i)
  {
    consider(from.Points[i], from.Arc[i], from.PointIds[i]);
  }
  // Midpoints: the distance to the other path can peak inside a segment
  // (where the other path has a corner), not only at the vertices.
  for (const auto& s : from.Segments)
  {
    const Point& a = from.Points[s[0]];
    const Point& b = from.Points[s[1]];
    consider({ 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]) },
      0.5 * (from.Arc[s[0]] + from.Arc[s[1]]), -1);
  }
  if (worst.Distance < 0.0)
  {
    worst.Distance = 0.0;
  }
  return worst;
}

std::string Format(const char* format, double value)
{
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), format, value);
  return buffer;
}

std::string FormatPoint(const Point& x)
{
  return "(" + Format("%.6g", x[0]) + ", " + Format("%.6g", x[1]) + ", " +
    Format("%.6g", x[2]) + ")";
}

} // namespace vtkgeodesiccomparison
