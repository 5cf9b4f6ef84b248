// Strict readers of the triangle-mesh formats geodesic-path takes from other
// tools: OBJ, PLY (ASCII and binary) and STL (ASCII and binary). They keep
// coordinates in double precision where the file has them (OBJ, ASCII PLY
// and STL, PLY double properties) and check everything they read: counts
// against the file size, indices against what exists, numbers that parse.
// Debian 12's VTK readers crash or abort on some malformed files (an OBJ face
// naming missing texture coordinates, an STL header claiming 2^31
// triangles) and read `v a b c` as the origin; these readers return an error
// naming the line or byte instead.
#ifndef geodesic_path_mesh_parsers_h
#define geodesic_path_mesh_parsers_h

#include <vtkSmartPointer.h>

#include <string>

class vtkPolyData;

namespace geodesic_path
{

// Each returns the mesh (double points, polygon cells), or nullptr with a
// one-line reason in `error` ("line 12: ...", "byte 84: ...").

// OBJ: points are the file's `v` lines in order (0-based ids); faces `f`
// with 1-based or negative (relative) indices, `v/vt/vn` corners checked
// against the `v`, `vt` and `vn` lines; other statements are ignored.
vtkSmartPointer<vtkPolyData> ReadObj(const std::string& path, std::string& error);

// PLY: the `vertex` element's x, y, z and the `face` element's vertex index
// list; other elements and properties are skipped.
vtkSmartPointer<vtkPolyData> ReadPly(const std::string& path, std::string& error);

// STL: triangles with their repeated corners merged where they are exactly
// equal (in order of first appearance, as VTK's reader numbers them).
vtkSmartPointer<vtkPolyData> ReadStl(const std::string& path, std::string& error);

} // namespace geodesic_path

#endif
