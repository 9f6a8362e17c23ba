// Cube primitive: half-size 1 ([-1, 1] on every axis), each side a grid of quads.
#pragma once

#include "host/sculpt/mesh.h"

namespace ballmouse::sculpt {

/// The surface points of the lattice x, y, z in {-1 + 2 k / segments}. Vertex order: ascending
/// x, then y, then z. (segments + 1)^3 - (segments - 1)^3 vertices.
/// Faces: the sides -X, +X, -Y, +Y, -Z, +Z in that order, each segments x segments quads row
/// by row; counter-clockwise seen from outside.
///
/// @param[in] segments  quads along each edge, at least 1
/// @param[out] arrays   the cube
void cube(int segments, MeshArrays& arrays);

}  // namespace ballmouse::sculpt
