#include "io/segmentation/SegmentationReader.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "io/segmentation/Terminology.h"
#include "io/volume/VolumeFileReader.h"
#include "model/LoadError.h"

namespace diaphane {

namespace fs = std::filesystem;

namespace {

constexpr std::array<const char*, 9> kVolumeExtensions = {
    ".seg.nrrd", ".nii.gz", ".nii", ".nrrd", ".nhdr", ".mha", ".mhd", ".vti", ".img"};

std::string lowerCase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool hasVolumeExtension(const std::string& path) {
  const std::string name = lowerCase(fs::path(path).filename().string());
  return std::any_of(kVolumeExtensions.begin(), kVolumeExtensions.end(),
                     [&name](const char* ext) { return endsWith(name, ext); });
}

std::vector<std::string> maskFiles(const std::string& folder) {
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.is_regular_file() && hasVolumeExtension(entry.path().string()))
      files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Runs job(i) for i in [0, count) on `threads` workers. The calling thread reports progress and
// is the only one to call options.report(), so a cancelling callback never runs concurrently.
// The first exception of any job stops the others and is rethrown here.
void runJobs(std::size_t count, const LoadOptions& options, const std::string& file,
             const std::function<void(std::size_t)>& job) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::condition_variable changed;
  std::size_t done = 0;
  std::exception_ptr failure;
  auto worker = [&] {
    for (std::size_t i = next++; i < count && !stop; i = next++) {
      try {
        job(i);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        stop = true;
      }
      const std::lock_guard lock(mutex);
      ++done;
      changed.notify_all();
    }
    const std::lock_guard lock(mutex);
    changed.notify_all();
  };
  const std::size_t threadCount =
      std::min<std::size_t>(options.threadCount(), std::max<std::size_t>(count, 1));
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < threadCount; ++t) threads.emplace_back(worker);
  {
    std::unique_lock lock(mutex);
    while (done < count && !stop) {
      changed.wait_for(lock, std::chrono::milliseconds(100));
      const double fraction =
          static_cast<double>(done) / static_cast<double>(std::max<std::size_t>(count, 1));
      lock.unlock();
      try {
        options.report(fraction, file);
      } catch (...) {
        lock.lock();
        if (!failure) failure = std::current_exception();
        stop = true;
        break;
      }
      lock.lock();
    }
  }
  for (auto& thread : threads) thread.join();
  if (failure) std::rethrow_exception(failure);
  options.report(1.0, file);
}

void reportEmpty(Diagnostics& diagnostics, const std::string& file, const std::string& name) {
  diagnostics.inform(Diagnostic::of<DiagnosticCode::SegmentEmpty>(file, {"name", name}));
}

Segment makeSegment(const LabelDescription& description, SegmentSourceKind kind,
                    const std::string& path, int label, Mesh mesh) {
  Segment segment;
  segment.name = description.name;
  segment.source.kind = kind;
  segment.source.path = path;
  segment.source.label = label;  // 0 for masks: every non-zero voxel is inside
  segment.defaultColor = description.color;
  segment.terminologyCode = description.terminologyCode;
  segment.mesh = std::make_shared<const Mesh>(std::move(mesh));
  return segment;
}

std::vector<Segment> readMaskFolder(const std::string& folder, Diagnostics& diagnostics,
                                    const LoadOptions& options, const SurfaceOptions& surface) {
  const std::vector<std::string> files = maskFiles(folder);
  if (files.empty()) throw LoadError(Diagnostic::of<DiagnosticCode::UnknownFormat>(folder));
  std::vector<std::optional<Segment>> results(files.size());
  LoadOptions single;  // each mask is read on one worker; the workers already use every core
  single.threads = 1;
  runJobs(files.size(), options, folder, [&](std::size_t i) {
    const std::string name = SegmentationReader::structureName(files[i]);
    const Volume mask = VolumeFileReader::read(files[i], diagnostics, single);
    Mesh mesh = SurfaceExtractor::extract(mask, 0, surface);
    if (mesh.triangleCount() == 0) {
      reportEmpty(diagnostics, files[i], name);
      return;
    }
    results[i] = makeSegment(Terminology::describe(name), SegmentSourceKind::MaskFile, files[i], 0,
                             std::move(mesh));
  });
  std::vector<Segment> segments;
  for (auto& result : results) {
    if (result) segments.push_back(std::move(*result));
  }
  return segments;
}

// Voxel extent of every non-zero value, in one pass over the volume.
std::map<int, VoxelBox> labelBoxes(const Volume& labels) {
  std::map<int, VoxelBox> boxes;
  const glm::ivec3 d = labels.dimensions();
  const auto voxels = labels.voxels();
  std::size_t index = 0;
  int lastValue = 0;
  VoxelBox* last = nullptr;
  for (int k = 0; k < d.z; ++k) {
    for (int j = 0; j < d.y; ++j) {
      for (int i = 0; i < d.x; ++i, ++index) {
        const int value = voxels[index];
        if (value == 0) continue;
        if (last == nullptr || value != lastValue) {
          last = &boxes[value];
          lastValue = value;
        }
        last->extend({i, j, k});
      }
    }
  }
  return boxes;
}

