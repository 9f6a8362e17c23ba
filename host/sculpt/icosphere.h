// Icosphere primitive: a regular icosahedron whose faces are divided into a triangular lattice
// and projected onto the unit sphere centred at the origin.
#pragma once

#include "host/sculpt/mesh.h"

namespace ballmouse::sculpt {

/// Each icosahedron edge is divided into `frequency` segments; subdivision level L is
/// frequency 2^L (10 * 4^L + 2 vertices, 20 * 4^L faces). 10 f^2 + 2 vertices, 20 f^2 triangles.
///
/// Vertex order: the 12 icosahedron corners, (+-1, +-g, 0), (0, +-1, +-g), (+-g, 0, +-1)
/// normalised (g the golden ratio, in the order of the table in icosphere.cpp); then the
/// interior points of the 30 edges, edge by edge in order of first use by the faces, each from
/// its lower-numbered corner; then the interior points of the 20 faces, face by face, row by
/// row. Each lattice point is placed on the flat face and then normalised.
/// Faces: face by face of the icosahedron, lattice row by row, counter-clockwise from outside.
///
/// @param[in] frequency  at least 1
/// @param[out] arrays    the sphere
void icosphere(int frequency, MeshArrays& arrays);

}  // namespace ballmouse::sculpt
