#pragma once
// The frame HybridRenderer is rendering in pieces (beginFrame, advanceFrame): its own copy of
// what it draws, so that the caller's state may change meanwhile, and how far it has got.
#include <QOpenGLFunctions_4_5_Core>
#include <cstddef>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

#include "model/VisualState.h"
#include "render/ListCache.h"
#include "render/RenderFrame.h"

namespace diaphane::render {

struct PendingFrame {
  enum class Stage { Meshes, Resolve, Present, Done };

  PendingFrame(const VisualState& shown, const glm::dmat4& viewMatrix,
               const glm::dmat4& projectionMatrix, GLuint target, glm::ivec2 targetSize)
      : state(shown),
        view(viewMatrix),
        projection(projectionMatrix),
        framebuffer(target),
        frame{state,
              targetSize,
              glm::mat4(projectionMatrix * viewMatrix),
              glm::mat4(glm::inverse(projectionMatrix * viewMatrix)),
              shown.renderMode != RenderMode::DepthComplexity,
              {}} {}
  // `frame` refers to this frame's own `state`: a copy would refer to the original's.
  PendingFrame(const PendingFrame&) = delete;
  PendingFrame& operator=(const PendingFrame&) = delete;

  VisualState state;
  glm::dmat4 view;
  glm::dmat4 projection;
  GLuint framebuffer;
  RenderFrame frame;  // refers to `state`
  std::vector<std::size_t> drawn;
  bool opaqueSurfaces = false;  // OpaqueSurfacePass instead of lists
  bool useLists = false;
  bool meshPassRuns = false;                  // this frame draws the meshes (kept lists do not)
  std::optional<ListCache::Inputs> building;  // the inputs of the mesh pass being drawn
  ListCache* buildingInto = nullptr;          // the cache that keeps its result
  Stage stage = Stage::Meshes;
};

}  // namespace diaphane::render
