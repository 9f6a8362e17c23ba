#include "host/sculpt/read_stl.h"

#include <cmath>
#include <cstdint>

#include "host/sculpt/byte_order.h"
#include "host/sculpt/text_scanner.h"
#include "host/sculpt/vertex_welder.h"

namespace ballmouse::sculpt {
namespace {

constexpr size_t kBinaryHeaderBytes = 84;    // 80-byte header, uint32 triangle count
constexpr size_t kBinaryTriangleBytes = 50;  // normal, three corners (12 floats), uint16

bool finite(const Point& p) {
  return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]);
}

// Triangles ahead whose hash slots are fetched while this one is welded.
constexpr uint32_t kLookahead = 8;

Point corner(const char* triangle, int k) {
  const char* at = triangle + 12 + 12 * k;
  return Point(read_scalar<float>(at, ByteOrder::little),
               read_scalar<float>(at + 4, ByteOrder::little),
               read_scalar<float>(at + 8, ByteOrder::little));
}

std::string read_binary(std::string_view text, MeshArrays& arrays) {
  const uint32_t count = read_scalar<uint32_t>(text.data() + 80, ByteOrder::little);
  arrays.face_offsets.reserve(static_cast<size_t>(count) + 1);
  arrays.face_vertices.reserve(3 * static_cast<size_t>(count));
  // A closed triangle mesh has about half as many vertices as triangles.
  VertexWelder welder(arrays.points, count / 2 + 3);
  const char* triangle = text.data() + kBinaryHeaderBytes;
  for (uint32_t t = 0; t < count; ++t, triangle += kBinaryTriangleBytes) {
    if (t + kLookahead < count)
      for (int k = 0; k < 3; ++k)
        welder.prefetch(corner(triangle + kLookahead * kBinaryTriangleBytes, k));
    uint32_t corners[3];
    for (int k = 0; k < 3; ++k) {
      const Point p = corner(triangle, k);
      if (!finite(p))
        return "triangle " + std::to_string(t) + " has a corner that is not a finite number";
      corners[k] = welder.vertex_at(p);
    }
    arrays.add_face(corners, 3);
  }
  return {};
}

std::string read_ascii(std::string_view text, MeshArrays& arrays,
                       std::vector<std::string>& notices) {
  TextScanner scanner(text);
  std::string_view line;
  VertexWelder welder(arrays.points, text.size() / 400 + 3);
  // Welded only once the loop proves a triangle: a skipped loop leaves no vertex behind, which
  // STL could not write back.
  std::vector<Point> loop;
  bool in_loop = false;
  size_t skipped_loops = 0;
  while (scanner.next_line(line)) {
    Tokens tokens(line);
    const auto keyword = tokens.next();
    if (!keyword) continue;
    if (*keyword == "outer") {
      if (in_loop) return scanner.error("'outer loop' inside another loop");
      in_loop = true;
      loop.clear();
    } else if (*keyword == "vertex") {
      if (!in_loop) return scanner.error("'vertex' outside 'outer loop' ... 'endloop'");
      float xyz[3];
      for (float& coordinate : xyz) {
        const auto token = tokens.next();
        const auto value = token ? parse_float(*token) : std::nullopt;
        if (!value)
          return scanner.error("a vertex needs three finite numbers: '" + std::string(line) + "'");
        coordinate = *value;
      }
      loop.emplace_back(xyz[0], xyz[1], xyz[2]);
    } else if (*keyword == "endloop") {
      if (!in_loop) return scanner.error("'endloop' without 'outer loop'");
      in_loop = false;
      if (loop.size() == 3) {
        const uint32_t corners[3] = {welder.vertex_at(loop[0]), welder.vertex_at(loop[1]),
                                     welder.vertex_at(loop[2])};
        arrays.add_face(corners, 3);
      } else {
        ++skipped_loops;
      }
    } else if (*keyword != "solid" && *keyword != "facet" && *keyword != "endfacet" &&
               *keyword != "endsolid") {
      return scanner.error("unexpected '" + std::string(*keyword) + "' in an ASCII STL file");
    }
  }
  if (in_loop) return "the file ends inside a facet";
  if (skipped_loops > 0)
    notices.push_back("skipped " + std::to_string(skipped_loops) +
                      " STL facets that do not have exactly three vertices");
  return {};
}

bool starts_with_solid(std::string_view text) {
  size_t at = 0;
  while (at < text.size() &&
         (text[at] == ' ' || text[at] == '\t' || text[at] == '\r' || text[at] == '\n'))
    ++at;
  return text.substr(at, 5) == "solid";
}

}  // namespace

std::string read_stl(std::string_view text, MeshArrays& arrays, std::vector<std::string>& notices) {
  arrays = MeshArrays{};
  if (text.size() >= kBinaryHeaderBytes) {
    const uint64_t count = read_scalar<uint32_t>(text.data() + 80, ByteOrder::little);
    if (text.size() == kBinaryHeaderBytes + count * kBinaryTriangleBytes)
      return read_binary(text, arrays);
    if (!starts_with_solid(text))
      return "binary STL header announces " + std::to_string(count) + " triangles (" +
             std::to_string(kBinaryHeaderBytes + count * kBinaryTriangleBytes) +
             " bytes) but the file has " + std::to_string(text.size()) + " bytes";
  } else if (!starts_with_solid(text)) {
    return "not an STL file: too short for binary STL and does not begin with 'solid'";
  }
  return read_ascii(text, arrays, notices);
}

}  // namespace ballmouse::sculpt
