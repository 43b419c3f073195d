#pragma once
// STL files in and out. Tool geometry arrives as STL from CAD, usually in millimetres, hence `scale`.
#include <string>

#include "kernel/geometry/triangle_mesh.hpp"

namespace demcal::geometry {

// Reads a binary or ASCII STL and welds it (TriangleMesh::from_triangles); coordinates are multiplied
// by `scale` (0.001 for a file in millimetres). Binary is recognised by its size, 84 + 50 n bytes for
// the n triangles its header announces, because binary headers may begin with "solid" too.
// Facet normals in the file are ignored: the vertex order defines the outward side.
// Throws InputError "PATH: what went wrong" (cannot open, truncated, a bad ASCII line, no triangles...).
TriangleMesh read_stl(const std::string& path, double scale = 1.0);

// Writes a binary STL (little-endian, float coordinates, normals from the mesh).
// Throws std::runtime_error "PATH: cannot write file: reason".
void write_stl_binary(const std::string& path, const TriangleMesh& mesh);

}  // namespace demcal::geometry
