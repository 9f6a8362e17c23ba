// Wavefront OBJ reader: positions and polygon faces; texture coordinates, normals, groups and
// materials are not part of the sculpt model and are skipped.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "host/sculpt/mesh.h"

namespace ballmouse::sculpt {

/// @param[in] text       the whole file
/// @param[out] arrays    "v" lines in order, "f" lines in order (1-based and negative, relative
///                       indices resolved; an index that resolves to no vertex is kept out of
///                       range so that build_mesh counts the face)
/// @param[out] notices   what was skipped, for the user
/// @return an error naming the line, or empty
std::string read_obj(std::string_view text, MeshArrays& arrays, std::vector<std::string>& notices);

}  // namespace ballmouse::sculpt
