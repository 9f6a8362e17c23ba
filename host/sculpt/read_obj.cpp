#include "host/sculpt/read_obj.h"

#include <cstdint>
#include <limits>

#include "host/sculpt/text_scanner.h"

namespace ballmouse::sculpt {
namespace {

constexpr uint32_t kNoVertex = std::numeric_limits<uint32_t>::max();

// "7", "7/2", "7/2/5" or "7//5": the vertex index is the part before the first slash.
std::optional<int64_t> vertex_reference(std::string_view token) {
  return parse_integer(token.substr(0, token.find('/')));
}

}  // namespace

std::string read_obj(std::string_view text, MeshArrays& arrays, std::vector<std::string>& notices) {
  arrays = MeshArrays{};
  TextScanner scanner(text);
  std::string_view line;
  std::vector<uint32_t> face;
  size_t unknown_lines = 0;
  std::string first_unknown;
  while (scanner.next_line(line)) {
    Tokens tokens(strip_comment(line));
    const auto keyword = tokens.next();
    if (!keyword) continue;
    if (*keyword == "v") {
      float xyz[3];
      for (float& coordinate : xyz) {
        const auto token = tokens.next();
        const auto value = token ? parse_float(*token) : std::nullopt;
        if (!value)
          return scanner.error("a vertex needs three finite numbers: '" + std::string(line) + "'");
        coordinate = *value;
      }
      arrays.points.emplace_back(xyz[0], xyz[1], xyz[2]);
    } else if (*keyword == "f") {
      face.clear();
      while (const auto token = tokens.next()) {
        const auto reference = vertex_reference(*token);
        if (!reference || *reference == 0)
          return scanner.error("bad vertex reference '" + std::string(*token) +
                               "' (OBJ counts vertices from 1, or from -1 backwards)");
        const int64_t count = static_cast<int64_t>(arrays.points.size());
        const int64_t index = *reference > 0 ? *reference - 1 : count + *reference;
        face.push_back(index < 0 || index >= kNoVertex ? kNoVertex : static_cast<uint32_t>(index));
      }
      arrays.add_face(face.data(), face.size());
    } else if (*keyword != "vt" && *keyword != "vn" && *keyword != "vp" && *keyword != "g" &&
               *keyword != "o" && *keyword != "s" && *keyword != "usemtl" && *keyword != "mtllib") {
      if (unknown_lines++ == 0)
        first_unknown =
            "line " + std::to_string(scanner.line_number()) + " '" + std::string(*keyword) + "'";
    }
  }
  if (unknown_lines > 0)
    notices.push_back("ignored " + std::to_string(unknown_lines) +
                      " OBJ lines that are neither vertices nor faces (first: " + first_unknown +
                      ")");
  return {};
}

}  // namespace ballmouse::sculpt
