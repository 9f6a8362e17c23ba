// The matcap ("material capture"): the colour of a shaded sphere seen head-on, looked up by the
// eye-space normal's x and y. Generated here rather than loaded, so no image file ships.
#pragma once

#include <cstdint>
#include <vector>

namespace ballmouse::app {

/// A size x size RGB image, top row first: a warm clay sphere under a soft key light from the
/// upper left, a cool fill from below and a rim toward the silhouette.
std::vector<uint8_t> clay_matcap(int size);

}  // namespace ballmouse::app
