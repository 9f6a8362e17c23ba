// A face's vector area, the one definition every normal in the core is derived from.
#pragma once

#include <cstdint>

#include "host/sculpt/adjacency.h"
#include "host/sculpt/mesh.h"

namespace ballmouse::sculpt {

/// Twice the vector area of face: the fan sum over k of (p_k - p_0) x (p_k+1 - p_0), from the
/// face's first vertex (for a triangle, the cross product of its two edges from p_0).
///
/// @param[in] points     #V positions
/// @param[in] adjacency  face lists
/// @param[in] face       face index
Point face_vector_area(const Point* points, const MeshAdjacency& adjacency, uint32_t face);

}  // namespace ballmouse::sculpt
