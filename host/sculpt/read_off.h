// Geomview OFF reader, ASCII and "OFF BINARY"; the optional per-vertex normals, colours and
// texture coordinates (N, C, ST prefixes) and face colours are skipped.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "host/sculpt/mesh.h"

namespace ballmouse::sculpt {

/// @param[in] text      the whole file
/// @param[out] arrays   vertices and faces in file order (a vertex index outside the file's
///                      vertex list is kept out of range so that build_mesh counts the face)
/// @param[out] notices  what was skipped, for the user
/// @return an error naming the line or element, or empty
std::string read_off(std::string_view text, MeshArrays& arrays, std::vector<std::string>& notices);

}  // namespace ballmouse::sculpt
