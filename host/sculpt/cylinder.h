// Closed cylinder primitive: radius 1, height 2 (y from -1 to 1), centred at the origin.
#pragma once

#include "host/sculpt/mesh.h"

namespace ballmouse::sculpt {

/// Vertex order: rings + 1 circles from the top (y = 1) down to the bottom (y = -1), circle k
/// at y = 1 - 2 k / rings, each with `segments` vertices at phi = 2 pi s / segments, position
/// (cos phi, y, -sin phi); then the centre of the top cap (0, 1, 0) and of the bottom cap
/// (0, -1, 0). (rings + 1) segments + 2 vertices.
/// Faces: the side quads band by band from the top, then the top cap's triangle fan, then the
/// bottom cap's, each in order of s; counter-clockwise seen from outside.
///
/// @param[in] segments  divisions around, at least 3
/// @param[in] rings     divisions along the height, at least 1
/// @param[out] arrays   the cylinder
void cylinder(int segments, int rings, MeshArrays& arrays);

}  // namespace ballmouse::sculpt
