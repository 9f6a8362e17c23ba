// Saving a mesh file atomically, so that the user's file is never left half-written.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "host/sculpt/mesh.h"

namespace ballmouse::sculpt {

struct SaveOptions {
  bool binary = true;  // PLY, STL and OFF; OBJ is always text
};

/// Encodes arrays in the format of path's extension, writes a temporary file in the same
/// directory, flushes it to disk and renames it over path. On failure path is untouched and the
/// temporary file removed.
///
/// @param[in] arrays    points and faces
/// @param[in] path      destination; .obj, .off, .ply or .stl
/// @param[in] options   binary or text
/// @param[out] notices  what the format could not store (STL: isolated vertices, polygons)
/// @return an error naming the path and the reason, or empty
std::string save_mesh(const MeshArrays& arrays, const std::filesystem::path& path,
                      const SaveOptions& options, std::vector<std::string>& notices);

}  // namespace ballmouse::sculpt
