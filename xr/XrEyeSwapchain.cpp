#include "xr/XrEyeSwapchain.h"

#define XR_USE_GRAPHICS_API_OPENGL
#include <openxr/openxr_platform.h>

#include "xr/XrFailure.h"

#include "xr/XrStruct.h"

namespace diaphane::xr {

XrEyeSwapchain::XrEyeSwapchain(QOpenGLFunctions_4_5_Core& gl, XrSession session,
                               std::int64_t format, glm::ivec2 size)
    : gl_(gl), size_(size) {
  auto info = xrStruct<XrSwapchainCreateInfo>(XR_TYPE_SWAPCHAIN_CREATE_INFO);
  info.usageFlags = XR_SWAPCHAIN_USAGE_COLOR_ATTACHMENT_BIT | XR_SWAPCHAIN_USAGE_TRANSFER_DST_BIT;
  info.format = format;
  info.sampleCount = 1;
  info.width = static_cast<std::uint32_t>(size.x);
  info.height = static_cast<std::uint32_t>(size.y);
  info.faceCount = 1;
  info.arraySize = 1;
  info.mipCount = 1;
  XrFailure::check(xrCreateSwapchain(session, &info, &swapchain_), "xrCreateSwapchain");
  std::uint32_t count = 0;
  XrFailure::check(xrEnumerateSwapchainImages(swapchain_, 0, &count, nullptr),
                   "xrEnumerateSwapchainImages");
  std::vector<XrSwapchainImageOpenGLKHR> images(
      count, xrStruct<XrSwapchainImageOpenGLKHR>(XR_TYPE_SWAPCHAIN_IMAGE_OPENGL_KHR));
  XrFailure::check(
      xrEnumerateSwapchainImages(swapchain_, count, &count,
                                 reinterpret_cast<XrSwapchainImageBaseHeader*>(images.data())),
      "xrEnumerateSwapchainImages");
  for (const XrSwapchainImageOpenGLKHR& image : images) {
    framebuffers_.push_back(render::GlFramebuffer::create(gl_));
    gl_.glNamedFramebufferTexture(framebuffers_.back().id(), GL_COLOR_ATTACHMENT0, image.image, 0);
  }
}

XrEyeSwapchain::~XrEyeSwapchain() {
  framebuffers_.clear();  // before the images they are attached to
  if (swapchain_ != XR_NULL_HANDLE) xrDestroySwapchain(swapchain_);
}

void XrEyeSwapchain::submit(GLuint source) {
  std::uint32_t index = 0;
  const auto acquire = xrStruct<XrSwapchainImageAcquireInfo>(XR_TYPE_SWAPCHAIN_IMAGE_ACQUIRE_INFO);
  XrFailure::check(xrAcquireSwapchainImage(swapchain_, &acquire, &index),
                   "xrAcquireSwapchainImage");
  auto wait = xrStruct<XrSwapchainImageWaitInfo>(XR_TYPE_SWAPCHAIN_IMAGE_WAIT_INFO);
  wait.timeout = XR_INFINITE_DURATION;
  XrFailure::check(xrWaitSwapchainImage(swapchain_, &wait), "xrWaitSwapchainImage");
  // Values are copied as they are: an sRGB image then holds the bytes the desktop shows. A
  // waited image is handed back even when its index is wrong, so the swapchain stays usable.
  const bool known = index < framebuffers_.size();
  if (known) {
    gl_.glBlitNamedFramebuffer(source, framebuffers_[index].id(), 0, 0, size_.x, size_.y, 0, 0,
                               size_.x, size_.y, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  const auto release = xrStruct<XrSwapchainImageReleaseInfo>(XR_TYPE_SWAPCHAIN_IMAGE_RELEASE_INFO);
  XrFailure::check(xrReleaseSwapchainImage(swapchain_, &release), "xrReleaseSwapchainImage");
  if (!known) throw XrFailure("xrAcquireSwapchainImage: image index out of range");
}

}  // namespace diaphane::xr
