#include "host/sculpt/read_ply.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "host/sculpt/byte_order.h"
#include "host/sculpt/text_scanner.h"

namespace ballmouse::sculpt {
namespace {

constexpr uint32_t kNoVertex = std::numeric_limits<uint32_t>::max();

enum class Type { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

struct TypeName {
  std::string_view name;
  Type type;
};

constexpr std::array<TypeName, 16> kTypeNames = {{
    {"char", Type::int8},
    {"int8", Type::int8},
    {"uchar", Type::uint8},
    {"uint8", Type::uint8},
    {"short", Type::int16},
    {"int16", Type::int16},
    {"ushort", Type::uint16},
    {"uint16", Type::uint16},
    {"int", Type::int32},
    {"int32", Type::int32},
    {"uint", Type::uint32},
    {"uint32", Type::uint32},
    {"float", Type::float32},
    {"float32", Type::float32},
    {"double", Type::float64},
    {"float64", Type::float64},
}};

std::optional<Type> type_named(std::string_view name) {
  for (const auto& entry : kTypeNames)
    if (entry.name == name) return entry.type;
  return std::nullopt;
}

size_t size_of(Type type) {
  switch (type) {
    case Type::int8:
    case Type::uint8:
      return 1;
    case Type::int16:
    case Type::uint16:
      return 2;
    case Type::int32:
    case Type::uint32:
    case Type::float32:
      return 4;
    case Type::float64:
      return 8;
  }
  return 8;
}

bool is_integer(Type type) {
  return type != Type::float32 && type != Type::float64;
}

double read_value(const char* at, Type type, ByteOrder order) {
  switch (type) {
    case Type::int8:
      return read_scalar<int8_t>(at, order);
    case Type::uint8:
      return read_scalar<uint8_t>(at, order);
    case Type::int16:
      return read_scalar<int16_t>(at, order);
    case Type::uint16:
      return read_scalar<uint16_t>(at, order);
    case Type::int32:
      return read_scalar<int32_t>(at, order);
    case Type::uint32:
      return read_scalar<uint32_t>(at, order);
    case Type::float32:
      return read_scalar<float>(at, order);
    case Type::float64:
      return read_scalar<double>(at, order);
  }
  return 0.0;
}

struct Property {
  std::string name;
  Type type = Type::float32;  // the item type of a list
  bool is_list = false;
  Type count_type = Type::uint8;
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
};

enum class Format { ascii, binary_little_endian, binary_big_endian };

struct Header {
  Format format = Format::ascii;
  std::vector<Element> elements;
  size_t body_offset = 0;
};

std::string parse_header(std::string_view text, Header& header) {
  TextScanner scanner(text);
  std::string_view line;
  if (!scanner.next_line(line) || line != "ply")
    return "not a PLY file: the first line is not 'ply'";
  bool have_format = false;
  while (scanner.next_line(line)) {
    Tokens tokens(line);
    const auto keyword = tokens.next();
    if (!keyword || *keyword == "comment" || *keyword == "obj_info") continue;
    if (*keyword == "end_header") {
      if (!have_format) return scanner.error("the header has no 'format' line");
      header.body_offset = scanner.position();
      return {};
    }
    if (*keyword == "format") {
      const auto format = tokens.next();
      const auto version = tokens.next();
      if (!format || !version || *version != "1.0")
        return scanner.error(
            "expected 'format <ascii|binary_little_endian|binary_big_endian> 1.0'");
      if (*format == "ascii")
        header.format = Format::ascii;
      else if (*format == "binary_little_endian")
        header.format = Format::binary_little_endian;
      else if (*format == "binary_big_endian")
        header.format = Format::binary_big_endian;
      else
        return scanner.error("unknown PLY format '" + std::string(*format) + "'");
      have_format = true;
    } else if (*keyword == "element") {
      const auto name = tokens.next();
      const auto count_token = tokens.next();
      const auto count = count_token ? parse_integer(*count_token) : std::nullopt;
      if (!name || !count || *count < 0) return scanner.error("expected 'element <name> <count>'");
      header.elements.push_back({std::string(*name), static_cast<uint64_t>(*count), {}});
    } else if (*keyword == "property") {
      if (header.elements.empty()) return scanner.error("a property before any element");
      Property property;
      auto first = tokens.next();
      if (first && *first == "list") {
        property.is_list = true;
        const auto count_type = tokens.next();
        const auto count = count_type ? type_named(*count_type) : std::nullopt;
        if (!count || !is_integer(*count))
          return scanner.error("a list needs an integer count type: '" + std::string(line) + "'");
        property.count_type = *count;
        first = tokens.next();
      }
      const auto type = first ? type_named(*first) : std::nullopt;
      const auto name = tokens.next();
      if (!type || !name)
        return scanner.error("unknown property type: '" + std::string(line) + "'");
      property.type = *type;
      property.name = std::string(*name);
      header.elements.back().properties.push_back(std::move(property));
    } else {
      return scanner.error("unexpected header line '" + std::string(line) + "'");
    }
  }
  return "the header has no 'end_header' line";
}

// Where the reader finds the values it keeps.
struct Layout {
  const Element* vertex = nullptr;
  int x = -1, y = -1, z = -1;
  const Element* face = nullptr;
  int indices = -1;
};

std::string find_layout(const Header& header, Layout& layout) {
  for (const Element& element : header.elements) {
    if (element.name == "vertex") {
      layout.vertex = &element;
      for (int p = 0; p < static_cast<int>(element.properties.size()); ++p) {
        const Property& property = element.properties[p];
        int* slot = property.name == "x"   ? &layout.x
                    : property.name == "y" ? &layout.y
                    : property.name == "z" ? &layout.z
                                           : nullptr;
        if (slot != nullptr && !property.is_list) *slot = p;
      }
      if (layout.x < 0 || layout.y < 0 || layout.z < 0)
        return "the vertex element has no x, y and z properties";
    } else if (element.name == "face") {
      layout.face = &element;
      for (int p = 0; p < static_cast<int>(element.properties.size()); ++p) {
        const Property& property = element.properties[p];
        if (property.is_list && is_integer(property.type) &&
            (property.name == "vertex_indices" || property.name == "vertex_index"))
          layout.indices = p;
      }
      if (layout.indices < 0) return "the face element has no vertex_indices list";
    }
  }
  if (layout.vertex == nullptr) return "the file has no vertex element";
  return {};
}

uint32_t checked_index(double index, size_t vertex_count) {
  return index < 0.0 || index >= static_cast<double>(vertex_count) ? kNoVertex
                                                                   : static_cast<uint32_t>(index);
}

// Collects one element instance's values into arrays, whichever encoding they came from.
class Sink {
 public:
  Sink(const Layout& layout, MeshArrays& arrays) : layout_(layout), arrays_(arrays) {}

