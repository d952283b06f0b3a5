// The renderer shares its context politely: the GL state a frame changes is put back when the
// frame ends (render/GlStateScope), in every mode, for a reused frame and for a stereo pair; and
// two renderers drawing different cases into one context give each the images it gives alone.
#include <QtTest>
#include <array>
#include <memory>
#include <vector>

#include "GlRenderHarness.h"
#include "SyntheticScenes.h"
#include "TestGlContext.h"
#include "model/StereoRig.h"
#include "render/GlObject.h"
#include "render/HybridRenderer.h"
#include "render/OffscreenFramebuffer.h"
#include "render/OffscreenGlContext.h"
#include "render/StereoCompositor.h"

using namespace diaphane;
using render::GlBuffer;
using render::GlFramebuffer;
using render::GlProgram;
using render::GlTexture;
using render::GlVertexArray;

namespace {

constexpr glm::ivec2 kSize{64, 48};

// The state GlStateScope covers, as plain numbers, so that two readings compare with ==.
std::vector<GLint64> readState(QOpenGLFunctions_4_5_Core& gl) {
  std::vector<GLint64> state;
  for (const GLenum capability : std::initializer_list<GLenum>{GL_DEPTH_TEST, GL_CULL_FACE,
                                                               GL_BLEND, GL_POLYGON_OFFSET_FILL}) {
    state.push_back(gl.glIsEnabled(capability));
  }
  for (const GLenum name : std::initializer_list<GLenum>{
           GL_DEPTH_FUNC, GL_DEPTH_WRITEMASK, GL_CURRENT_PROGRAM, GL_VERTEX_ARRAY_BINDING,
           GL_DRAW_FRAMEBUFFER_BINDING, GL_READ_FRAMEBUFFER_BINDING, GL_PACK_ALIGNMENT,
           GL_UNPACK_ALIGNMENT, GL_ACTIVE_TEXTURE, GL_SHADER_STORAGE_BUFFER_BINDING}) {
    GLint value = 0;
    gl.glGetIntegerv(name, &value);
    state.push_back(value);
  }
  GLfloat offset[2] = {0.0F, 0.0F};
  gl.glGetFloatv(GL_POLYGON_OFFSET_FACTOR, &offset[0]);
  gl.glGetFloatv(GL_POLYGON_OFFSET_UNITS, &offset[1]);
  state.push_back(static_cast<GLint64>(offset[0] * 1000.0F));
  state.push_back(static_cast<GLint64>(offset[1] * 1000.0F));
  GLdouble clearDepth = 0.0;
  gl.glGetDoublev(GL_DEPTH_CLEAR_VALUE, &clearDepth);
  state.push_back(static_cast<GLint64>(clearDepth * 1000.0));
  std::array<GLint, 4> viewport{};
  gl.glGetIntegerv(GL_VIEWPORT, viewport.data());
  state.insert(state.end(), viewport.begin(), viewport.end());
  for (GLuint unit = 0; unit < 4; ++unit) {
    for (const GLenum name : std::initializer_list<GLenum>{
             GL_IMAGE_BINDING_NAME, GL_IMAGE_BINDING_ACCESS, GL_IMAGE_BINDING_FORMAT}) {
      GLint value = 0;
      gl.glGetIntegeri_v(name, unit, &value);
      state.push_back(value);
    }
  }
  for (GLuint index = 0; index < 6; ++index) {
    GLint value = 0;
    gl.glGetIntegeri_v(GL_SHADER_STORAGE_BUFFER_BINDING, index, &value);
    state.push_back(value);
  }
  GLint active = 0;
  gl.glGetIntegerv(GL_ACTIVE_TEXTURE, &active);
  for (GLuint unit = 0; unit < 3; ++unit) {
    gl.glActiveTexture(GL_TEXTURE0 + unit);
    for (const GLenum name : std::initializer_list<GLenum>{
             GL_TEXTURE_BINDING_1D, GL_TEXTURE_BINDING_2D, GL_TEXTURE_BINDING_3D}) {
      GLint value = 0;
      gl.glGetIntegerv(name, &value);
      state.push_back(value);
    }
  }
  gl.glActiveTexture(static_cast<GLenum>(active));
  return state;
}

// Objects of the test's own, bound everywhere the renderer binds its own, so that a frame which
// forgot to put one back shows.
struct ForeignState {
  GlTexture texture1d;
  GlTexture texture2d;
  GlTexture texture3d;
  GlTexture image;
  GlBuffer buffer;
  GlVertexArray vertexArray;
  GlFramebuffer framebuffer;
  GlProgram program;

