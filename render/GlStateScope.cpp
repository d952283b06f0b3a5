#include "render/GlStateScope.h"

namespace diaphane::render {

GlStateScope::GlStateScope(QOpenGLFunctions_4_5_Core& gl) : gl_(gl) {
  saveFixedFunction();
  saveBindings();
}

GlStateScope::~GlStateScope() {
  restoreBindings();
  restoreFixedFunction();
}

void GlStateScope::saveFixedFunction() {
  depthTest_ = gl_.glIsEnabled(GL_DEPTH_TEST);
  cullFace_ = gl_.glIsEnabled(GL_CULL_FACE);
  blend_ = gl_.glIsEnabled(GL_BLEND);
  polygonOffsetFill_ = gl_.glIsEnabled(GL_POLYGON_OFFSET_FILL);
  gl_.glGetIntegerv(GL_DEPTH_FUNC, &depthFunc_);
  gl_.glGetBooleanv(GL_DEPTH_WRITEMASK, &depthMask_);
  gl_.glGetDoublev(GL_DEPTH_CLEAR_VALUE, &clearDepth_);
  gl_.glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &polygonOffsetFactor_);
  gl_.glGetFloatv(GL_POLYGON_OFFSET_UNITS, &polygonOffsetUnits_);
  gl_.glGetIntegerv(GL_VIEWPORT, viewport_.data());
  gl_.glGetIntegerv(GL_PACK_ALIGNMENT, &packAlignment_);
  gl_.glGetIntegerv(GL_UNPACK_ALIGNMENT, &unpackAlignment_);
}

void GlStateScope::saveBindings() {
  gl_.glGetIntegerv(GL_CURRENT_PROGRAM, &program_);
  gl_.glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vertexArray_);
  gl_.glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawFramebuffer_);
  gl_.glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readFramebuffer_);
  gl_.glGetIntegerv(GL_SHADER_STORAGE_BUFFER_BINDING, &genericStorageBuffer_);
  for (GLuint unit = 0; unit < kImageUnits; ++unit) {
    ImageUnit& image = images_[unit];
    gl_.glGetIntegeri_v(GL_IMAGE_BINDING_NAME, unit, &image.texture);
    gl_.glGetIntegeri_v(GL_IMAGE_BINDING_LEVEL, unit, &image.level);
    gl_.glGetBooleani_v(GL_IMAGE_BINDING_LAYERED, unit, &image.layered);
    gl_.glGetIntegeri_v(GL_IMAGE_BINDING_LAYER, unit, &image.layer);
    gl_.glGetIntegeri_v(GL_IMAGE_BINDING_ACCESS, unit, &image.access);
    gl_.glGetIntegeri_v(GL_IMAGE_BINDING_FORMAT, unit, &image.format);
  }
  for (GLuint index = 0; index < kStorageBindings; ++index) {
    StorageBinding& binding = storage_[index];
    gl_.glGetIntegeri_v(GL_SHADER_STORAGE_BUFFER_BINDING, index, &binding.buffer);
    gl_.glGetInteger64i_v(GL_SHADER_STORAGE_BUFFER_START, index, &binding.offset);
    gl_.glGetInteger64i_v(GL_SHADER_STORAGE_BUFFER_SIZE, index, &binding.size);
  }
  gl_.glGetIntegerv(GL_ACTIVE_TEXTURE, &activeTexture_);
  for (GLuint unit = 0; unit < kTextureUnits; ++unit) {
    gl_.glActiveTexture(GL_TEXTURE0 + unit);
    gl_.glGetIntegerv(GL_TEXTURE_BINDING_1D, &textures_[unit].texture1d);
    gl_.glGetIntegerv(GL_TEXTURE_BINDING_2D, &textures_[unit].texture2d);
    gl_.glGetIntegerv(GL_TEXTURE_BINDING_3D, &textures_[unit].texture3d);
  }
  gl_.glActiveTexture(static_cast<GLenum>(activeTexture_));
}

void GlStateScope::setEnabled(GLenum capability, GLboolean enabled) {
  if (enabled == GL_TRUE)
    gl_.glEnable(capability);
  else
    gl_.glDisable(capability);
}

void GlStateScope::restoreFixedFunction() {
  setEnabled(GL_DEPTH_TEST, depthTest_);
  setEnabled(GL_CULL_FACE, cullFace_);
  setEnabled(GL_BLEND, blend_);
  setEnabled(GL_POLYGON_OFFSET_FILL, polygonOffsetFill_);
  gl_.glDepthFunc(static_cast<GLenum>(depthFunc_));
  gl_.glDepthMask(depthMask_);
  gl_.glClearDepth(clearDepth_);
  gl_.glPolygonOffset(polygonOffsetFactor_, polygonOffsetUnits_);
  gl_.glViewport(viewport_[0], viewport_[1], viewport_[2], viewport_[3]);
  gl_.glPixelStorei(GL_PACK_ALIGNMENT, packAlignment_);
  gl_.glPixelStorei(GL_UNPACK_ALIGNMENT, unpackAlignment_);
}

void GlStateScope::restoreBindings() {
  gl_.glUseProgram(static_cast<GLuint>(program_));
  gl_.glBindVertexArray(static_cast<GLuint>(vertexArray_));
  gl_.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, static_cast<GLuint>(drawFramebuffer_));
  gl_.glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(readFramebuffer_));
  for (GLuint unit = 0; unit < kImageUnits; ++unit) {
    const ImageUnit& image = images_[unit];
    gl_.glBindImageTexture(unit, static_cast<GLuint>(image.texture), image.level, image.layered,
                           image.layer, static_cast<GLenum>(image.access),
                           static_cast<GLenum>(image.format));
  }
  for (GLuint index = 0; index < kStorageBindings; ++index) {
    const StorageBinding& binding = storage_[index];
    // A whole-buffer binding reports offset and size 0; glBindBufferRange refuses a size of 0.
    if (binding.size > 0) {
      gl_.glBindBufferRange(GL_SHADER_STORAGE_BUFFER, index, static_cast<GLuint>(binding.buffer),
                            static_cast<GLintptr>(binding.offset),
                            static_cast<GLsizeiptr>(binding.size));
    } else {
      gl_.glBindBufferBase(GL_SHADER_STORAGE_BUFFER, index, static_cast<GLuint>(binding.buffer));
    }
  }
  gl_.glBindBuffer(GL_SHADER_STORAGE_BUFFER, static_cast<GLuint>(genericStorageBuffer_));
  for (GLuint unit = 0; unit < kTextureUnits; ++unit) {
    gl_.glActiveTexture(GL_TEXTURE0 + unit);
    gl_.glBindTexture(GL_TEXTURE_1D, static_cast<GLuint>(textures_[unit].texture1d));
    gl_.glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(textures_[unit].texture2d));
    gl_.glBindTexture(GL_TEXTURE_3D, static_cast<GLuint>(textures_[unit].texture3d));
  }
  gl_.glActiveTexture(static_cast<GLenum>(activeTexture_));
}

}  // namespace diaphane::render
