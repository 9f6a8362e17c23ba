// PLY reader, ASCII and binary (either byte order), with any property layout: the vertex
// element's x, y, z and the face element's vertex_indices (or vertex_index) list are read, every
// other element and property is skipped.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "host/sculpt/mesh.h"

namespace ballmouse::sculpt {

/// @param[in] text      the whole file
/// @param[out] arrays   vertices and faces in file order (a vertex index outside the vertex
///                      list is kept out of range so that build_mesh counts the face)
/// @param[out] notices  what was skipped, for the user
/// @return an error naming the header line or element, or empty
std::string read_ply(std::string_view text, MeshArrays& arrays, std::vector<std::string>& notices);

}  // namespace ballmouse::sculpt
