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

/// Encodes arrays in the format of path's extension and writes them with
/// write_file_atomically (host/common/atomic_file.h): on failure path is untouched, the
/// temporary file removed, and the error says that the old file is kept.
///
/// @param[in] arrays    points and faces
/// @param[in] path      destination; .obj, .off, .ply or .stl
/// @param[in] options   binary or text
/// @param[out] notices  what the format could not store (STL: isolated vertices, polygons)
/// @return an error naming the path and the reason, or empty
std::string save_mesh(const MeshArrays& arrays, const std::filesystem::path& path,
                      const SaveOptions& options, std::vector<std::string>& notices);

}  // namespace ballmouse::sculpt
