#include "reference/ReferenceRenderer.h"

#include <algorithm>
#include <functional>
#include <thread>
#include <vector>

#include "reference/ClassificationLut.h"
#include "reference/Compositing.h"
#include "reference/DrawnSegments.h"
#include "reference/HeatColorScale.h"
#include "reference/PreintegrationTable.h"
#include "reference/RayClipper.h"
#include "reference/SurfaceShading.h"
#include "reference/TriangleBvh.h"
#include "reference/VolumeSampler.h"

namespace diaphane::reference {
namespace {

// Runs work(worker, threads) on `requested` threads (0: one per core) and waits for them all.
void onThreads(unsigned requested, const std::function<void(unsigned, unsigned)>& work) {
  const unsigned threads =
      requested > 0 ? requested : std::max(1U, std::thread::hardware_concurrency());
  std::vector<std::thread> workers;
  for (unsigned worker = 0; worker < threads; ++worker) workers.emplace_back(work, worker, threads);
  for (std::thread& worker : workers) worker.join();
}

struct Fragment {
  double t = 0.0;
  glm::dvec4 premultiplied{0.0};
};

// The node buffer's key after the depth: the RGBA8 colour as the shader packs it (packColor, red
// in the low byte), so that fragments at equal depth are taken in the GPU's order, whatever the
// draw order.
std::uint32_t colourKey(const glm::dvec4& rgba) {
  const glm::dvec4 bytes = Compositing::quantize8(rgba) * 255.0;
  std::uint32_t key = 0;
  for (int channel = 3; channel >= 0; --channel) {
    key = (key << 8U) | static_cast<std::uint32_t>(std::lround(bytes[channel]));
  }
  return key;
}

double smallestSpacing(const Volume* volume) {
  if (volume == nullptr) return 1.0;
  const glm::dvec3 spacing = volume->spacing();
  return std::min({spacing.x, spacing.y, spacing.z});
}

}  // namespace

// Traces the rays of one frame; shared read-only by the worker threads.
class ReferenceRenderer::PixelTracer {
 public:
  PixelTracer(const ReferenceRenderer& renderer, const VisualState& state,
              const glm::dmat4& inverseViewProjection, glm::ivec2 size,
              const ReferenceSettings& settings)
      : renderer_(renderer),
        state_(state),
        inverseViewProjection_(inverseViewProjection),
        size_(size),
        settings_(settings),
        lut_(state, state.renderMode == RenderMode::MaximumIntensity ? LutPurpose::MaximumIntensity
                                                                     : LutPurpose::Compositing),
        volume_(usesVolume(state.renderMode) ? renderer.case_.volume.get() : nullptr),
        step_(settings.stepMm > 0.0 ? settings.stepMm : fineStepMm(volume_)) {
    if (volume_ != nullptr) {
      sampler_ = std::make_unique<VolumeSampler>(*volume_);
      patientToIndex_ = volume_->patientToIndex();
      if (settings.preintegrated && lut_.purpose() == LutPurpose::Compositing) {
        preintegration_ = std::make_unique<PreintegrationTable>(
            lut_, step_,
            settings.preintegrationCells > 0 ? settings.preintegrationCells
                                             : PreintegrationTable::kDefaultCells);
      }
    }
    drawn_ = drawnSegments(renderer.case_, state);
  }

  // Returns the colour over the background, and the number of fragments on the ray.
  glm::dvec3 trace(int x, int y, std::uint32_t& fragmentCount) const {
    const PixelRay ray = PixelRay::through({x + 0.5, y + 0.5}, size_, inverseViewProjection_);
    const std::vector<Fragment> fragments = collectFragments(ray);
    fragmentCount = static_cast<std::uint32_t>(fragments.size());
    const glm::dvec3 background(state_.background);
    if (state_.renderMode == RenderMode::MaximumIntensity) return maximumIntensity(ray, background);
    const double jitter =
        settings_.jitter ? Compositing::jitter(static_cast<std::uint32_t>(x),
                                               static_cast<std::uint32_t>(y), settings_.jitterSeed)
                         : 0.0;
    const glm::dvec4 accumulated = composite(ray, fragments, jitter);
    return glm::dvec3(accumulated) + (1.0 - accumulated.a) * background;
  }

