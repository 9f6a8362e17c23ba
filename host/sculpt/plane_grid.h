// Plane grid primitive: the square [-1, 1] x [-1, 1] in the XY plane, facing +Z (the viewer).
#pragma once

#include "host/sculpt/mesh.h"

namespace ballmouse::sculpt {

/// Vertex (i, j) at (-1 + 2 i / segments, -1 + 2 j / segments, 0) has index j (segments + 1) + i:
/// rows from the bottom up, each from left to right. Faces: segments x segments quads in the
/// same order, counter-clockwise seen from +Z.
///
/// @param[in] segments  quads along each side, at least 1
/// @param[out] arrays   the grid
void plane_grid(int segments, MeshArrays& arrays);

}  // namespace ballmouse::sculpt
