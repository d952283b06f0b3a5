#pragma once
// The offscreen GL 4.5 context of a GL test that owns one (rather than a GlRenderHarness), made
// current: what each such test's initTestCase needs before it can skip or run.
#include <QOpenGLFunctions_4_5_Core>
#include <memory>
#include <string>

#include "render/OffscreenGlContext.h"

namespace diaphane::test {

// Fills `context` and `gl`; returns why there is no usable context, or "" when there is one.
inline std::string openTestGlContext(std::unique_ptr<render::OffscreenGlContext>& context,
                                     QOpenGLFunctions_4_5_Core*& gl) {
  context = std::make_unique<render::OffscreenGlContext>();
  if (!context->isValid() || !context->makeCurrent())
    return "no usable GL 4.5: " + context->error();
  gl = context->functions();
  return gl != nullptr ? "" : "no usable GL 4.5: no 4.5 core functions";
}

}  // namespace diaphane::test
