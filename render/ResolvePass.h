#pragma once
// Pass 2 of a frame: one compute invocation per pixel sorts the pixel's fragments, clips its
// ray to the volume box and the ROI, and marches the volume front to back, compositing each
// fragment exactly at its depth (resolve.comp); the RGBA8 result is then copied to the target.
// The depth-complexity mode stores each pixel's fragment count instead, and `present` colours
// it on the heat scale. The resolve is compiled per variant (the paper's Algorithm 2 for the
// benchmark, the local sort size) on first use.
#include <QOpenGLFunctions_4_5_Core>
#include <cstdint>
#include <glm/glm.hpp>
#include <map>
#include <memory>

#include "model/VisualState.h"
#include "render/GlObject.h"
#include "render/ShaderProgram.h"

namespace diaphane::render {

class ClassificationTable;
class FrameTargets;
class GpuScene;
class NodeBuffer;
class PassTimestamps;
struct RenderFrame;

class ResolvePass {
 public:
  // The resolve's local sort size unless the settings choose one (fraglist.glsl, LOCAL_CAPACITY).
  static constexpr int kDefaultLocalSort = 64;

  struct Variant {
    bool paper = false;
    int localSortCapacity = kDefaultLocalSort;
    auto operator<=>(const Variant&) const = default;
  };
  struct Inputs {
    Variant variant;
    bool useLists = false;        // read the fragment lists
    bool opaqueSurfaces = false;  // read the nearest opaque fragment instead of lists
    bool marchVolume = false;
    bool skipEmptyBricks = false;
    float stepMm = 1.0F;
    bool jitter = true;
    std::uint32_t jitterSeed = 0;
    bool earlyStop = true;
  };
  // What the resolve gathered about the lists it read.
  struct ListFigures {
    std::uint32_t maxListLength = 0;
    std::uint32_t nonEmptyPixels = 0;
    std::uint32_t pixelsPastLayerLimit = 0;
  };

  explicit ResolvePass(QOpenGLFunctions_4_5_Core& gl);

  // Resolves into the frame targets' `resolved` image and presents it on `framebuffer`.
  void run(const RenderFrame& frame, const Inputs& inputs, const GpuScene& scene,
           const ClassificationTable& table, const NodeBuffer& nodes, const FrameTargets& targets,
           GLuint framebuffer, PassTimestamps& timestamps);
  // Copies the resolved image to `framebuffer`; the depth-complexity mode then draws its heat
  // map from the per-pixel counts over it. Also what a reused frame shows.
  void present(const VisualState& state, const FrameTargets& targets, GLuint framebuffer,
               glm::ivec2 size);
  [[nodiscard]] ListFigures readListFigures();

 private:
  ShaderProgram& program(Variant variant);
  void setSceneUniforms(ShaderProgram& program, const GpuScene& scene);
  void setInputUniforms(ShaderProgram& program, const RenderFrame& frame, const Inputs& inputs);
  void bindResources(const GpuScene& scene, const ClassificationTable& table,
                     const NodeBuffer& nodes, const FrameTargets& targets);

  QOpenGLFunctions_4_5_Core& gl_;
  std::map<Variant, std::unique_ptr<ShaderProgram>> programs_;
  ShaderProgram heatProgram_;
  GlBuffer listFigures_;
  GlVertexArray emptyVertexArray_;
};

}  // namespace diaphane::render