 private:
  std::vector<Fragment> collectFragments(const PixelRay& ray) const {
    std::vector<RayHit> hits;
    if (renderer_.bvh_) renderer_.bvh_->intersectAll(ray, 0.0, ray.farT, drawn_, hits);
    std::vector<Fragment> fragments;
    fragments.reserve(hits.size());
    for (const RayHit& hit : hits) {
      const glm::dvec3 position = ray.at(hit.t);
      if (state_.roi.clipMeshes && !RayClipper::insideRoi(position, state_.roi)) continue;
      const SegmentAppearance& look = state_.segments[hit.segment];
      glm::dvec4 shaded = SurfaceShading::shadeSurface(
          glm::dvec3(look.color), static_cast<double>(look.opacity), hit.normal, -ray.direction);
      if (settings_.quantizeFragments) shaded = Compositing::quantize8(shaded);
      fragments.push_back({hit.t, shaded});
    }
    // The hits are in depth order; docs/rendering.md breaks ties by colour bits, not by segment.
    std::stable_sort(fragments.begin(), fragments.end(), [](const Fragment& a, const Fragment& b) {
      return a.t < b.t || (a.t == b.t && colourKey(a.premultiplied) < colourKey(b.premultiplied));
    });
    return fragments;
  }

  RayInterval volumeInterval(const PixelRay& ray) const {
    if (volume_ == nullptr) return {};
    RayInterval interval = RayClipper::volumeBox(ray, patientToIndex_, volume_->dimensions());
    interval = RayClipper::intersect(interval, RayClipper::roi(ray, state_.roi));
    return RayClipper::intersect(interval, {0.0, ray.farT});
  }

  glm::dvec3 indexOf(const glm::dvec3& patient) const {
    return glm::dvec3(patientToIndex_ * glm::dvec4(patient, 1.0));
  }

  glm::dvec4 volumeSample(const PixelRay& ray, double t) const {
    const glm::dvec3 index = indexOf(ray.at(t));
    const glm::dvec4 sample = lut_.sample(sampler_->value(index));
    if (!state_.gradientShading || sample.a <= 0.0) return sample;
    return SurfaceShading::shadePremultiplied(sample, sampler_->patientGradient(index),
                                              -ray.direction);
  }

  double huAt(const PixelRay& ray, double t) const { return sampler_->value(indexOf(ray.at(t))); }

  // One piece pre-integrated (PreintegrationTable), cut by the fragments inside it: each part's
  // HU ends interpolated linearly between the piece's ends, each part shaded with the gradient
  // at the piece's midpoint when gradient shading is on.
  void preintegratedPiece(const PixelRay& ray, double start, double end, double frontHu,
                          double backHu, const std::vector<Fragment>& fragments, std::size_t& next,
                          glm::dvec4& accumulated) const {
    const double middle = 0.5 * (start + end);
    const auto huOf = [&](double t) {
      return frontHu + (backHu - frontHu) * (t - start) / (end - start);
    };
    const auto addPart = [&](double from, double to) {
      if (to <= from) return;
      glm::dvec4 part = preintegration_->piece(huOf(from), huOf(to), to - from);
      if (part.a <= 0.0) return;
      if (state_.gradientShading) {
        part = SurfaceShading::shadePremultiplied(
            part, sampler_->patientGradient(indexOf(ray.at(middle))), -ray.direction);
      }
      Compositing::over(accumulated, part);
    };
    double from = start;
    while (next < fragments.size() && fragments[next].t < end) {
      addPart(from, fragments[next].t);
      Compositing::over(accumulated, fragments[next].premultiplied);
      from = fragments[next++].t;
    }
    addPart(from, end);
  }

  // The rules of docs/rendering.md: segment boundaries at enter + (jitter + k) * step, each
  // segment sampled at its midpoint (or pre-integrated from its ends), fragments splitting the
  // segment they fall in.
  glm::dvec4 composite(const PixelRay& ray, const std::vector<Fragment>& fragments,
                       double jitter) const {
    glm::dvec4 accumulated(0.0);
    std::size_t next = 0;
    const RayInterval interval = volumeInterval(ray);
    if (!interval.empty()) {
      while (next < fragments.size() && fragments[next].t < interval.enter) {
        Compositing::over(accumulated, fragments[next++].premultiplied);
      }
      double start = interval.enter;
      double frontHu = preintegration_ ? huAt(ray, start) : 0.0;
      for (int k = 0; start < interval.exit; ++k) {
        const double end = std::min(interval.enter + (jitter + k) * step_, interval.exit);
        if (end <= start) continue;
        if (preintegration_) {
          const double backHu = huAt(ray, end);
          preintegratedPiece(ray, start, end, frontHu, backHu, fragments, next, accumulated);
          frontHu = backHu;
          start = end;
          continue;
        }
        const glm::dvec4 sample = volumeSample(ray, 0.5 * (start + end));
        double from = start;
        while (next < fragments.size() && fragments[next].t < end) {
          addVolume(accumulated, sample, fragments[next].t - from);
          Compositing::over(accumulated, fragments[next].premultiplied);
          from = fragments[next++].t;
        }
        addVolume(accumulated, sample, end - from);
        start = end;
      }
    }
    while (next < fragments.size()) Compositing::over(accumulated, fragments[next++].premultiplied);
    return accumulated;
  }