  void reserve(const Element& element) {
    if (&element == layout_.vertex) arrays_.points.reserve(element.count);
    if (&element == layout_.face) {
      arrays_.face_offsets.reserve(element.count + 1);
      arrays_.face_vertices.reserve(3 * element.count);
    }
  }
  void begin(const Element& element) {
    element_ = &element;
    face_.clear();
  }
  void scalar(int property, double value) {
    if (element_ == layout_.vertex) {
      if (property == layout_.x) xyz_[0] = value;
      if (property == layout_.y) xyz_[1] = value;
      if (property == layout_.z) xyz_[2] = value;
    }
  }
  void list_item(int property, double value) {
    if (element_ == layout_.face && property == layout_.indices)
      face_.push_back(checked_index(value, arrays_.points.size()));
  }
  // An error for a vertex whose coordinates are not finite floats.
  std::string end(uint64_t instance) {
    if (element_ == layout_.vertex) {
      for (const double value : xyz_)
        if (!std::isfinite(value) || std::fabs(value) > std::numeric_limits<float>::max())
          return "vertex " + std::to_string(instance) +
                 " has a coordinate that is not a finite number";
      arrays_.points.emplace_back(static_cast<float>(xyz_[0]), static_cast<float>(xyz_[1]),
                                  static_cast<float>(xyz_[2]));
    } else if (element_ == layout_.face) {
      arrays_.add_face(face_.data(), face_.size());
    }
    return {};
  }

