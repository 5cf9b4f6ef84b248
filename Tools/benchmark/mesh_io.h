// Wavefront OBJ reading and writing for the benchmark tools (v and f records
// only; polygons are fan-triangulated, texture and normal indices ignored).
//
// The file is read in one block and parsed with strtod/strtoll: the
// istringstream reader of the core tests (Testing/Core/obj_reader.h) takes
// tens of seconds on the subdivided meshes of millions of triangles.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace geodesic {
namespace bench {

// Fills `points` (3 doubles per vertex, file order) and `triangles` (3 ids
// per triangle, 0-based). Returns false with a message on I/O or parse errors.
bool readObj(const std::string& path, std::vector<double>& points,
             std::vector<std::int64_t>& triangles, std::string& error);

// Writes the mesh with round-trip precision (%.17g), so that a mesh written
// and read back is bit-identical.
bool writeObj(const std::string& path, const std::vector<double>& points,
              const std::vector<std::int64_t>& triangles, std::string& error);

}  // namespace bench
}  // namespace geodesic
