// The stress family of meshes as other tools make them, with what rounding
// and careless export leave in them (issue 27): UV spheres whose poles are
// one copy of the pole point per meridian, differing in their last bits
// (and whose seam column repeats the first one, as sin(2 pi) is not 0),
// capped cylinders whose cap centres are a copy per fan triangle, planes
// with slivers, caps, flat triangles filling T-junctions, zero-length edges
// and duplicated triangles. Generated, at any scale and offset.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "test_meshes.h"

namespace geodesic {
namespace testing {

// A UV sphere of nLon meridians and nLat bands; each pole is nLon points
// (nLon + 1 with the seam column), moved by up to `ulps` units in the last
// place of the radius. Its pole triangles then have an area some 1e-16 of
// the others, and the copies are welded only within a tolerance.
MeshArrays uvSphereWithCopiedPoles(int nLon, int nLat, double ulps, bool seamColumn,
                                   unsigned seed);

// A closed cylinder (radius 1, height 2) of nAround x nHeight cells, its two
// caps fans whose centre is a separate copy for every fan triangle, moved
// by up to `ulps` units in the last place.
MeshArrays cappedCylinderWithSplitFans(int nAround, int nHeight, double ulps, unsigned seed);

// The unit square as an n x n grid, then `defects` random defects: flat
// triangles filling T-junctions (a face split at the middle of an edge, the
// face across it not, and the flat triangle over the edge), caps (a corner
// moved onto its opposite edge to 1e-14), slivers (a corner moved to 1e-9
// of it), zero-length edges (a point split into an exact copy used by part
// of its fan, with a triangle joining the two), and duplicated triangles.
MeshArrays planeWithDefects(int n, int defects, unsigned seed);

// Every point x becomes offset + scale * x.
void transform(MeshArrays& m, double scale, double offset);

}  // namespace testing
}  // namespace geodesic
