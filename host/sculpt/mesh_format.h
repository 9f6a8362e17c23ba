// The mesh file formats the core reads and writes, chosen by file extension.
#pragma once

#include <filesystem>
#include <optional>

namespace ballmouse::sculpt {

enum class MeshFormat { obj, off, ply, stl };

/// The format of ".obj", ".off", ".ply" or ".stl" (any case); nothing for other extensions.
std::optional<MeshFormat> mesh_format_of(const std::filesystem::path& path);

}  // namespace ballmouse::sculpt
