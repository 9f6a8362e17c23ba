// The GLSL 3.30 core sources of the 3D view's three programs.
#pragma once

namespace ballmouse::app {

// Vertex attribute locations shared by the programs and the vertex arrays.
inline constexpr unsigned kPositionAttribute = 0;
inline constexpr unsigned kNormalAttribute = 1;
inline constexpr unsigned kReachAttribute = 2;      // surface: the deformation's weight there
inline constexpr unsigned kColourAttribute = 1;     // overlay
inline constexpr unsigned kPointSizeAttribute = 2;  // overlay

// The lit surface: smooth (interpolated vertex normals) or flat (the triangle's own plane, from
// screen-space derivatives, so it needs no per-face data and follows a deformation for free);
// a headlight or the matcap; tinted where a deformation reaches.
extern const char* const kSurfaceVertexShader;
extern const char* const kSurfaceFragmentShader;

// The mesh's own vertices and edges in one colour: wireframe and selection.
extern const char* const kElementVertexShader;

// Markers with their own positions and colours: apex, reference line, centre of rotation.
extern const char* const kOverlayVertexShader;

// Both of the above: unlit, as lines or as round points.
extern const char* const kMarkFragmentShader;

}  // namespace ballmouse::app
