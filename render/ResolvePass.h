#pragma once
// Pass 2 of a frame: one compute invocation per pixel sorts the pixel's fragments, clips its
// ray to the volume box and the ROI, and marches the volume front to back, compositing each
// fragment exactly at its depth (resolve.comp); the RGBA8 result is then copied to the target.
// The depth-complexity mode stores each pixel's fragment count instead, and `present` colours
// it on the heat scale. The resolve is compiled per variant (the paper's Algorithm 2 for the
// benchmark, the local sort size) on first use. A frame is resolved in pieces of tiles
// (`advance`), each within a slice of time, so that it can be spread over turns of the event
// loop.
#include <QOpenGLFunctions_4_5_Core>
#include <cstdint>
#include <glm/glm.hpp>
#include <map>
#include <memory>

#include "model/PieceSizer.h"
#include "model/VisualState.h"
#include "render/GlObject.h"
#include "render/ResolveTiles.h"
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
    // Variants of their own rather than uniforms: llvmpipe runs both sides of a branch on a
    // uniform under a mask, so the usual march would pay for pre-integration's pieces and for
    // the six fetches of the gradient (docs/rendering.md, "Variants, not uniforms").
    bool preintegrated = false;
    bool gradientShading = false;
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

  // What the resolve reads; it must stay as it is while a frame is resolved.
  struct Sources {
    const GpuScene& scene;
    const ClassificationTable& table;
    const NodeBuffer& nodes;
    const FrameTargets& targets;
  };

  explicit ResolvePass(QOpenGLFunctions_4_5_Core& gl);

  // Starts resolving a frame into the frame targets' `resolved` image (compiling the variant on
  // its first use).
  void begin(const Inputs& inputs);
  // Resolves on for about `sliceMs` (infinite: to the end, in one dispatch), at least one tile
  // (ResolveTiles); true once every pixel is resolved. Each pixel is resolved alone, so the
  // pieces give the image one dispatch gives.
  bool advance(const RenderFrame& frame, const Sources& sources, PassTimestamps& timestamps,
               double sliceMs);
  [[nodiscard]] double progress() const;
  // Copies the resolved image to `framebuffer`; the depth-complexity mode then draws its heat
  // map from the per-pixel counts over it. Also what a reused frame shows.
  void present(const VisualState& state, const FrameTargets& targets, GLuint framebuffer,
               glm::ivec2 size);
  [[nodiscard]] ListFigures readListFigures();

 private:
  ShaderProgram& program(Variant variant);
  void setSceneUniforms(ShaderProgram& program, const GpuScene& scene);
  void setInputUniforms(ShaderProgram& program, const RenderFrame& frame, const Inputs& inputs);
  void bindResources(const Sources& sources);
  void dispatch(ShaderProgram& resolve, const ResolveTiles::Tile& tile);

  QOpenGLFunctions_4_5_Core& gl_;
  std::map<Variant, std::unique_ptr<ShaderProgram>> programs_;
  ShaderProgram heatProgram_;
  GlBuffer listFigures_;
  GlVertexArray emptyVertexArray_;
  PieceSizer tiles_{2};
  Inputs inputs_;               // of the frame being resolved
  std::uint64_t resolved_ = 0;  // tiles
  std::uint64_t total_ = 0;
};

}  // namespace diaphane::render
