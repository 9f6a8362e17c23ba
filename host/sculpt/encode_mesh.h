// The bytes of a mesh file. Text formats write each coordinate in the shortest form that reads
// back to the same float, so every format round-trips positions bit for bit.
#pragma once

#include <string>

#include "host/sculpt/mesh.h"
#include "host/sculpt/mesh_format.h"

namespace ballmouse::sculpt {

/// @param[in] arrays  points and faces; vertex order is kept (OBJ, OFF, PLY); STL stores
///                    triangles only, so polygons are split into fans from their first vertex
///                    and isolated vertices are lost
/// @param[in] format  the file format
/// @param[in] binary  binary PLY (little-endian), binary STL or "OFF BINARY"; OBJ is always text
/// @return the file contents
std::string encode_mesh(const MeshArrays& arrays, MeshFormat format, bool binary);

}  // namespace ballmouse::sculpt
