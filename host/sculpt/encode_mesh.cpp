#include "host/sculpt/encode_mesh.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <initializer_list>

#include "host/sculpt/byte_order.h"

namespace ballmouse::sculpt {
namespace {

void append_number(std::string& out, float value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

void append_number(std::string& out, size_t value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

// "x y z"
void append_point(std::string& out, const Point& p) {
  append_number(out, p[0]);
  out += ' ';
  append_number(out, p[1]);
  out += ' ';
  append_number(out, p[2]);
}

// One "x y z" line per point.
void append_text_points(std::string& out, const MeshArrays& arrays) {
  for (const Point& p : arrays.points) {
    append_point(out, p);
    out += '\n';
  }
}

// One "n i0 i1 ..." line per face (0-based indices), as OFF and PLY both write them.
void append_text_faces(std::string& out, const MeshArrays& arrays) {
  for (size_t face = 0; face < arrays.face_count(); ++face) {
    append_number(out, arrays.face_size(face));
    for (size_t k = 0; k < arrays.face_size(face); ++k) {
      out += ' ';
      append_number(out, static_cast<size_t>(arrays.face_begin(face)[k]));
    }
    out += '\n';
  }
}

void append_binary_points(std::string& out, const MeshArrays& arrays, ByteOrder order) {
  for (const Point& p : arrays.points)
    for (int k = 0; k < 3; ++k)
      append_scalar(out, p[k], order);
}

std::string encode_obj(const MeshArrays& arrays) {
  std::string out = "# ballmouse-sculpt\n";
  for (const Point& p : arrays.points) {
    out += "v ";
    append_point(out, p);
    out += '\n';
  }
  for (size_t face = 0; face < arrays.face_count(); ++face) {
    out += 'f';
    for (size_t k = 0; k < arrays.face_size(face); ++k) {
      out += ' ';
      append_number(out, static_cast<size_t>(arrays.face_begin(face)[k]) + 1);
    }
    out += '\n';
  }
  return out;
}

std::string encode_off(const MeshArrays& arrays, bool binary) {
  std::string out = binary ? "OFF BINARY\n" : "OFF\n";
  if (binary) {
    append_scalar(out, static_cast<int32_t>(arrays.points.size()), ByteOrder::big);
    append_scalar(out, static_cast<int32_t>(arrays.face_count()), ByteOrder::big);
    append_scalar(out, int32_t{0}, ByteOrder::big);
    append_binary_points(out, arrays, ByteOrder::big);
    for (size_t face = 0; face < arrays.face_count(); ++face) {
      append_scalar(out, static_cast<int32_t>(arrays.face_size(face)), ByteOrder::big);
      for (size_t k = 0; k < arrays.face_size(face); ++k)
        append_scalar(out, static_cast<int32_t>(arrays.face_begin(face)[k]), ByteOrder::big);
      append_scalar(out, int32_t{0}, ByteOrder::big);  // no face colour
    }
    return out;
  }
  append_number(out, arrays.points.size());
  out += ' ';
  append_number(out, arrays.face_count());
  out += " 0\n";
  append_text_points(out, arrays);
  append_text_faces(out, arrays);
  return out;
}

std::string encode_ply(const MeshArrays& arrays, bool binary) {
  size_t largest_face = 0;
  for (size_t face = 0; face < arrays.face_count(); ++face)
    largest_face = std::max(largest_face, arrays.face_size(face));
  const bool short_counts = largest_face <= 255;
  std::string out = "ply\nformat ";
  out += binary ? "binary_little_endian" : "ascii";
  out += " 1.0\ncomment ballmouse-sculpt\nelement vertex ";
  append_number(out, arrays.points.size());
  out += "\nproperty float x\nproperty float y\nproperty float z\nelement face ";
  append_number(out, arrays.face_count());
  out += short_counts ? "\nproperty list uchar int vertex_indices\nend_header\n"
                      : "\nproperty list uint int vertex_indices\nend_header\n";
  if (binary) {
    out.reserve(out.size() + 12 * arrays.points.size() + arrays.face_count() +
                4 * arrays.face_vertices.size());
    append_binary_points(out, arrays, ByteOrder::little);
    for (size_t face = 0; face < arrays.face_count(); ++face) {
      const size_t size = arrays.face_size(face);
      if (short_counts)
        append_scalar(out, static_cast<uint8_t>(size), ByteOrder::little);
      else
        append_scalar(out, static_cast<uint32_t>(size), ByteOrder::little);
      for (size_t k = 0; k < size; ++k)
        append_scalar(out, static_cast<int32_t>(arrays.face_begin(face)[k]), ByteOrder::little);
    }
    return out;
  }
  append_text_points(out, arrays);
  append_text_faces(out, arrays);
  return out;
}

std::string encode_stl(const MeshArrays& arrays, bool binary) {
  size_t triangle_count = 0;
  for (size_t face = 0; face < arrays.face_count(); ++face)
    triangle_count += arrays.face_size(face) >= 3 ? arrays.face_size(face) - 2 : 0;
  std::string out;
  if (binary) {
    // The header must not begin with "solid", or readers take the file for ASCII STL.
    out = "binary STL written by ballmouse-sculpt";
    out.resize(80, ' ');
    append_scalar(out, static_cast<uint32_t>(triangle_count), ByteOrder::little);
    out.reserve(out.size() + 50 * triangle_count);
  } else {
    out = "solid ballmouse-sculpt\n";
  }
  for (size_t face = 0; face < arrays.face_count(); ++face) {
    const uint32_t* vertices = arrays.face_begin(face);
    for (size_t k = 1; k + 1 < arrays.face_size(face); ++k) {
      const Point& a = arrays.points[vertices[0]];
      const Point& b = arrays.points[vertices[k]];
      const Point& c = arrays.points[vertices[k + 1]];
      Point normal = (b - a) % (c - a);
      const float length = normal.norm();
      normal = length > 0.0f ? normal / length : Point(0.0f, 0.0f, 0.0f);
      if (binary) {
        for (const Point* p : std::initializer_list<const Point*>{&normal, &a, &b, &c})
          for (int i = 0; i < 3; ++i)
            append_scalar(out, (*p)[i], ByteOrder::little);
        append_scalar(out, uint16_t{0}, ByteOrder::little);
        continue;
      }
      out += "facet normal ";
      append_point(out, normal);
      out += "\n outer loop\n";
      for (const Point* p : std::initializer_list<const Point*>{&a, &b, &c}) {
        out += "  vertex ";
        append_point(out, *p);
        out += '\n';
      }
      out += " endloop\nendfacet\n";
    }
  }
  if (!binary) out += "endsolid ballmouse-sculpt\n";
  return out;
}

}  // namespace

std::string encode_mesh(const MeshArrays& arrays, MeshFormat format, bool binary) {
  switch (format) {
    case MeshFormat::obj:
      return encode_obj(arrays);
    case MeshFormat::off:
      return encode_off(arrays, binary);
    case MeshFormat::ply:
      return encode_ply(arrays, binary);
    case MeshFormat::stl:
      return encode_stl(arrays, binary);
  }
  return {};
}

}  // namespace ballmouse::sculpt
