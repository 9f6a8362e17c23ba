// Sweep selection's geometric query (paper 4.2, docs/sculpting.md §1.4 and §6): which elements
// passed under the cursor disc between two moments, while both the cursor and the object may have
// moved. Visibility is a separate filter (visibility.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "host/sculpt/adjacency.h"
#include "host/sculpt/mesh.h"
#include "host/sculpt/selection.h"
#include "host/sculpt/spatial_index.h"
#include "host/sculpt/visibility.h"

namespace ballmouse::sculpt {

// One moment of a sweep: the view and where the cursor was, in window pixels.
struct SweepMoment {
  const ViewFrame* frame;
  glm::dvec2 cursor;
};

/// The definition of "passed under the disc": take each vertex's window position relative to
/// the cursor at both moments; the element passed when the convex hull of those 2 n points
/// comes within radius of the origin. For a still object this is the capsule the disc sweeps;
/// for a still cursor, the path of the element through the disc. Every vertex must be in front
/// of the eye at both moments.
///
/// @param[in] vertices  the element's vertices, model coordinates
/// @param[in] count     1 (vertex), 2 (edge) or the face's size
bool element_swept(const SweepMoment& before, const SweepMoment& after, double radius,
                   const glm::dvec3* vertices, size_t count);

/// Every element of the kind that passed under the disc between the two moments, found through
/// the model-space trees (valid whatever N is).
///
/// @param[out] swept  element indices (edges as in the halfedge mesh), ascending
void swept_elements(const Mesh& mesh, const MeshAdjacency& adjacency, const SpatialIndex& index,
                    const SweepMoment& before, const SweepMoment& after, double radius,
                    Element kind, std::vector<uint32_t>& swept);

}  // namespace ballmouse::sculpt
