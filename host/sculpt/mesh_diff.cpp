#include "host/sculpt/mesh_diff.h"

#include <algorithm>

namespace ballmouse::sculpt {

void FaceRows::add(uint32_t index, const uint32_t* face, size_t count) {
  indices.push_back(index);
  vertices.insert(vertices.end(), face, face + count);
  offsets.push_back(static_cast<uint32_t>(vertices.size()));
}

bool MeshDiff::empty() const {
  return removed_vertices.empty() && inserted_vertices.empty() && removed_faces.size() == 0 &&
         inserted_faces.size() == 0;
}

MeshDiff MeshDiff::inverse() const {
  MeshDiff inverse;
  inverse.removed_vertices = inserted_vertices;
  inverse.removed_positions = inserted_positions;
  inverse.inserted_vertices = removed_vertices;
  inverse.inserted_positions = removed_positions;
  inverse.removed_faces = inserted_faces;
  inverse.inserted_faces = removed_faces;
  return inverse;
}

size_t MeshDiff::bytes() const {
  auto rows = [](const FaceRows& r) {
    return 4 * (r.indices.size() + r.offsets.size() + r.vertices.size());
  };
  return 16 * (removed_vertices.size() + inserted_vertices.size()) + rows(removed_faces) +
         rows(inserted_faces);
}

std::vector<uint32_t> surviving_rows(size_t before_count, const std::vector<uint32_t>& removed,
                                     const std::vector<uint32_t>& inserted) {
  std::vector<uint32_t> map(before_count, kRemoved);
  size_t next_removed = 0;
  size_t next_inserted = 0;
  uint32_t after = 0;
  for (uint32_t before = 0; before < before_count; ++before) {
    if (next_removed < removed.size() && removed[next_removed] == before) {
      ++next_removed;
      continue;
    }
    while (next_inserted < inserted.size() && inserted[next_inserted] == after) {
      ++next_inserted;
      ++after;
    }
    map[before] = after++;
  }
  return map;
}

std::string apply_mesh_diff(const MeshArrays& before, const MeshDiff& diff, MeshArrays& after) {
  const size_t before_vertices = before.points.size();
  const size_t before_faces = before.face_count();
  if (!std::all_of(diff.removed_vertices.begin(), diff.removed_vertices.end(),
                   [&](uint32_t v) { return v < before_vertices; }) ||
      !std::all_of(diff.removed_faces.indices.begin(), diff.removed_faces.indices.end(),
                   [&](uint32_t f) { return f < before_faces; }))
    return "the edit refers to rows the mesh does not have";
  const size_t after_vertices =
      before_vertices - diff.removed_vertices.size() + diff.inserted_vertices.size();
  const size_t after_faces = before_faces - diff.removed_faces.size() + diff.inserted_faces.size();
  if ((!diff.inserted_vertices.empty() && diff.inserted_vertices.back() >= after_vertices) ||
      (diff.inserted_faces.size() > 0 && diff.inserted_faces.indices.back() >= after_faces))
    return "the edit inserts rows past the end of the mesh";

  const std::vector<uint32_t> vertex_map =
      surviving_rows(before_vertices, diff.removed_vertices, diff.inserted_vertices);
  const std::vector<uint32_t> face_map =
      surviving_rows(before_faces, diff.removed_faces.indices, diff.inserted_faces.indices);

  after = MeshArrays{};
  after.points.resize(after_vertices);
  for (uint32_t v = 0; v < before_vertices; ++v)
    if (vertex_map[v] != kRemoved) after.points[vertex_map[v]] = before.points[v];
  for (size_t k = 0; k < diff.inserted_vertices.size(); ++k)
    after.points[diff.inserted_vertices[k]] = diff.inserted_positions[k];

  // Each after-face is a surviving face (renumbered) or an inserted one.
  std::vector<uint32_t> source(after_faces, kRemoved);  // before index, or kRemoved if inserted
  for (uint32_t f = 0; f < before_faces; ++f)
    if (face_map[f] != kRemoved) source[face_map[f]] = f;
  size_t next_inserted = 0;
  std::vector<uint32_t> face;
  for (uint32_t f = 0; f < after_faces; ++f) {
    face.clear();
    if (source[f] != kRemoved) {
      const uint32_t* corner = before.face_begin(source[f]);
      for (size_t k = 0; k < before.face_size(source[f]); ++k) {
        if (corner[k] >= before_vertices || vertex_map[corner[k]] == kRemoved)
          return "face " + std::to_string(source[f]) + " would refer to a removed vertex";
        face.push_back(vertex_map[corner[k]]);
      }
    } else {
      const FaceRows& rows = diff.inserted_faces;
      face.assign(rows.vertices.begin() + rows.offsets[next_inserted],
                  rows.vertices.begin() + rows.offsets[next_inserted + 1]);
      ++next_inserted;
    }
    after.add_face(face.data(), face.size());
  }
  return {};
}

}  // namespace ballmouse::sculpt
