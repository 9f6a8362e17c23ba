// Compiling and linking GLSL programs, with the driver's log when that fails.
#pragma once

#include <epoxy/gl.h>

#include <string>

namespace ballmouse::app {

/// Compiles a vertex and a fragment shader and links them.
///
/// @param[out] error  the compile or link log, naming the program
/// @return the program, or 0 on failure
GLuint link_program(const char* name, const char* vertex_source, const char* fragment_source,
                    std::string& error);

}  // namespace ballmouse::app
