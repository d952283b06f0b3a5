#pragma once
// An owned OpenGL object name: created by `create`, deleted with its kind's glDelete* when the
// handle is destroyed, reset or assigned over, so that no owner deletes names by hand. Move-only.
// The functions must stay valid (the context current) for the handle's whole life.
#include <QOpenGLFunctions_4_5_Core>
#include <utility>

namespace diaphane::render {

enum class GlObjectKind { Buffer, Texture, Query, Program, VertexArray, Framebuffer };

template <GlObjectKind Kind>
class GlObject {
 public:
  GlObject() = default;
  ~GlObject() { reset(); }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;
  GlObject(GlObject&& other) noexcept : gl_(other.gl_), name_(std::exchange(other.name_, 0U)) {}
  GlObject& operator=(GlObject&& other) noexcept {
    if (this != &other) {
      reset();
      gl_ = other.gl_;
      name_ = std::exchange(other.name_, 0U);
    }
    return *this;
  }

  // A new object. `target` is the texture target (GL_TEXTURE_2D, ...) or the query type
  // (GL_TIMESTAMP, ...); the other kinds take none.
  [[nodiscard]] static GlObject create(QOpenGLFunctions_4_5_Core& gl, GLenum target = 0) {
    GlObject object;
    object.gl_ = &gl;
    if constexpr (Kind == GlObjectKind::Buffer) gl.glCreateBuffers(1, &object.name_);
    if constexpr (Kind == GlObjectKind::Texture) gl.glCreateTextures(target, 1, &object.name_);
    if constexpr (Kind == GlObjectKind::Query) gl.glCreateQueries(target, 1, &object.name_);
    if constexpr (Kind == GlObjectKind::Program) object.name_ = gl.glCreateProgram();
    if constexpr (Kind == GlObjectKind::VertexArray) gl.glCreateVertexArrays(1, &object.name_);
    if constexpr (Kind == GlObjectKind::Framebuffer) gl.glCreateFramebuffers(1, &object.name_);
    return object;
  }

  [[nodiscard]] GLuint id() const { return name_; }
  [[nodiscard]] explicit operator bool() const { return name_ != 0U; }

  void reset() {
    if (name_ == 0U) return;
    if constexpr (Kind == GlObjectKind::Buffer) gl_->glDeleteBuffers(1, &name_);
    if constexpr (Kind == GlObjectKind::Texture) gl_->glDeleteTextures(1, &name_);
    if constexpr (Kind == GlObjectKind::Query) gl_->glDeleteQueries(1, &name_);
    if constexpr (Kind == GlObjectKind::Program) gl_->glDeleteProgram(name_);
    if constexpr (Kind == GlObjectKind::VertexArray) gl_->glDeleteVertexArrays(1, &name_);
    if constexpr (Kind == GlObjectKind::Framebuffer) gl_->glDeleteFramebuffers(1, &name_);
    name_ = 0U;
  }

 private:
  QOpenGLFunctions_4_5_Core* gl_ = nullptr;
  GLuint name_ = 0U;
};

using GlBuffer = GlObject<GlObjectKind::Buffer>;
using GlTexture = GlObject<GlObjectKind::Texture>;
using GlQuery = GlObject<GlObjectKind::Query>;
using GlProgram = GlObject<GlObjectKind::Program>;
using GlVertexArray = GlObject<GlObjectKind::VertexArray>;
using GlFramebuffer = GlObject<GlObjectKind::Framebuffer>;

}  // namespace diaphane::render
