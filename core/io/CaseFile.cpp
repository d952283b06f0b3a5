#include "io/CaseFile.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "model/LoadError.h"
#include "util/AtomicFileWriter.h"
#include "util/MemoryBudget.h"

namespace diaphane {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr const char* kFormatName = "diaphane-case";
constexpr std::uint64_t kMaxManifestBytes = 64ULL << 20;  // a manifest is text, never large

[[noreturn]] void invalid(const std::string& file, const std::string& reason) {
  throw LoadError(DiagnosticCode::CaseFileInvalid, file, {{"reason", reason}});
}

const char* sourceKindName(SegmentSourceKind kind) {
  switch (kind) {
    case SegmentSourceKind::MeshFile: return "mesh";
    case SegmentSourceKind::MaskFile: return "mask";
    case SegmentSourceKind::LabelMap: return "label";
  }
  return "mesh";
}

SegmentSourceKind parseSourceKind(const std::string& name, const std::string& file) {
  if (name == "mesh") return SegmentSourceKind::MeshFile;
  if (name == "mask") return SegmentSourceKind::MaskFile;
  if (name == "label") return SegmentSourceKind::LabelMap;
  invalid(file, "unknown segment source kind '" + name + "'");
}

std::string relativeTo(const fs::path& folder, const std::string& absolute) {
  if (absolute.empty()) return {};
  const fs::path relative = fs::path(absolute).lexically_relative(folder);
  return relative.empty() ? absolute : relative.generic_string();
}

std::string resolve(const fs::path& folder, const std::string& stored) {
  if (stored.empty()) return {};
  const fs::path path(stored);
  return (path.is_absolute() ? path : (folder / path)).lexically_normal().string();
}

json colorToJson(const glm::vec3& color) { return json::array({color.r, color.g, color.b}); }

glm::vec3 colorFromJson(const json& value, const std::string& file) {
  if (!value.is_array() || value.size() != 3) invalid(file, "a colour must be [r, g, b]");
  glm::vec3 color;
  for (int c = 0; c < 3; ++c) {
    const float component = value.at(static_cast<std::size_t>(c)).get<float>();
    if (!(component >= 0.0F && component <= 1.0F)) invalid(file, "colour components must be 0..1");
    color[c] = component;
  }
  return color;
}

json visualStateToJson(const VisualState& state) {
  return json{{"windowing", {{"level", state.windowing.level}, {"width", state.windowing.width}}},
              {"renderMode", renderModeName(state.renderMode)}};
}

void visualStateFromJson(const json& value, VisualState& state, const std::string& file) {
  if (!value.is_object()) invalid(file, "\"visualState\" must be an object");
  if (value.contains("windowing")) {
    const json& windowing = value.at("windowing");
    state.windowing.level = windowing.value("level", state.windowing.level);
    state.windowing.width = windowing.value("width", state.windowing.width);
    if (!(state.windowing.width > 0.0)) invalid(file, "the window width must be positive");
  }
  if (value.contains("renderMode") &&
      !parseRenderMode(value.at("renderMode").get<std::string>(), state.renderMode)) {
    invalid(file, "unknown render mode '" + value.at("renderMode").get<std::string>() + "'");
  }
}

json segmentToJson(const Segment& segment, const SegmentAppearance& appearance,
                   const fs::path& folder) {
  json source{{"kind", sourceKindName(segment.source.kind)},
              {"path", relativeTo(folder, segment.source.path)}};
  if (segment.source.kind != SegmentSourceKind::MeshFile) source["label"] = segment.source.label;
  if (!segment.source.space.empty()) source["space"] = segment.source.space;
  json entry{{"name", segment.name},
             {"source", source},
             {"color", colorToJson(appearance.color)},
             {"opacity", appearance.opacity},
             {"visible", appearance.visible}};
  if (!segment.terminologyCode.empty()) entry["terminology"] = segment.terminologyCode;
  return entry;
}

void segmentFromJson(const json& entry, const fs::path& folder, const std::string& file,
                     Case& result) {
  if (!entry.is_object()) invalid(file, "each segment must be an object");
  Segment segment;
  segment.name = entry.at("name").get<std::string>();
  const json& source = entry.at("source");
  segment.source.kind = parseSourceKind(source.at("kind").get<std::string>(), file);
  segment.source.path = resolve(folder, source.at("path").get<std::string>());
  segment.source.label = source.value("label", 0);
  segment.source.space = source.value("space", std::string());
  if (!segment.source.space.empty() && segment.source.space != "LPS" && segment.source.space != "RAS") {
    invalid(file, "a mesh space must be \"LPS\" or \"RAS\"");
  }
  segment.terminologyCode = entry.value("terminology", std::string());
  SegmentAppearance appearance;
  appearance.color = colorFromJson(entry.at("color"), file);
  appearance.opacity = entry.value("opacity", 1.0F);
  if (!(appearance.opacity >= 0.0F && appearance.opacity <= 1.0F)) {
    invalid(file, "segment opacity must be 0..1");
  }
  appearance.visible = entry.value("visible", true);
  segment.defaultColor = appearance.color;
  result.segments.push_back(std::move(segment));
  result.visualState.segments.push_back(appearance);
}

std::string readText(const std::string& path) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) throw LoadError(DiagnosticCode::FileNotFound, path);
  const auto size = fs::file_size(path, error);
  if (error || size > kMaxManifestBytes) invalid(path, "the file is too large for a case manifest");
  std::ifstream stream(path, std::ios::binary);
  if (!stream) throw LoadError(DiagnosticCode::FileUnreadable, path, {{"reason", "cannot open"}});
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

