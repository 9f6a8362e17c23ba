// Local deformation (paper 4.3, docs/sculpting.md §1.5): t_i = p_i + f(r_i) A over the selection,
// with r_i = |p_i - p_a| / r_max and f(r_i) fixed when the deformation begins, so that changing
// A costs a multiply-add per vertex, and A = 0 restores the rest positions bit for bit.
//
// Normals during a deformation: a vertex normal is the sum of its faces' vector areas, and with
// every position of the form p_i + w_i A each fan triangle's cross product is
// e1 x e2 + (beta e1 - alpha e2) x A (the A x A term vanishes). So each affected vertex's
// normal is N0 + C x A for two vectors fixed at the start, which keeps the update at a few
// operations per vertex with no gathers. With a mirror, positions are p_i + a_i A + b_i R(A)
// and the sum gains C' x R(A) + gamma (A x R(A)). Face normals, and the exact vertex normals of
// update_normals(), are brought up to date when the deformation is committed.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "host/sculpt/adjacency.h"
#include "host/sculpt/falloff.h"
#include "host/sculpt/mesh.h"
#include "host/sculpt/mirror_plane.h"
#include "host/sculpt/spatial_index.h"

namespace ballmouse::sculpt {

struct Deformation {
  uint32_t apex = 0;
  glm::dvec3 apex_rest{0.0};  // p_a
  glm::dvec3 offset{0.0};     // A, model coordinates
  std::optional<MirrorPlane> mirror;

  // The vertices that move (ascending), their rest positions and weights:
  // t_i = rest_i + weight_i A + mirror_weight_i R(A), R the reflection of the mirror plane.
  std::vector<uint32_t> moved;
  std::vector<Point> rest;
  std::vector<float> weight;
  std::vector<float> mirror_weight;  // empty without a mirror

  // The vertices whose normals change (ascending), their normals at rest, and the terms of
  // their unnormalised normals: N0 + C x A + C' x R(A) + gamma (A x R(A)).
  std::vector<uint32_t> shaded;
  std::vector<Normal> rest_normals;
  std::vector<Point> normal_base;          // N0
  std::vector<Point> normal_slope;         // C
  std::vector<Point> normal_mirror_slope;  // C', empty without a mirror
  std::vector<float> normal_cross;         // gamma, empty without a mirror

  // moved and shaded as runs of consecutive vertex indices, for the update loops.
  struct Run {
    uint32_t first_vertex;
    uint32_t count;
  };
  std::vector<Run> moved_runs;
  std::vector<Run> shaded_runs;

  // Selected vertices that did not take part, for the user (mirror images not found).
  size_t unmatched_mirror_vertices = 0;
};

/// Fixes r_max and every weight.
///
/// @param[in] mesh       rest positions and normals
/// @param[in] adjacency  its adjacency
/// @param[in] index      its vertex tree (mirror partners)
/// @param[in] selection  selected vertices, any order; the apex is added if missing
/// @param[in] apex       the apex vertex p_a
/// @param[in] falloff    f
/// @param[in] mirror     with a plane: the selection is mirrored onto the apex's side, deformed
///                       there, and the other side follows as its mirror image; vertices on the
///                       plane move only within it
Deformation begin_deformation(const Mesh& mesh, const MeshAdjacency& adjacency,
                              const SpatialIndex& index, const std::vector<uint32_t>& selection,
                              uint32_t apex, Falloff falloff,
                              const std::optional<MirrorPlane>& mirror);

/// The region a deformation moves when nothing is selected: the vertices joined to the apex by
/// a path along edges no longer than kDefaultRegionFraction of the mesh's size (its bounding-box
/// diagonal), ascending, the apex included. Along the surface, so that a thin part's far side
/// stays put.
inline constexpr double kDefaultRegionFraction = 0.125;
std::vector<uint32_t> default_deformation_region(const Mesh& mesh, const MeshAdjacency& adjacency,
                                                 uint32_t apex);

/// Sets A and writes every moved position and affected vertex normal into mesh.
/// A = 0 writes the rest positions and rest normals back unchanged.
void set_deformation_offset(const glm::dvec3& offset, Deformation& deformation, Mesh& mesh);

}  // namespace ballmouse::sculpt
