// Polyline geometry for vtkGeodesicPathComparison, internal to the module (not
// wrapped): a vtkPolyData's line cells as one ordered path with arc lengths,
// and distances from points to a path's segments (for the Hausdorff check).
#ifndef vtkGeodesicPathComparisonGeometry_h
#define vtkGeodesicPathComparisonGeometry_h

#include "vtkType.h"

#include <array>
#include <string>
#include <vector>

class vtkPolyData;

namespace vtkgeodesiccomparison
{

using Point = std::array<double, 3>;

// The path of a polyline dataset, in the order of its line cells. Legs of a
// split path share their waypoint: a cell that starts where the previous one
// ended continues the path without repeating that point.
struct Path
{
  std::vector<Point> Points;        // path order
  std::vector<vtkIdType> PointIds;  // dataset point id of each path point
  std::vector<double> Arc;          // arc length from the start, per path point
  std::vector<std::array<std::size_t, 2>> Segments; // path indices, within cells
  std::vector<std::size_t> PathIndex; // path index of each dataset point (first visit)
  double Length = 0.0;

  // Arc length at a dataset point (0 when the point is not on a line cell).
  double ArcAtPoint(vtkIdType id) const;
};

// Builds the path from the line cells of `data`; without line cells, from
// its points in id order (a bare point list). Points not used by any line
// cell get PathIndex npos.
Path ExtractPath(vtkPolyData* data);

// The closest approach of a query point to a path.
struct Closest
{
  double Distance = 0.0;
  double Arc = 0.0; // arc length of the closest point along the path
};

// Distance from x to the closest point of the path's segments (to its only
// point when it has no segment). The path must have at least one point.
Closest DistanceToPath(const Point& x, const Path& path);

// The farthest a sample of `from` gets from `to`: its vertices and the
// midpoints of its segments, each to the closest point of `to`'s segments.
struct Deviation
{
  double Distance = 0.0;
  double Arc = 0.0;        // arc length of the sample along `from`
  double ArcOnOther = 0.0; // arc length of its closest point along `to`
  Point Where = { 0.0, 0.0, 0.0 };
  vtkIdType PointId = -1; // dataset point id of the sample, -1 for a midpoint
};
Deviation MaximumDeviation(const Path& from, const Path& to);

// printf-style formatting of one number ("%.3g", "%.10g", ...).
std::string Format(const char* format, double value);
// "(x, y, z)" with %.6g.
std::string FormatPoint(const Point& x);

} // namespace vtkgeodesiccomparison

#endif
