#include "render/ShaderProgram.h"

#include <glm/gtc/type_ptr.hpp>
#include <stdexcept>

#include "render/ShaderSource.h"

namespace diaphane::render {

ShaderProgram::ShaderProgram(QOpenGLFunctions_4_5_Core& gl, const std::string& vertexName,
                             const std::string& fragmentName,
                             const std::vector<std::string>& defines)
    : gl_(gl) {
  link({compile(GL_VERTEX_SHADER, ShaderSource::load(vertexName, defines), vertexName),
        compile(GL_FRAGMENT_SHADER, ShaderSource::load(fragmentName, defines), fragmentName)},
       vertexName + " + " + fragmentName);
}

ShaderProgram::ShaderProgram(QOpenGLFunctions_4_5_Core& gl, const std::string& computeName,
                             const std::vector<std::string>& defines)
    : gl_(gl) {
  link({compile(GL_COMPUTE_SHADER, ShaderSource::load(computeName, defines), computeName)},
       computeName);
}

ShaderProgram::ShaderProgram(QOpenGLFunctions_4_5_Core& gl, const ComputeText& compute,
                             const std::vector<std::string>& defines)
    : gl_(gl) {
  link(
      {compile(GL_COMPUTE_SHADER, ShaderSource::fromText(compute.text, defines), "a compute text")},
      "a compute text");
}

void ShaderProgram::link(const std::vector<GLuint>& shaders, const std::string& what) {
  GlProgram program = GlProgram::create(gl_);
  for (const GLuint shader : shaders) gl_.glAttachShader(program.id(), shader);
  gl_.glLinkProgram(program.id());
  for (const GLuint shader : shaders) gl_.glDeleteShader(shader);
  GLint linked = 0;
  gl_.glGetProgramiv(program.id(), GL_LINK_STATUS, &linked);
  if (linked == 0) {
    char log[4096] = {};
    gl_.glGetProgramInfoLog(program.id(), sizeof log, nullptr, log);
    throw std::runtime_error("cannot link " + what + ": " + log);
  }
  program_ = std::move(program);
}

// A shader lives only until the program is linked, so it needs no handle of its own.
GLuint ShaderProgram::compile(GLenum stage, const std::string& source, const std::string& what) {
  const GLuint shader = gl_.glCreateShader(stage);
  const char* text = source.c_str();
  gl_.glShaderSource(shader, 1, &text, nullptr);
  gl_.glCompileShader(shader);
  GLint compiled = 0;
  gl_.glGetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
  if (compiled == 0) {
    char log[4096] = {};
    gl_.glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    gl_.glDeleteShader(shader);
    throw std::runtime_error("cannot compile " + what + ": " + log);
  }
  return shader;
}

GLint ShaderProgram::location(const char* name) {
  const auto found = locations_.find(name);
  if (found != locations_.end()) return found->second;
  const GLint value = gl_.glGetUniformLocation(program_.id(), name);
  locations_.emplace(name, value);
  return value;  // -1 (ignored by GL) when the compiler removed an unused uniform
}

void ShaderProgram::set(const char* name, int value) {
  gl_.glProgramUniform1i(program_.id(), location(name), value);
}
void ShaderProgram::set(const char* name, unsigned value) {
  gl_.glProgramUniform1ui(program_.id(), location(name), value);
}
void ShaderProgram::set(const char* name, float value) {
  gl_.glProgramUniform1f(program_.id(), location(name), value);
}
void ShaderProgram::set(const char* name, const glm::vec2& value) {
  gl_.glProgramUniform2fv(program_.id(), location(name), 1, glm::value_ptr(value));
}
void ShaderProgram::set(const char* name, const glm::ivec2& value) {
  gl_.glProgramUniform2iv(program_.id(), location(name), 1, glm::value_ptr(value));
}
void ShaderProgram::set(const char* name, const glm::vec3& value) {
  gl_.glProgramUniform3fv(program_.id(), location(name), 1, glm::value_ptr(value));
}
void ShaderProgram::set(const char* name, const glm::vec4& value) {
  gl_.glProgramUniform4fv(program_.id(), location(name), 1, glm::value_ptr(value));
}
void ShaderProgram::set(const char* name, const glm::mat3& value) {
  gl_.glProgramUniformMatrix3fv(program_.id(), location(name), 1, GL_FALSE, glm::value_ptr(value));
}
void ShaderProgram::set(const char* name, const glm::mat4& value) {
  gl_.glProgramUniformMatrix4fv(program_.id(), location(name), 1, GL_FALSE, glm::value_ptr(value));
}

}  // namespace diaphane::render
