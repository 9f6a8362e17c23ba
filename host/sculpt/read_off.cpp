#include "host/sculpt/read_off.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "host/sculpt/byte_order.h"
#include "host/sculpt/text_scanner.h"

namespace ballmouse::sculpt {
namespace {

constexpr uint32_t kNoVertex = std::numeric_limits<uint32_t>::max();

// The header keyword: [ST][C][N]OFF; 4OFF and nOFF (higher dimensions) are not meshes we hold.
struct Header {
  bool texture = false;
  bool colour = false;
  bool normal = false;
};

std::optional<Header> parse_keyword(std::string_view keyword) {
  Header header;
  if (keyword.substr(0, 2) == "ST") {
    header.texture = true;
    keyword.remove_prefix(2);
  }
  if (!keyword.empty() && keyword.front() == 'C') {
    header.colour = true;
    keyword.remove_prefix(1);
  }
  if (!keyword.empty() && keyword.front() == 'N') {
    header.normal = true;
    keyword.remove_prefix(1);
  }
  if (keyword != "OFF") return std::nullopt;
  return header;
}

uint32_t checked_index(int64_t index, size_t vertex_count) {
  return index < 0 || static_cast<uint64_t>(index) >= vertex_count ? kNoVertex
                                                                   : static_cast<uint32_t>(index);
}

std::string read_binary_body(const Header& header, std::string_view body, MeshArrays& arrays) {
  size_t at = 0;
  auto need = [&](size_t bytes) { return body.size() - at >= bytes; };
  auto next_int = [&] {
    const auto value = read_scalar<int32_t>(body.data() + at, ByteOrder::big);
    at += 4;
    return value;
  };
  if (!need(12)) return "binary OFF ends inside its counts";
  const int32_t vertex_count = next_int();
  const int32_t face_count = next_int();
  next_int();  // edge count, unused
  if (vertex_count < 0 || face_count < 0) return "binary OFF has negative counts";
  const size_t floats_per_vertex =
      3 + (header.normal ? 3 : 0) + (header.colour ? 4 : 0) + (header.texture ? 2 : 0);
  if (body.size() - at < static_cast<uint64_t>(vertex_count) * floats_per_vertex * 4)
    return "binary OFF ends before its " + std::to_string(vertex_count) + " vertices";
  arrays.points.reserve(static_cast<size_t>(vertex_count));
  for (int32_t v = 0; v < vertex_count; ++v) {
    float xyz[3];
    for (int k = 0; k < 3; ++k)
      xyz[k] = read_scalar<float>(body.data() + at + 4 * k, ByteOrder::big);
    if (!std::isfinite(xyz[0]) || !std::isfinite(xyz[1]) || !std::isfinite(xyz[2]))
      return "vertex " + std::to_string(v) + " has a coordinate that is not a finite number";
    arrays.points.emplace_back(xyz[0], xyz[1], xyz[2]);
    at += floats_per_vertex * 4;
  }
  std::vector<uint32_t> face;
  for (int32_t f = 0; f < face_count; ++f) {
    const std::string where =
        "binary OFF ends inside face " + std::to_string(f) + " of " + std::to_string(face_count);
    if (!need(4)) return where;
    const int32_t size = next_int();
    if (size < 0 || !need(static_cast<size_t>(size) * 4 + 4)) return where;
    face.clear();
    for (int32_t k = 0; k < size; ++k)
      face.push_back(checked_index(next_int(), arrays.points.size()));
    arrays.add_face(face.data(), face.size());
    const int32_t colour_count = next_int();
    if (colour_count < 0 || !need(static_cast<size_t>(colour_count) * 4)) return where;
    at += static_cast<size_t>(colour_count) * 4;
  }
  return {};
}

}  // namespace

std::string read_off(std::string_view text, MeshArrays& arrays, std::vector<std::string>& notices) {
  arrays = MeshArrays{};
  TextScanner scanner(text);
  std::string_view line;
  auto next_content = [&](std::string_view& content) {
    while (scanner.next_line(line)) {
      content = strip_comment(line);
      if (!content.empty()) return true;
    }
    return false;
  };

  std::string_view content;
  if (!next_content(content)) return "the file is empty";
  Tokens header_tokens(content);
  const auto keyword = header_tokens.next();
  const auto header = keyword ? parse_keyword(*keyword) : std::nullopt;
  if (!header)
    return scanner.error("not an OFF file: expected OFF, COFF, NOFF or STOFF, found '" +
                         std::string(content.substr(0, 40)) + "'");
  if (header_tokens.rest().find("BINARY") != std::string_view::npos) {
    return read_binary_body(*header, text.substr(std::min(scanner.position(), text.size())),
                            arrays);
  }

  // The counts may follow the keyword on the same line.
  Tokens counts(header_tokens.rest());
  if (counts.empty()) {
    if (!next_content(content)) return "the file ends before the vertex and face counts";
    counts = Tokens(content);
  }
  const auto vertex_token = counts.next();
  const auto face_token = counts.next();
  const auto vertex_count = vertex_token ? parse_integer(*vertex_token) : std::nullopt;
  const auto face_count = face_token ? parse_integer(*face_token) : std::nullopt;
  if (!vertex_count || !face_count || *vertex_count < 0 || *face_count < 0)
    return scanner.error("expected the vertex and face counts, found '" + std::string(content) +
                         "'");

  for (int64_t v = 0; v < *vertex_count; ++v) {
    if (!next_content(content))
      return "the file ends after " + std::to_string(v) + " of " + std::to_string(*vertex_count) +
             " vertices";
    Tokens tokens(content);
    float xyz[3];
    for (float& coordinate : xyz) {
      const auto token = tokens.next();
      const auto value = token ? parse_float(*token) : std::nullopt;
      if (!value)
        return scanner.error("vertex " + std::to_string(v) + " needs three finite numbers: '" +
                             std::string(content) + "'");
      coordinate = *value;
    }
    arrays.points.emplace_back(xyz[0], xyz[1], xyz[2]);
  }
  std::vector<uint32_t> face;
  for (int64_t f = 0; f < *face_count; ++f) {
    if (!next_content(content))
      return "the file ends after " + std::to_string(f) + " of " + std::to_string(*face_count) +
             " faces";
    Tokens tokens(content);
    const auto size_token = tokens.next();
    const auto size = size_token ? parse_integer(*size_token) : std::nullopt;
    if (!size || *size < 0)
      return scanner.error("face " + std::to_string(f) + " must start with its vertex count: '" +
                           std::string(content) + "'");
    face.clear();
    for (int64_t k = 0; k < *size; ++k) {
      const auto token = tokens.next();
      const auto index = token ? parse_integer(*token) : std::nullopt;
      if (!index)
        return scanner.error("face " + std::to_string(f) + " needs " + std::to_string(*size) +
                             " vertex indices: '" + std::string(content) + "'");
      face.push_back(checked_index(*index, arrays.points.size()));
    }
    arrays.add_face(face.data(), face.size());
  }
  if (next_content(content))
    notices.push_back("ignored text after the last face (" +
                      scanner.error("'" + std::string(content.substr(0, 40)) + "'") + ")");
  return {};
}

}  // namespace ballmouse::sculpt
