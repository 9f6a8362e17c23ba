#include "host/app/render/gl_program.h"

#include <vector>

namespace ballmouse::app {
namespace {

std::string shader_log(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<size_t>(length) + 1, '\0');
  glGetShaderInfoLog(shader, length, nullptr, log.data());
  return log.data();
}

std::string program_log(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::vector<char> log(static_cast<size_t>(length) + 1, '\0');
  glGetProgramInfoLog(program, length, nullptr, log.data());
  return log.data();
}

GLuint compile(GLenum kind, const char* source, const std::string& label, std::string& error) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint compiled = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
  if (compiled == GL_TRUE) return shader;
  error = label + ": " + shader_log(shader);
  glDeleteShader(shader);
  return 0;
}

}  // namespace

GLuint link_program(const char* name, const char* vertex_source, const char* fragment_source,
                    std::string& error) {
  const std::string label(name);
  const GLuint vertex = compile(GL_VERTEX_SHADER, vertex_source, label + " vertex shader", error);
  if (vertex == 0) return 0;
  const GLuint fragment =
      compile(GL_FRAGMENT_SHADER, fragment_source, label + " fragment shader", error);
  if (fragment == 0) {
    glDeleteShader(vertex);
    return 0;
  }
  const GLuint program = glCreateProgram();
  glAttachShader(program, vertex);
  glAttachShader(program, fragment);
  glLinkProgram(program);
  glDeleteShader(vertex);
  glDeleteShader(fragment);
  GLint linked = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if (linked == GL_TRUE) return program;
  error = label + " program: " + program_log(program);
  glDeleteProgram(program);
  return 0;
}

}  // namespace ballmouse::app
