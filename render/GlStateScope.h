#pragma once
// Saves the GL state the renderer's passes change and puts it back when it goes out of scope, so
// that whoever shares the context (another renderer, Qt's own painting, an overlay) finds it as
// it left it. Covered: depth test, function, mask and clear value; face culling; blending;
// polygon offset; the bound program, vertex array, draw and read framebuffers and viewport; the
// image units, shader storage bindings and texture units of ShaderBindings; the pixel pack and
// unpack alignment.
#include <QOpenGLFunctions_4_5_Core>
#include <array>

namespace diaphane::render {

class GlStateScope {
 public:
  explicit GlStateScope(QOpenGLFunctions_4_5_Core& gl);
  ~GlStateScope();
  GlStateScope(const GlStateScope&) = delete;
  GlStateScope& operator=(const GlStateScope&) = delete;

  static constexpr int kImageUnits = 4;
  static constexpr int kStorageBindings = 6;
  static constexpr int kTextureUnits = 4;

 private:
  struct ImageUnit {
    GLint texture = 0;
    GLint level = 0;
    GLboolean layered = GL_FALSE;
    GLint layer = 0;
    GLint access = GL_READ_ONLY;
    GLint format = GL_R8;
  };
  struct StorageBinding {
    GLint buffer = 0;
    GLint64 offset = 0;
    GLint64 size = 0;
  };
  struct TextureUnit {
    GLint texture1d = 0;
    GLint texture2d = 0;
    GLint texture3d = 0;
  };

  void saveFixedFunction();
  void saveBindings();
  void restoreFixedFunction();
  void restoreBindings();
  void setEnabled(GLenum capability, GLboolean enabled);

  QOpenGLFunctions_4_5_Core& gl_;
  GLboolean depthTest_ = GL_FALSE;
  GLboolean cullFace_ = GL_FALSE;
  GLboolean blend_ = GL_FALSE;
  GLboolean polygonOffsetFill_ = GL_FALSE;
  GLint depthFunc_ = GL_LESS;
  GLboolean depthMask_ = GL_TRUE;
  GLdouble clearDepth_ = 1.0;
  GLfloat polygonOffsetFactor_ = 0.0F;
  GLfloat polygonOffsetUnits_ = 0.0F;
  GLint program_ = 0;
  GLint vertexArray_ = 0;
  GLint drawFramebuffer_ = 0;
  GLint readFramebuffer_ = 0;
  std::array<GLint, 4> viewport_{};
  GLint packAlignment_ = 4;
  GLint unpackAlignment_ = 4;
  GLint activeTexture_ = GL_TEXTURE0;
  GLint genericStorageBuffer_ = 0;
  std::array<ImageUnit, kImageUnits> images_{};
  std::array<StorageBinding, kStorageBindings> storage_{};
  std::array<TextureUnit, kTextureUnits> textures_{};
};

}  // namespace diaphane::render