// "<stem>.json" beside the label map: {"1": "liver", ...}.
std::map<int, std::string> sidecarNames(const std::string& path, Diagnostics& diagnostics) {
  std::map<int, std::string> names;
  const fs::path sidecar =
      fs::path(path).parent_path() / (SegmentationReader::structureName(path) + ".json");
  if (!fs::is_regular_file(sidecar)) return names;
  try {
    std::ifstream stream(sidecar);
    const nlohmann::json json = nlohmann::json::parse(stream);
    for (const auto& [key, value] : json.items()) {
      if (value.is_string()) names[std::stoi(key)] = value.get<std::string>();
    }
  } catch (const std::exception& error) {
    diagnostics.warn(
        Diagnostic::of<DiagnosticCode::Malformed>(sidecar.string(), {"reason", error.what()}));
    names.clear();
  }
  return names;
}

// Names and colours for the values present: file descriptions, sidecar, TotalSegmentator, "Label
// N".
std::map<int, LabelDescription> describeLabels(const std::string& path,
                                               const std::map<int, VoxelBox>& boxes,
                                               Diagnostics& diagnostics) {
  std::map<int, LabelDescription> descriptions;
  for (const LabelDescription& d : VolumeFileReader::readLabelDescriptions(path, diagnostics)) {
    LabelDescription merged = Terminology::describe(d.name, d.value);
    merged.name = d.name;
    if (d.hasColor) merged.color = d.color;
    if (!d.terminologyCode.empty()) merged.terminologyCode = d.terminologyCode;
    descriptions[d.value] = merged;
  }
  const std::map<int, std::string> sidecar = sidecarNames(path, diagnostics);
  const bool totalSegmentator = std::all_of(boxes.begin(), boxes.end(), [](const auto& entry) {
    return !Terminology::totalSegmentatorName(entry.first).empty();
  });
  for (const auto& [value, box] : boxes) {
    if (descriptions.contains(value)) continue;
    if (const auto it = sidecar.find(value); it != sidecar.end()) {
      descriptions[value] = Terminology::describe(it->second, value);
    } else if (totalSegmentator) {
      descriptions[value] = Terminology::describe(Terminology::totalSegmentatorName(value), value);
    } else {
      descriptions[value] = Terminology::describe("Label " + std::to_string(value), value);
    }
  }
  return descriptions;
}

std::vector<Segment> readLabelMap(const std::string& path, Diagnostics& diagnostics,
                                  const LoadOptions& options, const SurfaceOptions& surface) {
  const Volume labels = VolumeFileReader::read(path, diagnostics, options);
  const std::map<int, VoxelBox> boxes = labelBoxes(labels);
  const std::map<int, LabelDescription> descriptions = describeLabels(path, boxes, diagnostics);
  // Described labels without voxels (e.g. an empty .seg.nrrd segment) are reported, not imported.
  for (const auto& [value, description] : descriptions) {
    if (!boxes.contains(value)) reportEmpty(diagnostics, path, description.name);
  }
  std::vector<std::pair<int, VoxelBox>> jobs(boxes.begin(), boxes.end());
  std::vector<Segment> segments(jobs.size());
  runJobs(jobs.size(), options, path, [&](std::size_t i) {
    const auto& [value, box] = jobs[i];
    segments[i] = makeSegment(descriptions.at(value), SegmentSourceKind::LabelMap, path, value,
                              SurfaceExtractor::extract(labels, value, box, surface));
  });
  return segments;
}

}  // namespace

std::vector<Segment> SegmentationReader::read(const std::string& path, Diagnostics& diagnostics,
                                              const LoadOptions& options,
                                              const SurfaceOptions& surface) {
  std::error_code error;
  if (!fs::exists(path, error)) throw LoadError(Diagnostic::of<DiagnosticCode::FileNotFound>(path));
  if (fs::is_directory(path, error)) return readMaskFolder(path, diagnostics, options, surface);
  return readLabelMap(path, diagnostics, options, surface);
}

bool SegmentationReader::looksLikeSegmentation(const std::string& path) {
  std::error_code error;
  if (fs::is_directory(path, error)) {
    for (const auto& entry : fs::directory_iterator(path, error)) {
      if (entry.is_regular_file() && hasVolumeExtension(entry.path().string())) return true;
    }
    return false;
  }
  const std::string name = lowerCase(fs::path(path).filename().string());
  if (endsWith(name, ".seg.nrrd")) return true;
  if (!hasVolumeExtension(path)) return false;
  constexpr std::array<const char*, 3> kHints = {"label", "seg", "mask"};
  return std::any_of(kHints.begin(), kHints.end(),
                     [&name](const char* hint) { return name.find(hint) != std::string::npos; });
}

std::string SegmentationReader::structureName(const std::string& path) {
  const std::string name = fs::path(path).filename().string();
  const std::string lower = lowerCase(name);
  for (const char* ext : kVolumeExtensions) {
    if (endsWith(lower, ext)) return name.substr(0, name.size() - std::strlen(ext));
  }
  return fs::path(path).stem().string();
}

}  // namespace diaphane
