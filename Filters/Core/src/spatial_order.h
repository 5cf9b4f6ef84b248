// Vertices in Morton (Z-order) order of their positions: close in space,
// close in memory. The mesh renumbers its vertices so once it is built
// (TriangleMesh::VertexOrder::Spatial, for the front ends), and the search
// graph orders its own copy so in every case (search_graph.h).
//
// Why: the relaxation and the searches are memory-bound. A strip of
// triangles crossed by a path reads the positions and the faces of
// neighbouring vertices; in the input's numbering those lie anywhere in
// memory (a subdivided or scanned mesh numbers its points by how it made
// them), in Morton order mostly in the same or the next cache lines.
#pragma once

#include <vector>

#include "geodesic/vec3.h"

namespace geodesic {

// The ids 0..n-1 in Morton order of positions[id] in the bounding box of the
// finite ones (unreferenced points may be non-finite: they go last). 1024
// cells per axis are plenty for locality (a few vertices per occupied cell at
// millions of vertices, ordered by id within it). Applied to positions
// already in this order it gives the identity.
std::vector<int> mortonOrder(const Vec3* positions, int n);

}  // namespace geodesic