 private:
  const Layout& layout_;
  MeshArrays& arrays_;
  const Element* element_ = nullptr;
  std::array<double, 3> xyz_{};
  std::vector<uint32_t> face_;
};

std::string ends_inside(const Element& element, uint64_t instance) {
  return "the file ends inside " + element.name + " " + std::to_string(instance) + " of " +
         std::to_string(element.count);
}

// The usual layouts, read without going property by property: a vertex element of scalars
// only, and a face element that is just its index list. The checks are those of the general
// path. Returns false when the element does not have such a layout.
bool read_vertices_directly(const Element& element, const Layout& layout, std::string_view body,
                            ByteOrder order, size_t& at, MeshArrays& arrays, std::string& error) {
  size_t stride = 0;
  std::array<size_t, 3> offsets{};
  std::array<Type, 3> types{};
  const int xyz[3] = {layout.x, layout.y, layout.z};
  for (int p = 0; p < static_cast<int>(element.properties.size()); ++p) {
    const Property& property = element.properties[p];
    if (property.is_list) return false;
    for (int k = 0; k < 3; ++k)
      if (p == xyz[k]) {
        offsets[k] = stride;
        types[k] = property.type;
      }
    stride += size_of(property.type);
  }
  // The room check before this call keeps every read inside the body.
  arrays.points.resize(element.count);
  for (uint64_t v = 0; v < element.count; ++v, at += stride) {
    float xyz_value[3];
    for (int k = 0; k < 3; ++k) {
      const double value = types[k] == Type::float32
                               ? read_scalar<float>(body.data() + at + offsets[k], order)
                               : read_value(body.data() + at + offsets[k], types[k], order);
      if (!std::isfinite(value) || std::fabs(value) > std::numeric_limits<float>::max()) {
        error = "vertex " + std::to_string(v) + " has a coordinate that is not a finite number";
        return true;
      }
      xyz_value[k] = static_cast<float>(value);
    }
    arrays.points[v] = Point(xyz_value[0], xyz_value[1], xyz_value[2]);
  }
  return true;
}

bool read_faces_directly(const Element& element, const Layout& layout, std::string_view body,
                         ByteOrder order, size_t& at, MeshArrays& arrays, std::string& error) {
  if (element.properties.size() != 1 || layout.indices != 0) return false;
  const Property& list = element.properties[0];
  const size_t count_size = size_of(list.count_type);
  const size_t item_size = size_of(list.type);
  const size_t vertex_count = arrays.points.size();
  arrays.face_offsets.reserve(element.count + 1);
  arrays.face_vertices.reserve(3 * element.count);
  for (uint64_t f = 0; f < element.count; ++f) {
    if (body.size() - at < count_size) {
      error = ends_inside(element, f);
      return true;
    }
    const double count = read_value(body.data() + at, list.count_type, order);
    at += count_size;
    if (count < 0.0 || count > static_cast<double>((body.size() - at) / item_size)) {
      error = ends_inside(element, f);
      return true;
    }
    for (size_t k = 0; k < static_cast<size_t>(count); ++k, at += item_size) {
      const double index = list.type == Type::int32
                               ? read_scalar<int32_t>(body.data() + at, order)
                               : read_value(body.data() + at, list.type, order);
      arrays.face_vertices.push_back(checked_index(index, vertex_count));
    }
    arrays.face_offsets.push_back(static_cast<uint32_t>(arrays.face_vertices.size()));
  }
  return true;
}

std::string read_binary_body(const Header& header, const Layout& layout, std::string_view body,
                             Sink& sink, MeshArrays& arrays) {
  const ByteOrder order =
      header.format == Format::binary_little_endian ? ByteOrder::little : ByteOrder::big;
  size_t at = 0;
  for (const Element& element : header.elements) {
    // The smallest size of one instance: a count beyond what the remaining bytes can hold is
    // refused before anything is reserved for it.
    size_t least_size = 0;
    for (const Property& property : element.properties)
      least_size += property.is_list ? size_of(property.count_type) : size_of(property.type);
    const size_t room = (body.size() - at) / std::max<size_t>(1, least_size);
    if (element.count > room) return ends_inside(element, room);
    std::string error;
    if (&element == layout.vertex &&
        read_vertices_directly(element, layout, body, order, at, arrays, error)) {
      if (!error.empty()) return error;
      continue;
    }
    if (&element == layout.face &&
        read_faces_directly(element, layout, body, order, at, arrays, error)) {
      if (!error.empty()) return error;
      continue;
    }
    sink.reserve(element);
    for (uint64_t instance = 0; instance < element.count; ++instance) {
      sink.begin(element);
      for (int p = 0; p < static_cast<int>(element.properties.size()); ++p) {
        const Property& property = element.properties[p];
        if (!property.is_list) {
          if (body.size() - at < size_of(property.type)) return ends_inside(element, instance);
          sink.scalar(p, read_value(body.data() + at, property.type, order));
          at += size_of(property.type);
          continue;
        }
        if (body.size() - at < size_of(property.count_type)) return ends_inside(element, instance);
        const double count = read_value(body.data() + at, property.count_type, order);
        at += size_of(property.count_type);
        const size_t item = size_of(property.type);
        if (count < 0.0 || count > static_cast<double>((body.size() - at) / item))
          return ends_inside(element, instance);
        for (size_t k = 0; k < static_cast<size_t>(count); ++k, at += item)
          sink.list_item(p, read_value(body.data() + at, property.type, order));
      }
      if (std::string bad = sink.end(instance); !bad.empty()) return bad;
    }
  }
  return {};
}

std::string read_ascii_body(const Header& header, std::string_view text, Sink& sink) {
  TextScanner scanner(text.substr(header.body_offset));
  std::string_view line;
  for (const Element& element : header.elements) {
    for (uint64_t instance = 0; instance < element.count; ++instance) {
      if (!scanner.next_line(line)) return ends_inside(element, instance);
      Tokens tokens(line);
      sink.begin(element);
      auto value = [&](Type type) -> std::optional<double> {
        const auto token = tokens.next();
        if (!token) return std::nullopt;
        if (is_integer(type)) {
          const auto integer = parse_integer(*token);
          return integer ? std::optional<double>(static_cast<double>(*integer)) : std::nullopt;
        }
        if (type == Type::float32) {
          const auto single = parse_float(*token);
          return single ? std::optional<double>(*single) : std::nullopt;
        }
        return parse_double(*token);
      };
      const std::string bad = element.name + " " + std::to_string(instance) + " (line " +
                              std::to_string(scanner.line_number()) + " after the header)";
      for (int p = 0; p < static_cast<int>(element.properties.size()); ++p) {
        const Property& property = element.properties[p];
        if (!property.is_list) {
          const auto v = value(property.type);
          if (!v) return bad + ": expected a number for '" + property.name + "'";
          sink.scalar(p, *v);
          continue;
        }
        const auto count = value(property.count_type);
        if (!count || *count < 0.0) return bad + ": expected the length of '" + property.name + "'";
        for (int64_t k = 0; k < static_cast<int64_t>(*count); ++k) {
          const auto v = value(property.type);
          if (!v) return bad + ": '" + property.name + "' has fewer items than its length";
          sink.list_item(p, *v);
        }
      }
      if (std::string error = sink.end(instance); !error.empty()) return error;
    }
  }
  return {};
}

}  // namespace

std::string read_ply(std::string_view text, MeshArrays& arrays, std::vector<std::string>& notices) {
  arrays = MeshArrays{};
  Header header;
  if (std::string error = parse_header(text, header); !error.empty()) return error;
  Layout layout;
  if (std::string error = find_layout(header, layout); !error.empty()) return error;
  for (const Element& element : header.elements)
    if (&element != layout.vertex && &element != layout.face)
      notices.push_back("skipped the PLY element '" + element.name + "' (" +
                        std::to_string(element.count) + " entries)");
  Sink sink(layout, arrays);
  if (header.format == Format::ascii) return read_ascii_body(header, text, sink);
  return read_binary_body(header, layout, text.substr(header.body_offset), sink, arrays);
}

}  // namespace ballmouse::sculpt
