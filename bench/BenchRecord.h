#pragma once
// One measured point of the benchmark: a method on a scene at a size and step.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "TimingSummary.h"

namespace diaphane::bench {

struct BenchRecord {
  std::string scene;
  std::string method;  // "diaphane", "paper", "vtk-ddp-4" or "vtk-ddp-20"
  int width = 0;
  int height = 0;
  double stepMm = 0.0;
  int samples = 0;        // steps across the volume box's diagonal
  double medianMs = 0.0;  // wall time per frame: the median of repetitionMs
  double gpuMs = -1.0;    // the GL timer's total per frame; < 0 where the method has none
  double rmseLsb = 0.0;   // against the fine CPU reference
  double psnrDb = 0.0;
  int maxLsb = 0;
  int p999Lsb = 0;
  double over1Percent = 0.0;  // channel values more than 1 LSB off
  std::uint64_t nodeBytes = 0;
  std::uint64_t textureBytes = 0;
  std::size_t referencePixels = 0;  // the pixels the error was measured on
  // Each repetition's median wall ms over the camera path (and the GL timer's, ours only); the
  // methods of a point were interleaved frame by frame within each repetition.
  std::vector<double> repetitionMs;
  std::vector<double> repetitionGpuMs;
  // Ours only: VTK's time over ours at the same scene, size and step, repetition by repetition
  // (PeerRatio): median, min and max over the repetitions.
  std::optional<TimingSummary> ratioVsVtk4;
  std::optional<TimingSummary> ratioVsVtk20;
};

}  // namespace diaphane::bench