  explicit ForeignState(QOpenGLFunctions_4_5_Core& gl)
      : texture1d(GlTexture::create(gl, GL_TEXTURE_1D)),
        texture2d(GlTexture::create(gl, GL_TEXTURE_2D)),
        texture3d(GlTexture::create(gl, GL_TEXTURE_3D)),
        image(GlTexture::create(gl, GL_TEXTURE_2D)),
        buffer(GlBuffer::create(gl)),
        vertexArray(GlVertexArray::create(gl)),
        framebuffer(GlFramebuffer::create(gl)) {
    gl.glTextureStorage2D(image.id(), 1, GL_R32UI, 4, 4);
    gl.glNamedBufferData(buffer.id(), 256, nullptr, GL_DYNAMIC_COPY);
  }

  void bind(QOpenGLFunctions_4_5_Core& gl) const {
    gl.glEnable(GL_BLEND);
    gl.glEnable(GL_CULL_FACE);
    gl.glEnable(GL_DEPTH_TEST);
    gl.glDepthFunc(GL_GREATER);
    gl.glDepthMask(GL_FALSE);
    gl.glClearDepth(0.25);
    gl.glPolygonOffset(-2.0F, -3.0F);
    gl.glViewport(3, 5, 17, 11);
    gl.glPixelStorei(GL_PACK_ALIGNMENT, 2);
    gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 8);
    gl.glBindVertexArray(vertexArray.id());
    gl.glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer.id());
    for (GLuint unit = 0; unit < 4; ++unit) {
      gl.glBindImageTexture(unit, image.id(), 0, GL_FALSE, 0, GL_READ_ONLY, GL_R32UI);
    }
    for (GLuint index = 0; index < 6; ++index)
      gl.glBindBufferBase(GL_SHADER_STORAGE_BUFFER, index, buffer.id());
    gl.glBindBufferRange(GL_SHADER_STORAGE_BUFFER, 3, buffer.id(), 64, 128);
    for (GLuint unit = 0; unit < 3; ++unit) {
      gl.glActiveTexture(GL_TEXTURE0 + unit);
      gl.glBindTexture(GL_TEXTURE_1D, texture1d.id());
      gl.glBindTexture(GL_TEXTURE_2D, texture2d.id());
      gl.glBindTexture(GL_TEXTURE_3D, texture3d.id());
    }
    gl.glActiveTexture(GL_TEXTURE2);
  }
};

}  // namespace

class SharedContextGLTest : public QObject {
  Q_OBJECT

  std::unique_ptr<render::OffscreenGlContext> context_;
  QOpenGLFunctions_4_5_Core* gl_ = nullptr;

  std::vector<std::uint8_t> renderAlone(const Case& scene, const VisualState& state) {
    render::HybridRenderer renderer;
    renderer.setCase(scene);
    render::OffscreenFramebuffer target(*gl_, kSize);
    renderer.render(state, test::frontCamera().view(), projection(scene), target.id(), kSize);
    return target.readRgba8TopDown();
  }

  static glm::dmat4 projection(const Case& scene) {
    return test::GlRenderHarness::projectionFor(test::frontCamera(), kSize, scene);
  }

 private slots:
  void initTestCase() {
    const std::string missing = test::openTestGlContext(context_, gl_);
    if (!missing.empty()) QSKIP(missing.c_str());
  }

