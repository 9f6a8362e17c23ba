// STL reader, ASCII and binary: a triangle soup whose corners are joined into shared vertices
// (VertexWelder), numbered in order of first appearance. The stored facet normals are not used;
// normals are recomputed from the geometry.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "host/sculpt/mesh.h"

namespace ballmouse::sculpt {

/// Binary when the size is 84 + 50 n for the n in the header (a binary header may itself begin
/// with "solid"), ASCII when the text begins with "solid", an error otherwise.
///
/// @param[in] text      the whole file
/// @param[out] arrays   the welded triangles
/// @param[out] notices  what was skipped, for the user
/// @return an error naming the line or triangle, or empty
std::string read_stl(std::string_view text, MeshArrays& arrays, std::vector<std::string>& notices);

}  // namespace ballmouse::sculpt