Case caseFromJson(const json& document, const std::string& path) {
  if (!document.is_object() || document.value("format", std::string()) != kFormatName) {
    invalid(path, "not a Diaphane case (\"format\" is not \"diaphane-case\")");
  }
  const int version = document.value("version", 0);
  if (version < 1 || version > CaseFile::kFormatVersion) {
    invalid(path, "unsupported version " + std::to_string(version));
  }
  const fs::path folder = fs::absolute(path).parent_path();
  Case result;
  result.name = document.value("name", fs::path(path).stem().string());
  if (document.contains("volume") && !document.at("volume").is_null()) {
    const json& volume = document.at("volume");
    result.volumeSource.path = resolve(folder, volume.at("path").get<std::string>());
    result.volumeSource.seriesUid = volume.value("series", std::string());
  }
  for (const json& entry : document.value("segments", json::array())) {
    segmentFromJson(entry, folder, path, result);
  }
  if (document.contains("visualState")) {
    visualStateFromJson(document.at("visualState"), result.visualState, path);
  }
  return result;
}

}  // namespace

Case CaseFile::readManifest(const std::string& path, Diagnostics& /*diagnostics*/) {
  const std::string text = readText(path);
  try {
    return caseFromJson(json::parse(text), path);
  } catch (const json::exception& error) {
    invalid(path, error.what());
  }
}

std::string CaseFile::toJson(const Case& shownCase, const std::string& path) {
  const fs::path folder = fs::absolute(path).parent_path();
  json document{{"format", kFormatName}, {"version", kFormatVersion}, {"name", shownCase.name}};
  if (!shownCase.volumeSource.path.empty()) {
    document["volume"] = {{"path", relativeTo(folder, shownCase.volumeSource.path)},
                          {"series", shownCase.volumeSource.seriesUid}};
  }
  json segments = json::array();
  for (std::size_t i = 0; i < shownCase.segments.size(); ++i) {
    const SegmentAppearance appearance = i < shownCase.visualState.segments.size()
                                             ? shownCase.visualState.segments[i]
                                             : SegmentAppearance{shownCase.segments[i].defaultColor};
    segments.push_back(segmentToJson(shownCase.segments[i], appearance, folder));
  }
  document["segments"] = std::move(segments);
  document["visualState"] = visualStateToJson(shownCase.visualState);
  return document.dump(2) + "\n";
}

void CaseFile::write(const Case& shownCase, const std::string& path) {
  AtomicFileWriter::write(path, toJson(shownCase, path));
}

bool CaseFile::looksLikeCaseFile(const std::string& path) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) return false;
  const auto size = fs::file_size(path, error);
  if (error || size > kMaxManifestBytes) return false;
  std::ifstream stream(path, std::ios::binary);
  char first = 0;
  stream >> first;  // skips whitespace
  if (first != '{') return false;
  try {
    const json document = json::parse(readText(path));
    return document.is_object() && document.value("format", std::string()) == kFormatName;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace diaphane