  void aFramePutsBackTheStateItChanged_data() {
    QTest::addColumn<int>("mode");
    QTest::addColumn<float>("opacity");
    QTest::newRow("hybrid") << static_cast<int>(RenderMode::Hybrid) << 0.5F;
    QTest::newRow("hybrid, opaque surfaces only") << static_cast<int>(RenderMode::Hybrid) << 1.0F;
    QTest::newRow("depth complexity") << static_cast<int>(RenderMode::DepthComplexity) << 0.5F;
    QTest::newRow("mip") << static_cast<int>(RenderMode::MaximumIntensity) << 0.5F;
  }
  void aFramePutsBackTheStateItChanged() {
    QFETCH(int, mode);
    QFETCH(float, opacity);
    const Case scene = test::nestedSpheres();
    VisualState state = scene.visualState;
    state.renderMode = static_cast<RenderMode>(mode);
    for (SegmentAppearance& look : state.segments) look.opacity = opacity;
    render::HybridRenderer renderer;
    renderer.setCase(scene);
    render::OffscreenFramebuffer target(*gl_, kSize);
    const ForeignState foreign(*gl_);
    foreign.bind(*gl_);
    const std::vector<GLint64> before = readState(*gl_);
    renderer.render(state, test::frontCamera().view(), projection(scene), target.id(), kSize);
    QVERIFY(!renderer.statistics().reusedPreviousFrame);
    QVERIFY2(readState(*gl_) == before, "a frame left the context's state changed");
    renderer.render(state, test::frontCamera().view(), projection(scene), target.id(), kSize);
    QVERIFY(renderer.statistics().reusedPreviousFrame);
    QVERIFY2(readState(*gl_) == before, "a reused frame left the context's state changed");
    QCOMPARE(renderer.statistics().glErrors, 0U);
    QCOMPARE(gl_->glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  }

  void aStereoPairPutsBackTheStateItChanged() {
    const Case scene = test::nestedSpheres();
    render::HybridRenderer renderer;
    renderer.setCase(scene);
    render::StereoCompositor stereo(*gl_);
    render::OffscreenFramebuffer target(*gl_, kSize);
    const ForeignState foreign(*gl_);
    foreign.bind(*gl_);
    const std::vector<GLint64> before = readState(*gl_);
    const double aspect = static_cast<double>(kSize.x) / kSize.y;
    const EyeView left =
        StereoRig::eye(test::frontCamera(), Eye::Left, 64.0, aspect, scene.sceneBounds());
    const EyeView right =
        StereoRig::eye(test::frontCamera(), Eye::Right, 64.0, aspect, scene.sceneBounds());
    for (const render::StereoMode mode :
         {render::StereoMode::Anaglyph, render::StereoMode::SideBySide}) {
      stereo.render(renderer, scene.visualState, left, right, mode, target.id(), kSize);
      QVERIFY2(readState(*gl_) == before, "a stereo pair left the context's state changed");
    }
    QCOMPARE(gl_->glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  }

  // Two renderers take turns in one context, each with its own case; a kept frame of the first
  // (the depth-complexity heat map is drawn again from its counts) still shows its own image.
  void twoRenderersInOneContextDoNotDisturbEachOther() {
    const Case spheres = test::nestedSpheres();
    const Case bars = test::crossingBars();
    VisualState heat = spheres.visualState;
    heat.renderMode = RenderMode::DepthComplexity;
    const std::vector<std::uint8_t> spheresAlone = renderAlone(spheres, heat);
    const std::vector<std::uint8_t> barsAlone = renderAlone(bars, bars.visualState);
    QVERIFY(spheresAlone != barsAlone);

    render::HybridRenderer first;
    render::HybridRenderer second;
    first.setCase(spheres);
    second.setCase(bars);
    render::OffscreenFramebuffer firstTarget(*gl_, kSize);
    render::OffscreenFramebuffer secondTarget(*gl_, kSize);
    for (int turn = 0; turn < 2; ++turn) {
      first.render(heat, test::frontCamera().view(), projection(spheres), firstTarget.id(), kSize);
      second.render(bars.visualState, test::frontCamera().view(), projection(bars),
                    secondTarget.id(), kSize);
      QCOMPARE(first.statistics().reusedPreviousFrame, turn == 1);
      QVERIFY2(firstTarget.readRgba8TopDown() == spheresAlone,
               "the first renderer's frame changed");
      QVERIFY2(secondTarget.readRgba8TopDown() == barsAlone, "the second renderer's frame changed");
    }
  }
};

QTEST_MAIN(SharedContextGLTest)
#include "SharedContextGLTest.moc"
