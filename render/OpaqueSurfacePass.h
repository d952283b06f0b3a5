#pragma once
// Pass 1 when every drawn segment is opaque (RendererSettings::skipListsForOpaqueMeshes): the
// nearest fragment per pixel is all the resolve needs, and the depth test finds it without a
// list. It is kept as (colour, t) in the frame targets' rg32ui surfaces image. Drawn in pieces
// like the list pass (`advance`); the result is the same however it is cut.
#include <QOpenGLFunctions_4_5_Core>
#include <vector>

#include "model/PieceSizer.h"
#include "render/PassContext.h"
#include "render/ShaderProgram.h"
#include "render/TriangleCursor.h"

namespace diaphane::render {

class OpaqueSurfacePass {
 public:
  explicit OpaqueSurfacePass(QOpenGLFunctions_4_5_Core& gl);

  // Clears the surfaces and starts drawing `drawn`.
  void begin(const PassContext& pass, std::vector<std::size_t> drawn);
  // Draws on for about `sliceMs` (infinite: to the end); true once every segment is drawn.
  bool advance(const PassContext& pass, double sliceMs);
  [[nodiscard]] double progress() const;

 private:
  void setUp(const PassContext& pass);

  QOpenGLFunctions_4_5_Core& gl_;
  ShaderProgram program_;  // fragments.frag with OPAQUE_SURFACES
  PieceSizer triangles_{4096};
  std::vector<std::size_t> drawn_;
  TriangleCursor cursor_;
  std::uint64_t total_ = 0;
  std::uint64_t done_ = 0;
};

}  // namespace diaphane::render
