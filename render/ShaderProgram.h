#pragma once
// A linked GLSL program with uniform setters for GLM types (glProgramUniform*, so the program
// need not be bound). Compile and link errors throw std::runtime_error with the driver's log.
#include <QOpenGLFunctions_4_5_Core>
#include <glm/glm.hpp>
#include <string>
#include <unordered_map>
#include <vector>

namespace diaphane::render {

class ShaderProgram {
 public:
  ShaderProgram(QOpenGLFunctions_4_5_Core& gl, const std::string& vertexName,
                const std::string& fragmentName, const std::vector<std::string>& defines = {});
  // A compute program.
  ShaderProgram(QOpenGLFunctions_4_5_Core& gl, const std::string& computeName,
                const std::vector<std::string>& defines = {});
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const { gl_.glUseProgram(program_); }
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
  GLuint compile(GLenum stage, const std::string& name, const std::vector<std::string>& defines);
  void link(const std::vector<GLuint>& shaders, const std::string& what);
  GLint location(const char* name);

  QOpenGLFunctions_4_5_Core& gl_;
  GLuint program_ = 0;
  std::unordered_map<std::string, GLint> locations_;
};

}  // namespace diaphane::render
