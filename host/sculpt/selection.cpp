#include "host/sculpt/selection.h"

namespace ballmouse::sculpt {

std::string_view element_name(Element element) {
  switch (element) {
    case Element::vertex:
      return "vertex";
    case Element::edge:
      return "edge";
    case Element::face:
      return "face";
  }
  return "vertex";
}

std::optional<Element> element_from_name(std::string_view name) {
  for (const Element element : {Element::vertex, Element::edge, Element::face})
    if (element_name(element) == name) return element;
  return std::nullopt;
}

std::vector<uint8_t>& Selection::of(Element element) {
  return element == Element::vertex ? vertices : element == Element::edge ? edges : faces;
}

const std::vector<uint8_t>& Selection::of(Element element) const {
  return element == Element::vertex ? vertices : element == Element::edge ? edges : faces;
}

void Selection::reset(size_t vertex_count, size_t edge_count, size_t face_count) {
  vertices.assign(vertex_count, 0);
  edges.assign(edge_count, 0);
  faces.assign(face_count, 0);
}

std::vector<uint32_t> selected_indices(const std::vector<uint8_t>& flags) {
  std::vector<uint32_t> indices;
  for (uint32_t i = 0; i < flags.size(); ++i)
    if (flags[i] != 0) indices.push_back(i);
  return indices;
}

}  // namespace ballmouse::sculpt
