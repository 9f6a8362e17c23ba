#include "host/app/render/scene_shaders.h"

namespace ballmouse::app {

const char* const kSurfaceVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in float reach;
uniform mat4 model_to_clip;
uniform mat4 model_to_eye;
uniform mat3 normal_to_eye;
out vec3 eye_position;
out vec3 eye_normal;
out float reach_weight;
void main() {
  eye_position = (model_to_eye * vec4(position, 1.0)).xyz;
  eye_normal = normal_to_eye * normal;
  reach_weight = abs(reach);
  gl_Position = model_to_clip * vec4(position, 1.0);
}
)";

const char* const kSurfaceFragmentShader = R"(#version 330 core
in vec3 eye_position;
in vec3 eye_normal;
in float reach_weight;
uniform bool flat_shading;
uniform bool use_matcap;
uniform bool perspective;
uniform sampler2D matcap;
uniform vec3 base_colour;
uniform vec3 reach_colour;
out vec4 colour;
void main() {
  vec3 to_eye = perspective ? normalize(-eye_position) : vec3(0.0, 0.0, 1.0);
  vec3 n;
  if (flat_shading) {
    // Faces the viewer on either side of the surface.
    n = cross(dFdx(eye_position), dFdy(eye_position));
  } else {
    n = gl_FrontFacing ? eye_normal : -eye_normal;
  }
  float length_n = length(n);
  n = length_n > 0.0 ? n / length_n : to_eye;
  vec3 albedo = mix(base_colour, reach_colour, 0.55 * clamp(reach_weight, 0.0, 1.0));
  vec3 lit;
  if (use_matcap) {
    lit = albedo / vec3(0.80, 0.72, 0.64) * texture(matcap, vec2(n.x, -n.y) * 0.5 + 0.5).rgb;
  } else {
    float diffuse = max(dot(n, to_eye), 0.0);
    float specular = pow(diffuse, 48.0);
    lit = albedo * (0.28 + 0.72 * diffuse) + vec3(0.18 * specular);
  }
  colour = vec4(clamp(lit, 0.0, 1.0), 1.0);
}
)";

const char* const kElementVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
uniform mat4 model_to_clip;
uniform float point_size;
uniform vec3 element_colour;
out vec3 vertex_colour;
void main() {
  gl_Position = model_to_clip * vec4(position, 1.0);
  gl_PointSize = point_size;
  vertex_colour = element_colour;
}
)";

const char* const kOverlayVertexShader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 marker_colour;
layout(location = 2) in float size;
uniform mat4 model_to_clip;
out vec3 vertex_colour;
void main() {
  gl_Position = model_to_clip * vec4(position, 1.0);
  gl_PointSize = size;
  vertex_colour = marker_colour;
}
)";

const char* const kMarkFragmentShader = R"(#version 330 core
in vec3 vertex_colour;
uniform bool round_points;
out vec4 colour;
void main() {
  if (round_points && length(gl_PointCoord - vec2(0.5)) > 0.5) discard;
  colour = vec4(vertex_colour, 1.0);
}
)";

}  // namespace ballmouse::app
