#pragma once
// The hybrid renderer: exact per-pixel linked-list OIT for the meshes, composited with direct
// volume rendering of the image in one resolve pass (the corrected algorithm of DESIGN.md; the
// rules both it and the CPU reference follow are in docs/rendering.md).
//
// Protocol of a frame, `render(state, view, projection, framebuffer, size)`:
//  1. opaque depth pre-pass: segments at opacity 1 fill a depth buffer;
//  2. list pass: every fragment of every drawn segment in front of that depth is appended to its
//     pixel's list (heads: r32ui image; nodes: SSBO chunks; an atomically incremented counter);
//  3. the counter is read back: when it passed the capacity the node buffer grows to fit and the
//     same frame is rendered again before it is shown; past the node budget, whole segments are
//     left out in a documented order and statistics().fallbackActive says so;
//  4. resolve: one compute pass sorts each list and marches the volume, compositing each
//     fragment exactly at its depth; the depth-complexity mode colours the counts instead.
// Passes a scene does not need are skipped (no lists without drawn meshes, no march without a
// volume). It needs a current OpenGL 4.5 core context for its whole life.
#include <QOpenGLFunctions_4_5_Core>
#include <array>
#include <glm/glm.hpp>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "FrameStatistics.h"
#include "GlLimits.h"
#include "GpuAllocationFailure.h"
#include "RendererSettings.h"
#include "VolumeResampling.h"
#include "VolumeTextureLimits.h"
#include "model/Case.h"

namespace diaphane::render {

class GpuMemoryCheck;
class GpuScene;
class NodeBuffer;
class ShaderProgram;

class HybridRenderer {
 public:
  // Throws std::runtime_error when the context lacks what the renderer needs.
  HybridRenderer();
  ~HybridRenderer();
  HybridRenderer(const HybridRenderer&) = delete;
  HybridRenderer& operator=(const HybridRenderer&) = delete;

  // Uploads the volume and the meshes; false (see sceneError) when the volume cannot be shown.
  // The renderer keeps a pointer, to upload again when the volume limits of the settings change:
  // the case must outlive the renderer or be replaced first.
  bool setCase(const Case& shownCase);
  void setSettings(const RendererSettings& settings);
  [[nodiscard]] const RendererSettings& settings() const { return settings_; }

  void render(const VisualState& state, const glm::dmat4& view, const glm::dmat4& projection,
              GLuint framebuffer, glm::ivec2 size);

  [[nodiscard]] const FrameStatistics& statistics() const { return statistics_; }
  [[nodiscard]] const std::string& sceneError() const;
  // Set while the volume is shown resampled to fit the GPU's limits (RendererSettings).
  [[nodiscard]] const std::optional<VolumeResampling>& volumeResampling() const;
  // The latest allocation the GPU refused since the case was set (see FrameStatistics).
  [[nodiscard]] const std::optional<GpuAllocationFailure>& gpuMemoryFailure() const;
  // Whether the context reports a reset (glGetGraphicsResetStatus): every GL object of this
  // renderer is then gone, and its owner must build a new renderer in a working context.
  [[nodiscard]] bool contextWasReset();
  [[nodiscard]] const GlLimits& limits() const { return limits_; }
  // The ray step in millimetres the next frame will use.
  [[nodiscard]] double stepMm() const;

 private:
  struct Frame;

  void queryLimits();
  [[nodiscard]] bool ensureFrameTargets(glm::ivec2 size);
  void releaseFrameTargets();
  void recreateTexture(GLuint& texture, GLenum format, glm::ivec2 size);
  void resizeNodes(std::uint64_t nodes);
  [[nodiscard]] VolumeTextureLimits volumeLimits() const;
  void clearTarget(const VisualState& state, GLuint framebuffer);
  void noteSceneState();
  void recreateFramebuffer(GLuint& framebuffer, GLuint color, GLuint depth);
  void updateClassification(const VisualState& state);
  struct ResolveVariant;
  ShaderProgram& resolveProgram(ResolveVariant variant);
  [[nodiscard]] int localSortCapacity() const;
  void applyLutUniforms(ShaderProgram& program) const;
  [[nodiscard]] std::vector<std::size_t> drawnSegments(const VisualState& state) const;
  [[nodiscard]] bool clipsAway(const RegionOfInterest& roi, const Bounds& bounds) const;
  void setCommonUniforms(const Frame& frame);
  void buildLists(const Frame& frame, std::vector<std::size_t> drawn);
  struct ListInputs;
  [[nodiscard]] ListInputs listInputs(const Frame& frame, const std::vector<std::size_t>& drawn) const;
  // Builds the lists, or keeps the last ones when their inputs are the same; true when it ran
  // the list pass.
  bool provideLists(const Frame& frame, const std::vector<std::size_t>& drawn);
  void runListPass(const Frame& frame, const std::vector<std::size_t>& drawn, bool depthPrePass);
  [[nodiscard]] std::vector<std::uint64_t> countPerSegment(const Frame& frame,
                                                           const std::vector<std::size_t>& drawn);
  std::vector<std::size_t> leaveOutUntilFits(const Frame& frame, std::vector<std::size_t> drawn,
                                             std::uint64_t budgetNodes);
  void drawSegment(std::size_t segment);
  void resolve(const Frame& frame, GLuint framebuffer, bool useLists, bool opaqueSurfaces);
  [[nodiscard]] bool drawsOpaqueSurfacesOnly(const Frame& frame, const std::vector<std::size_t>& drawn) const;
  void drawOpaqueSurfaces(const Frame& frame, const std::vector<std::size_t>& drawn);
  void collectStatistics(bool listsRan);
  [[nodiscard]] bool canReuse(const VisualState& state, const glm::dmat4& view, const glm::dmat4& projection,
                              glm::ivec2 size) const;
  void presentResolved(const VisualState& state, GLuint framebuffer, glm::ivec2 size);
  [[nodiscard]] std::uint64_t budgetNodes() const;

