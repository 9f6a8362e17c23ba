// Loading a mesh file: strict parsing with messages that say what was wrong and where, then the
// halfedge mesh, its adjacency and normals.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "host/sculpt/adjacency.h"
#include "host/sculpt/mesh.h"

namespace ballmouse::sculpt {

struct LoadResult {
  std::string error;                 // nothing was loaded; names the file and the problem
  std::vector<std::string> notices;  // loaded, but something was skipped

  bool ok() const { return error.empty(); }
};

/// Reads and parses path (format from the extension) into arrays. Faces are not checked here.
LoadResult read_mesh_file(const std::filesystem::path& path, MeshArrays& arrays);

/// read_mesh_file, then build_mesh (skipped faces become a notice), adjacency and normals.
/// A file without a single vertex is an error.
///
/// @param[in] path        .obj, .off, .ply or .stl
/// @param[out] mesh       the mesh, vertices in file order
/// @param[out] adjacency  its adjacency
LoadResult load_mesh(const std::filesystem::path& path, Mesh& mesh, MeshAdjacency& adjacency);

}  // namespace ballmouse::sculpt
