#include "FetchRate.h"

#include <stdexcept>
#include <vector>

#include "TimingSummary.h"
#include "model/Case.h"
#include "render/GlObject.h"
#include "render/GpuMemoryCheck.h"
#include "render/GpuScene.h"
#include "render/RendererSettings.h"
#include "render/ShaderProgram.h"

namespace diaphane::bench {
namespace {

// The resolve's workgroup (render/ResolveTiles: 16 x 2).
const char* const kMarch = R"glsl(
layout(local_size_x = 16, local_size_y = 2) in;
layout(binding = 0) uniform sampler3D uVolume;
layout(std430, binding = 0) buffer Sums { float sums[]; };
uniform ivec2 uRays;
uniform int uSamples;

void main() {
  ivec2 ray = ivec2(gl_GlobalInvocationID.xy);
  if (any(greaterThanEqual(ray, uRays))) return;
  vec2 across = (vec2(ray) + 0.5) / vec2(uRays);
  float step = 1.0 / float(uSamples);
  float sum = 0.0;
  for (int i = 0; i < uSamples; ++i)
    sum += texture(uVolume, vec3(across.x, (float(i) + 0.5) * step, across.y)).r;
  sums[ray.y * uRays.x + ray.x] = sum;
}
)glsl";

}  // namespace

FetchRateResult FetchRate::measure(QOpenGLFunctions_4_5_Core& gl,
                                   std::shared_ptr<const Volume> volume, glm::ivec2 rays,
                                   int samples, int repeats) {
  Case volumeOnly;
  volumeOnly.volume = std::move(volume);  // shared, not copied
  render::GpuMemoryCheck memory(gl);
  render::GpuScene scene(gl, memory);
  GLint largest = 0;
  gl.glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &largest);
  if (!scene.upload(volumeOnly, {largest, render::RendererSettings{}.volumeBudgetBytes}) ||
      !scene.hasVolume())
    throw std::runtime_error("fetch rate: " + scene.error());
  render::ShaderProgram program(gl, render::ShaderProgram::ComputeText{kMarch});
  program.set("uRays", rays);
  program.set("uSamples", samples);
  const std::size_t count = static_cast<std::size_t>(rays.x) * static_cast<std::size_t>(rays.y);
  render::GlBuffer sums = render::GlBuffer::create(gl);
  gl.glNamedBufferData(sums.id(), static_cast<GLsizei>(count * sizeof(float)), nullptr,
                       GL_DYNAMIC_COPY);
  gl.glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, sums.id());
  gl.glBindTextureUnit(0, scene.volumeTexture());
  program.use();
  std::vector<double> times;
  for (int run = 0; run <= repeats; ++run) {
    gl.glFinish();
    const Clock::time_point start = Clock::now();
    gl.glDispatchCompute(static_cast<GLuint>((rays.x + 15) / 16),
                         static_cast<GLuint>((rays.y + 1) / 2), 1);
    gl.glFinish();
    if (run > 0) times.push_back(millisecondsSince(start));  // the first warms up
  }
  gl.glUseProgram(0);
  gl.glBindTextureUnit(0, 0);
  gl.glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, 0);
  return {static_cast<std::uint64_t>(count) * static_cast<std::uint64_t>(samples),
          TimingSummary::of(times).median};
}

}  // namespace diaphane::bench
