#include "host/sculpt/save_mesh.h"

#include <algorithm>

#include "host/common/atomic_file.h"
#include "host/sculpt/encode_mesh.h"
#include "host/sculpt/mesh_format.h"

namespace ballmouse::sculpt {
namespace {

void note_what_stl_drops(const MeshArrays& arrays, std::vector<std::string>& notices) {
  std::vector<bool> used(arrays.points.size(), false);
  size_t polygons = 0;
  for (size_t face = 0; face < arrays.face_count(); ++face) {
    polygons += arrays.face_size(face) > 3 ? 1 : 0;
    for (size_t k = 0; k < arrays.face_size(face); ++k)
      used[arrays.face_begin(face)[k]] = true;
  }
  const auto isolated = static_cast<size_t>(std::count(used.begin(), used.end(), false));
  if (isolated > 0)
    notices.push_back("STL stores triangles only: " + std::to_string(isolated) +
                      " vertices without faces are not saved");
  if (polygons > 0)
    notices.push_back("STL stores triangles only: " + std::to_string(polygons) +
                      " polygons are saved as triangle fans");
}

}  // namespace

std::string save_mesh(const MeshArrays& arrays, const std::filesystem::path& path,
                      const SaveOptions& options, std::vector<std::string>& notices) {
  const auto format = mesh_format_of(path);
  if (!format)
    return "cannot save '" + path.string() + "': unknown format '" + path.extension().string() +
           "' (use .obj, .off, .ply or .stl)";
  if (*format == MeshFormat::stl) note_what_stl_drops(arrays, notices);
  return write_file_atomically(path, encode_mesh(arrays, *format, options.binary));
}

}  // namespace ballmouse::sculpt
