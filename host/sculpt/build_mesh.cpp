#include "host/sculpt/build_mesh.h"

#include <OpenMesh/Core/System/omstream.hh>
#include <algorithm>
#include <limits>

namespace ballmouse::sculpt {
namespace {

// OpenMesh reports each refused face on its error stream; the report says it once instead.
class SilencedOpenMeshErrors {
 public:
  SilencedOpenMeshErrors() : was_enabled_(omerr().is_enabled()) { omerr().disable(); }
  ~SilencedOpenMeshErrors() {
    if (was_enabled_) omerr().enable();
  }
  SilencedOpenMeshErrors(const SilencedOpenMeshErrors&) = delete;
  SilencedOpenMeshErrors& operator=(const SilencedOpenMeshErrors&) = delete;

 private:
  bool was_enabled_;
};

bool repeats_a_vertex(const uint32_t* vertices, size_t count, std::vector<uint32_t>& scratch) {
  if (count <= 8) {
    for (size_t i = 0; i < count; ++i)
      for (size_t j = i + 1; j < count; ++j)
        if (vertices[i] == vertices[j]) return true;
    return false;
  }
  scratch.assign(vertices, vertices + count);
  std::sort(scratch.begin(), scratch.end());
  return std::adjacent_find(scratch.begin(), scratch.end()) != scratch.end();
}

std::string face_text(size_t face, const uint32_t* vertices, size_t count) {
  std::string text = "face " + std::to_string(face) + " (vertices";
  for (size_t i = 0; i < count && i < 8; ++i)
    text.append(" ").append(std::to_string(vertices[i]));
  if (count > 8) text.append(" ...");
  return text.append(")");
}

}  // namespace

size_t BuildReport::skipped() const {
  return faces_too_small + faces_out_of_range + faces_repeating_a_vertex + faces_non_manifold;
}

std::string BuildReport::describe(size_t face_count) const {
  if (skipped() == 0) return {};
  std::string text =
      "skipped " + std::to_string(skipped()) + " of " + std::to_string(face_count) + " faces:";
  const char* separator = " ";
  auto part = [&](size_t count, const char* what) {
    if (count == 0) return;
    text += separator + std::to_string(count) + " " + what;
    separator = ", ";
  };
  part(faces_non_manifold, "would make the mesh non-manifold (complex edge or vertex)");
  part(faces_repeating_a_vertex, "repeat a vertex");
  part(faces_out_of_range, "refer to a vertex that does not exist");
  part(faces_too_small, "have fewer than three vertices");
  return text + "; first: " + first_problem;
}

namespace {

// Counts skipped faces and keeps the description of the lowest-numbered one.
class SkippedFaces {
 public:
  SkippedFaces(const MeshArrays& arrays, BuildReport& report) : arrays_(arrays), report_(report) {}

  void skip(size_t& counter, size_t face, const std::string& why) {
    ++counter;
    if (face >= first_) return;
    first_ = face;
    report_.first_problem =
        face_text(face, arrays_.face_begin(face), arrays_.face_size(face)).append(" ").append(why);
  }