  QOpenGLFunctions_4_5_Core* gl_ = nullptr;
  GlLimits limits_;
  const Case* case_ = nullptr;
  std::unique_ptr<GpuMemoryCheck> memory_;
  // After the GPU refused a node buffer, the most nodes asked for until the next case.
  std::optional<std::uint64_t> refusedNodeLimit_;
  RendererSettings settings_;
  FrameStatistics statistics_;
  std::unique_ptr<GpuScene> scene_;
  std::unique_ptr<NodeBuffer> nodes_;
  std::unique_ptr<ShaderProgram> depthProgram_;
  std::unique_ptr<ShaderProgram> fragmentsProgram_;
  std::unique_ptr<ShaderProgram> surfacesProgram_;  // fragments.frag with OPAQUE_SURFACES
  // The resolve, compiled per variant on first use.
  struct ResolveVariant {
    bool paper = false;
    int localSortCapacity = 64;
    auto operator<=>(const ResolveVariant&) const = default;
  };
  std::map<ResolveVariant, std::unique_ptr<ShaderProgram>> resolvePrograms_;
  struct LutUniforms {
    float firstHu;
    float spacingHu;
    int entries;
    bool clamps;
    float unitDistanceMm;
  };
  std::optional<LutUniforms> lutUniforms_;  // of the current table, for programs compiled later

  std::unique_ptr<ShaderProgram> heatProgram_;
  glm::ivec2 targetSize_{0};
  GLuint heads_ = 0;
  GLuint counts_ = 0;
  GLuint depth_ = 0;
  GLuint depthFramebuffer_ = 0;
  GLuint headsFramebuffer_ = 0;
  GLuint surfaces_ = 0;             // RG32UI (colour, t) of the nearest opaque fragment
  GLuint surfacesFramebuffer_ = 0;
  GLuint resolved_ = 0;             // the resolve's RGBA8 output, blitted to the target
  GLuint resolvedFramebuffer_ = 0;
  GLuint lut_ = 0;
  GLuint listStatistics_ = 0;
  GLuint emptyVertexArray_ = 0;
  std::array<GLuint, 5> timers_{};  // timestamps around the passes
  bool lutTransparent_ = false;  // every entry of the compositing table has alpha 0
  // The inputs of the last frame rendered, for reuseUnchangedFrames; reset by setCase.
  struct LastFrame {
    VisualState state;
    glm::dmat4 view{1.0};
    glm::dmat4 projection{1.0};
    glm::ivec2 size{0};
    RendererSettings settings;
  };
  std::optional<LastFrame> lastFrame_;
  // What the fragment lists in the node buffer were built from, for reuseUnchangedLists, and
  // the figures of that build; reset whenever the lists may no longer be there.
  struct ListInputs {
    glm::mat4 viewProjection{1.0F};
    glm::ivec2 size{0};
    std::vector<std::size_t> drawn;
    std::vector<glm::vec4> colors;  // of the drawn segments, with their opacities
    bool depthPrePass = false;
    bool clipMeshes = false;
    RegionOfInterest roi;  // only when clipMeshes
    std::uint64_t nodeBudgetBytes = 0;
    std::uint64_t maxChunkBytes = 0;
    bool operator==(const ListInputs&) const = default;
  };
  struct KeptLists {
    ListInputs inputs;
    FrameStatistics statistics;
  };
  std::optional<KeptLists> keptLists_;
  std::uint64_t lutBytes_ = 0;
  std::optional<VisualState> lutState_;  // what the classification table was built from
  std::uint64_t previousFragments_ = 0;
  std::vector<float> segmentOpacity_;
  std::vector<glm::vec3> segmentColor_;
};

}  // namespace diaphane::render
