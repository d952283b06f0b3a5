#include "render/GpuMemoryCheck.h"

namespace diaphane::render {

bool GpuMemoryCheck::succeeded(GpuResource resource, std::uint64_t bytes) {
  bool outOfMemory = simulatedLimit_ > 0 && bytes > simulatedLimit_;
  for (GLenum error = gl_.glGetError(); error != GL_NO_ERROR; error = gl_.glGetError()) {
    if (error == GL_OUT_OF_MEMORY)
      outOfMemory = true;
    else
      ++otherErrors_;
  }
  if (outOfMemory) latestFailure_ = GpuAllocationFailure{resource, bytes};
  return !outOfMemory;
}

void GpuMemoryCheck::discardPendingErrors() {
  while (gl_.glGetError() != GL_NO_ERROR) {}
}

unsigned GpuMemoryCheck::takeOtherErrors() {
  const unsigned errors = otherErrors_;
  otherErrors_ = 0;
  return errors;
}

}  // namespace diaphane::render
