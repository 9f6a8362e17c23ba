// UV sphere primitive: radius 1, centred at the origin, poles on the Y axis.
#pragma once

#include "host/sculpt/mesh.h"

namespace ballmouse::sculpt {

/// Vertex order: the north pole (0, 1, 0); then rings - 1 circles of latitude from north to
/// south, circle k at polar angle theta = pi k / rings, each with `segments` vertices at
/// phi = 2 pi s / segments, position (sin theta cos phi, cos theta, -sin theta sin phi); then
/// the south pole. 2 + (rings - 1) segments vertices.
/// Faces: the northern triangle fan, then the quad bands from north to south, then the southern
/// fan, each in order of s; rings * segments faces, counter-clockwise seen from outside.
///
/// @param[in] rings     bands of latitude, at least 2
/// @param[in] segments  divisions of longitude, at least 3
/// @param[out] arrays   the sphere
void uv_sphere(int rings, int segments, MeshArrays& arrays);

}  // namespace ballmouse::sculpt
