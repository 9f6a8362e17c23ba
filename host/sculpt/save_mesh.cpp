#include "host/sculpt/save_mesh.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "host/sculpt/encode_mesh.h"
#include "host/sculpt/mesh_format.h"

namespace ballmouse::sculpt {
namespace {

std::string system_error(const std::string& what, const std::filesystem::path& path) {
  return "cannot " + what + " '" + path.string() + "': " + std::strerror(errno);
}

// Writes bytes to a new file and flushes it to disk; empty on success.
std::string write_new_file(const std::filesystem::path& path, const std::string& bytes) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) return system_error("create", path);
  size_t written = 0;
  std::string error;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      error = system_error("write", path);
      break;
    }
    written += static_cast<size_t>(n);
  }
  if (error.empty() && ::fsync(fd) != 0) error = system_error("flush", path);
  if (::close(fd) != 0 && error.empty()) error = system_error("close", path);
  return error;
}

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
  const std::string bytes = encode_mesh(arrays, *format, options.binary);

  std::filesystem::path temporary = path;
  temporary.replace_filename("." + path.filename().string() + ".saving-" +
                             std::to_string(::getpid()));
  if (std::string error = write_new_file(temporary, bytes); !error.empty()) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    return error;
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    std::string error = system_error("replace", path);
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    return error;
  }
  return {};
}

}  // namespace ballmouse::sculpt
