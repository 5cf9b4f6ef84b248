// Default endpoints for a mesh nobody has picked points on yet: two vertices
// far apart on its largest connected piece. The corners of the bounding box,
// the obvious alternative, land on different pieces of a surface made of
// several (an isosurface, an assembly) and the first path fails.
#pragma once

#include "geodesic/triangle_mesh.h"

namespace geodesic {

struct DefaultEndpoints {
  int start = TriangleMesh::kNone;  // mesh vertices (TriangleMesh::inputVertex names their points)
  int end = TriangleMesh::kNone;
  int component = TriangleMesh::kNone;  // the piece they lie on
  double componentArea = 0.0;
};

// The connected component with the largest surface area, and on it the two
// ends of a double sweep (the vertex farthest from the piece's first vertex,
// then the vertex farthest from that one), in straight-line distance: an
// approximate diameter, at two passes over the vertices. A mesh without faces
// gives kNone for both. The same input points whatever the mesh's vertex
// order.
DefaultEndpoints findDefaultEndpoints(const TriangleMesh& mesh);

}  // namespace geodesic