 private:
  const MeshArrays& arrays_;
  BuildReport& report_;
  size_t first_ = std::numeric_limits<size_t>::max();
};

// The faces that can be valid at all: at least three vertices, all of them existing, none
// repeated.
std::vector<uint32_t> plausible_faces(const MeshArrays& arrays, BuildReport& report,
                                      SkippedFaces& skipped) {
  const size_t vertex_count = arrays.points.size();
  std::vector<uint32_t> faces;
  faces.reserve(arrays.face_count());
  std::vector<uint32_t> scratch;
  for (uint32_t face = 0; face < arrays.face_count(); ++face) {
    const uint32_t* vertices = arrays.face_begin(face);
    const size_t count = arrays.face_size(face);
    if (count < 3) {
      skipped.skip(report.faces_too_small, face, "has fewer than three vertices");
    } else if (std::any_of(vertices, vertices + count,
                           [&](uint32_t v) { return v >= vertex_count; })) {
      skipped.skip(report.faces_out_of_range, face,
                   "refers to a vertex that does not exist (there are " +
                       std::to_string(vertex_count) + ")");
    } else if (repeats_a_vertex(vertices, count, scratch)) {
      skipped.skip(report.faces_repeating_a_vertex, face, "repeats a vertex");
    } else {
      faces.push_back(face);
    }
  }
  return faces;
}

// Face by face through OpenMesh's add_face, which refuses what would not be manifold.
void add_faces_one_by_one(const MeshArrays& arrays, const std::vector<uint32_t>& faces, Mesh& mesh,
                          BuildReport& report, SkippedFaces& skipped) {
  std::vector<Mesh::VertexHandle> handles;
  for (const uint32_t face : faces) {
    handles.clear();
    for (size_t i = 0; i < arrays.face_size(face); ++i)
      handles.emplace_back(static_cast<int>(arrays.face_begin(face)[i]));
    if (!mesh.add_face(handles).is_valid())
      skipped.skip(report.faces_non_manifold, face,
                   "would make the mesh non-manifold (complex edge or vertex)");
  }
}

// The same halfedge structure add_face would build (edges created in the same order, each face's
// halfedge the one into its first vertex, boundary vertices keeping a boundary halfedge), set
// up in one pass when the faces form a manifold mesh. Returns false, with the mesh to be thrown
// away, when they do not: then add_face decides face by face what to refuse.
bool link_manifold_faces(const MeshArrays& arrays, const std::vector<uint32_t>& faces, Mesh& mesh) {
  const size_t vertex_count = arrays.points.size();
  // The directed sides of all faces, grouped by their start vertex.
  std::vector<uint32_t> offsets(vertex_count + 1, 0);
  for (const uint32_t face : faces)
    for (size_t i = 0; i < arrays.face_size(face); ++i)
      ++offsets[arrays.face_begin(face)[i] + 1];
  for (size_t v = 0; v < vertex_count; ++v)
    offsets[v + 1] += offsets[v];
  std::vector<uint32_t> targets(offsets[vertex_count]);
  std::vector<uint32_t> cursor(offsets.begin(), offsets.end() - 1);
  for (const uint32_t face : faces) {
    const uint32_t* v = arrays.face_begin(face);
    const size_t n = arrays.face_size(face);
    for (size_t i = 0; i < n; ++i)
      targets[cursor[v[i]]++] = v[(i + 1) % n];
  }
  auto side = [&](uint32_t from, uint32_t to) -> int64_t {
    for (uint32_t k = offsets[from]; k < offsets[from + 1]; ++k)
      if (targets[k] == to) return k;
    return -1;
  };
  for (size_t v = 0; v < vertex_count; ++v)
    for (uint32_t k = offsets[v]; k < offsets[v + 1]; ++k)
      for (uint32_t j = k + 1; j < offsets[v + 1]; ++j)
        if (targets[j] == targets[k]) return false;  // two faces on one side of an edge

  std::vector<Mesh::HalfedgeHandle> halfedge_of(targets.size());
  std::vector<Mesh::HalfedgeHandle> corners;
  for (const uint32_t face : faces) {
    const uint32_t* v = arrays.face_begin(face);
    const size_t n = arrays.face_size(face);
    corners.clear();
    for (size_t i = 0; i < n; ++i) {
      const uint32_t from = v[i];
      const uint32_t to = v[(i + 1) % n];
      const auto k = static_cast<uint32_t>(side(from, to));
      if (!halfedge_of[k].is_valid()) {
        halfedge_of[k] = mesh.new_edge(mesh.vertex_handle(static_cast<int>(from)),
                                       mesh.vertex_handle(static_cast<int>(to)));
        if (const int64_t back = side(to, from); back >= 0)
          halfedge_of[back] = mesh.opposite_halfedge_handle(halfedge_of[k]);
      }
      corners.push_back(halfedge_of[k]);
    }
    const auto face_handle = mesh.new_face();
    for (size_t i = 0; i < n; ++i) {
      mesh.set_face_handle(corners[i], face_handle);
      mesh.set_next_halfedge_handle(corners[i], corners[(i + 1) % n]);
    }
    mesh.set_halfedge_handle(face_handle, corners[n - 1]);
  }

  // Boundary halfedges chain around holes: each leads to the one boundary halfedge leaving its
  // end vertex, and that vertex keeps it as its outgoing halfedge.
  std::vector<Mesh::HalfedgeHandle> boundary_out(vertex_count);
  for (const auto halfedge : mesh.halfedges()) {
    if (!mesh.is_boundary(halfedge)) continue;
    auto& out = boundary_out[mesh.from_vertex_handle(halfedge).idx()];
    if (out.is_valid()) return false;  // two holes meet at one vertex
    out = halfedge;
  }
  for (size_t v = 0; v < vertex_count; ++v) {
    const auto vertex = mesh.vertex_handle(static_cast<int>(v));
    if (boundary_out[v].is_valid()) {
      mesh.set_halfedge_handle(vertex, boundary_out[v]);
    } else if (offsets[v] < offsets[v + 1]) {
      mesh.set_halfedge_handle(vertex, halfedge_of[offsets[v]]);
    }
  }
  for (const auto halfedge : mesh.halfedges())
    if (mesh.is_boundary(halfedge))
      mesh.set_next_halfedge_handle(halfedge, boundary_out[mesh.to_vertex_handle(halfedge).idx()]);

  // One fan per vertex: turning around it from its outgoing halfedge meets every side.
  for (size_t v = 0; v < vertex_count; ++v) {
    const auto vertex = mesh.vertex_handle(static_cast<int>(v));
    const auto start = mesh.halfedge_handle(vertex);
    if (!start.is_valid()) continue;
    const uint32_t sides = offsets[v + 1] - offsets[v] + (boundary_out[v].is_valid() ? 1 : 0);
    uint32_t seen = 0;
    auto halfedge = start;
    do {
      ++seen;
      halfedge = mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(halfedge));
    } while (halfedge != start && seen <= sides);
    if (seen != sides) return false;
  }
  return true;
}

}  // namespace

BuildReport build_mesh(const MeshArrays& arrays, Mesh& mesh) {
  const SilencedOpenMeshErrors quiet;
  BuildReport report;
  SkippedFaces skipped(arrays, report);
  const std::vector<uint32_t> faces = plausible_faces(arrays, report, skipped);
  size_t corners = 0;
  for (const uint32_t face : faces)
    corners += arrays.face_size(face);
  auto start = [&] {
    mesh.clean();
    mesh.reserve(arrays.points.size(), corners, faces.size());
    for (const Point& point : arrays.points)
      mesh.add_vertex(point);
  };
  start();
  if (!link_manifold_faces(arrays, faces, mesh)) {
    start();
    add_faces_one_by_one(arrays, faces, mesh, report, skipped);
  }
  return report;
}

}  // namespace ballmouse::sculpt
