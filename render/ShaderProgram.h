#pragma once
// A linked GLSL program with uniform setters for GLM types (glProgramUniform*, so the program
// need not be bound). Sources come through ShaderSource. Compile and link errors throw
// std::runtime_error with the driver's log.
#include <QOpenGLFunctions_4_5_Core>
#include <glm/glm.hpp>
#include <string>
#include <unordered_map>
#include <vector>

#include "render/GlObject.h"

namespace diaphane::render {

class ShaderProgram {
 public:
  // A compute program whose source is the text itself rather than a resource's name.
  struct ComputeText {
    std::string text;
  };

  ShaderProgram(QOpenGLFunctions_4_5_Core& gl, const std::string& vertexName,
                const std::string& fragmentName, const std::vector<std::string>& defines = {});
  // A compute program.
  ShaderProgram(QOpenGLFunctions_4_5_Core& gl, const std::string& computeName,
                const std::vector<std::string>& defines = {});
  ShaderProgram(QOpenGLFunctions_4_5_Core& gl, const ComputeText& compute,
                const std::vector<std::string>& defines = {});

  void use() const { gl_.glUseProgram(program_.id()); }
  [[nodiscard]] GLuint id() const { return program_.id(); }
  void set(const char* name, int value);
  void set(const char* name, unsigned value);
  void set(const char* name, bool value) { set(name, value ? 1 : 0); }
  void set(const char* name, float value);
  void set(const char* name, const glm::vec2& value);
  void set(const char* name, const glm::ivec2& value);
  void set(const char* name, const glm::vec3& value);
  void set(const char* name, const glm::vec4& value);
  void set(const char* name, const glm::mat3& value);
  void set(const char* name, const glm::mat4& value);

 private:
  GLuint compile(GLenum stage, const std::string& source, const std::string& what);
  void link(const std::vector<GLuint>& shaders, const std::string& what);
  GLint location(const char* name);

  QOpenGLFunctions_4_5_Core& gl_;
  GlProgram program_;
  std::unordered_map<std::string, GLint> locations_;
};

}  // namespace diaphane::render