  void addVolume(glm::dvec4& accumulated, const glm::dvec4& sample, double length) const {
    if (length <= 0.0 || sample.a <= 0.0) return;
    Compositing::over(accumulated,
                      Compositing::correctOpacity(sample, length, lut_.unitDistanceMm()));
  }

  glm::dvec3 maximumIntensity(const PixelRay& ray, const glm::dvec3& background) const {
    const RayInterval interval = volumeInterval(ray);
    if (interval.empty()) return background;
    double maximum = -1e30;
    double start = interval.enter;
    for (int k = 0; start < interval.exit; ++k) {
      const double end = std::min(interval.enter + k * step_, interval.exit);
      if (end <= start) continue;
      maximum = std::max(maximum, sampler_->value(indexOf(ray.at(0.5 * (start + end)))));
      start = end;
    }
    return glm::dvec3(lut_.sample(maximum));
  }

  const ReferenceRenderer& renderer_;
  const VisualState& state_;
  glm::dmat4 inverseViewProjection_;
  glm::ivec2 size_;
  ReferenceSettings settings_;
  ClassificationLut lut_;
  const Volume* volume_;
  double step_;
  std::unique_ptr<VolumeSampler> sampler_;
  std::unique_ptr<PreintegrationTable> preintegration_;  // only when pre-integrating
  glm::dmat4 patientToIndex_{1.0};
  std::vector<bool> drawn_;
};

ReferenceRenderer::ReferenceRenderer(const Case& shownCase) : case_(shownCase) {
  std::vector<const Mesh*> meshes;
  for (const Segment& segment : shownCase.segments) meshes.push_back(segment.mesh.get());
  bvh_ = std::make_unique<TriangleBvh>(meshes);
}

ReferenceRenderer::~ReferenceRenderer() = default;

double ReferenceRenderer::fineStepMm(const Volume* volume) { return smallestSpacing(volume) / 8.0; }

double ReferenceRenderer::defaultStepMm(const Volume* volume) {
  return smallestSpacing(volume) / 2.0;
}

std::vector<glm::dvec3> ReferenceRenderer::renderPixels(
    const VisualState& state, const glm::dmat4& view, const glm::dmat4& projection, glm::ivec2 size,
    const ReferenceSettings& settings, const std::vector<glm::ivec2>& pixels) const {
  std::vector<glm::dvec3> colors(pixels.size(), glm::dvec3(0.0));
  const PixelTracer tracer(*this, state, glm::inverse(projection * view), size, settings);
  onThreads(settings.threads, [&](unsigned worker, unsigned threads) {
    std::uint32_t fragments = 0;
    for (std::size_t i = worker; i < pixels.size(); i += threads) {
      colors[i] = tracer.trace(pixels[i].x, pixels[i].y, fragments);
    }
  });
  return colors;
}

ReferenceImage ReferenceRenderer::render(const VisualState& state, const glm::dmat4& view,
                                         const glm::dmat4& projection, glm::ivec2 size,
                                         const ReferenceSettings& settings) const {
  ReferenceImage image;
  image.size = size;
  const auto pixels = static_cast<std::size_t>(size.x) * static_cast<std::size_t>(size.y);
  image.color.assign(pixels, glm::dvec3(0.0));
  image.fragmentCounts.assign(pixels, 0);
  const PixelTracer tracer(*this, state, glm::inverse(projection * view), size, settings);
  onThreads(settings.threads, [&](unsigned worker, unsigned threads) {
    for (int y = static_cast<int>(worker); y < size.y; y += static_cast<int>(threads)) {
      for (int x = 0; x < size.x; ++x) {
        const auto i = static_cast<std::size_t>(x + size.x * y);
        image.color[i] = tracer.trace(x, y, image.fragmentCounts[i]);
      }
    }
  });
  for (const std::uint32_t count : image.fragmentCounts) {
    image.maxFragmentCount = std::max(image.maxFragmentCount, count);
    image.totalFragments += count;
  }
  if (state.renderMode == RenderMode::DepthComplexity) {
    for (std::size_t i = 0; i < pixels; ++i) {
      const std::uint32_t count = image.fragmentCounts[i];
      image.color[i] = count == 0 ? glm::dvec3(state.background)
                                  : HeatColorScale::color(count, image.maxFragmentCount);
    }
  }
  return image;
}

}  // namespace diaphane::reference
