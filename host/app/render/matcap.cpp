#include "host/app/render/matcap.h"

#include <algorithm>
#include <cmath>
#include <glm/glm.hpp>

namespace ballmouse::app {
namespace {

glm::vec3 shade(const glm::vec3& n) {
  const glm::vec3 clay(0.80f, 0.72f, 0.64f);
  const glm::vec3 fill_colour(0.42f, 0.50f, 0.62f);
  const glm::vec3 key = glm::normalize(glm::vec3(-0.45f, 0.55f, 0.70f));
  const glm::vec3 fill = glm::normalize(glm::vec3(0.3f, -0.8f, 0.5f));
  const float diffuse = std::max(glm::dot(n, key), 0.0f);
  const float fill_amount = std::max(glm::dot(n, fill), 0.0f);
  const glm::vec3 half = glm::normalize(key + glm::vec3(0.0f, 0.0f, 1.0f));
  const float specular = std::pow(std::max(glm::dot(n, half), 0.0f), 36.0f);
  const float rim = std::pow(1.0f - std::max(n.z, 0.0f), 3.0f);
  return clay * (0.22f + 0.78f * diffuse) + fill_colour * 0.35f * fill_amount +
         glm::vec3(0.35f * specular) + glm::vec3(0.25f, 0.27f, 0.30f) * rim;
}

}  // namespace

std::vector<uint8_t> clay_matcap(int size) {
  std::vector<uint8_t> rgb(static_cast<size_t>(size) * static_cast<size_t>(size) * 3);
  for (int row = 0; row < size; ++row) {
    for (int column = 0; column < size; ++column) {
      // Texel centres over [-1, 1]; outside the disc the nearest normal on its rim.
      glm::vec2 xy(2.0f * (static_cast<float>(column) + 0.5f) / static_cast<float>(size) - 1.0f,
                   1.0f - 2.0f * (static_cast<float>(row) + 0.5f) / static_cast<float>(size));
      const float length = glm::length(xy);
      if (length > 1.0f) xy /= length;
      const glm::vec3 n(xy, std::sqrt(std::max(0.0f, 1.0f - glm::dot(xy, xy))));
      const glm::vec3 colour = glm::clamp(shade(n), 0.0f, 1.0f);
      uint8_t* out = &rgb[(static_cast<size_t>(row) * static_cast<size_t>(size) +
                           static_cast<size_t>(column)) *
                          3];
      for (int c = 0; c < 3; ++c)
        out[c] = static_cast<uint8_t>(std::lround(colour[c] * 255.0f));
    }
  }
  return rgb;
}

}  // namespace ballmouse::app
