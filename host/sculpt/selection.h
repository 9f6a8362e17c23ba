// What is selected: one flag per vertex, edge and face (edges numbered as in the halfedge mesh).
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace ballmouse::sculpt {

enum class Element { vertex, edge, face };

/// "vertex", "edge", "face" (the session log's spelling).
std::string_view element_name(Element element);
std::optional<Element> element_from_name(std::string_view name);

struct Selection {
  std::vector<uint8_t> vertices;  // 1 = selected
  std::vector<uint8_t> edges;
  std::vector<uint8_t> faces;

  std::vector<uint8_t>& of(Element element);
  const std::vector<uint8_t>& of(Element element) const;
  // Sizes every flag vector to the mesh and clears it.
  void reset(size_t vertex_count, size_t edge_count, size_t face_count);
};

/// The selected indices of one kind, ascending.
std::vector<uint32_t> selected_indices(const std::vector<uint8_t>& flags);

}  // namespace ballmouse::sculpt
