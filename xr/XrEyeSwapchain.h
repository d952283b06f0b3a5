#pragma once
// One eye's swapchain: the runtime's GL textures, each with a framebuffer to blit into. The eye
// is rendered into a frame of the session's own, copied into the next image and handed back, so
// the session keeps the frame for the desktop mirror without reading the runtime's image.
#include <openxr/openxr.h>
#include <QOpenGLFunctions_4_5_Core>
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

#include "render/GlObject.h"

namespace diaphane::xr {

class XrEyeSwapchain {
 public:
  // Throws XrFailure.
  XrEyeSwapchain(QOpenGLFunctions_4_5_Core& gl, XrSession session, std::int64_t format,
                 glm::ivec2 size);
  ~XrEyeSwapchain();  // destroys the swapchain; the framebuffers go with their handles
  XrEyeSwapchain(const XrEyeSwapchain&) = delete;
  XrEyeSwapchain& operator=(const XrEyeSwapchain&) = delete;

  // Acquires the next image, copies `source` (a framebuffer of size()) into it, releases it.
  void submit(GLuint source);
  [[nodiscard]] XrSwapchain handle() const { return swapchain_; }
  [[nodiscard]] glm::ivec2 size() const { return size_; }

 private:
  QOpenGLFunctions_4_5_Core& gl_;
  XrSwapchain swapchain_ = XR_NULL_HANDLE;
  glm::ivec2 size_;
  std::vector<render::GlFramebuffer> framebuffers_;
};

}  // namespace diaphane::xr
