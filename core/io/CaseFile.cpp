#include "io/CaseFile.h"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/CameraFile.h"
#include "io/JsonFields.h"
#include "model/LoadError.h"
#include "util/AtomicFileWriter.h"
#include "util/MemoryBudget.h"

namespace diaphane {
namespace {

using jsonfields::fail;
using jsonfields::finiteNumber;
using jsonfields::floatToJson;
using jsonfields::readIfPresent;
using jsonfields::vector3;
using jsonfields::vector3ToJson;
using nlohmann::json;
namespace fs = std::filesystem;

constexpr const char* kFormatName = "diaphane-case";
constexpr std::uint64_t kMaxManifestBytes = 64ULL << 20;  // a manifest is text, never large

[[noreturn]] void invalid(const std::string& file, const std::string& reason) {
  throw LoadError(Diagnostic::of<DiagnosticCode::CaseFileInvalid>(file, {"reason", reason}));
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

// Colours and alphas are stored as floats and written in their shortest form.
json colorToJson(const glm::vec3& color) {
  return json::array({floatToJson(color.r), floatToJson(color.g), floatToJson(color.b)});
}

json rgbaToJson(const glm::vec4& rgba) {
  return json::array(
      {floatToJson(rgba.r), floatToJson(rgba.g), floatToJson(rgba.b), floatToJson(rgba.a)});
}

float unitFloat(const json& value, const std::string& where) {
  const float number = jsonfields::finiteFloat(value, where);
  if (!(number >= 0.0F && number <= 1.0F)) fail(where, "must be 0..1");
  return number;
}

// `size` components, each 0..1: a colour [r, g, b] or [r, g, b, a].
template <glm::length_t size>
glm::vec<size, float> unitVector(const json& value, const std::string& where) {
  if (!value.is_array() || value.size() != static_cast<std::size_t>(size)) {
    fail(where, size == 3 ? "must be a colour [r, g, b]" : "must be a colour [r, g, b, a]");
  }
  glm::vec<size, float> result(0.0F);
  for (glm::length_t i = 0; i < size; ++i) {
    const auto index = static_cast<std::size_t>(i);
    result[i] = unitFloat(value.at(index), where + "[" + std::to_string(index) + "]");
  }
  return result;
}

glm::vec3 colorFromJson(const json& value, const std::string& where) {
  return unitVector<3>(value, where);
}

json colorAdjustmentToJson(const ColorAdjustment& adjustment) {
  return json{{"hue", adjustment.hueDegrees},
              {"saturation", adjustment.saturation},
              {"brightness", adjustment.brightness},
              {"contrast", adjustment.contrast}};
}

ColorAdjustment colorAdjustmentFromJson(const json& value, const std::string& where) {
  jsonfields::requireObject(value, where);
  ColorAdjustment adjustment;
  readIfPresent(value, "hue", where, adjustment.hueDegrees, finiteNumber);
  readIfPresent(value, "saturation", where, adjustment.saturation, finiteNumber);
  readIfPresent(value, "brightness", where, adjustment.brightness, finiteNumber);
  readIfPresent(value, "contrast", where, adjustment.contrast, finiteNumber);
  if (adjustment.saturation < 0.0) fail(where + ".saturation", "must be >= 0");
  if (adjustment.contrast < 0.0) fail(where + ".contrast", "must be >= 0");
  if (!(adjustment.brightness >= -1.0 && adjustment.brightness <= 1.0)) {
    fail(where + ".brightness", "must be -1..1");
  }
  return adjustment;
}

json transferFunctionToJson(const TransferFunction& function) {
  json points = json::array();
  for (const TransferFunctionPoint& point : function.points) {
    points.push_back(json{{"hu", point.hu}, {"rgba", rgbaToJson(point.rgba)}});
  }
  return json{{"enabled", function.enabled},
              {"unitDistance", function.unitDistanceMm},
              {"greyscaleOpacity", floatToJson(function.greyscaleOpacity)},
              {"points", std::move(points)}};
}

TransferFunctionPoint pointFromJson(const json& value, const std::string& where) {
  jsonfields::requireObject(value, where);
  if (!value.contains("hu") || !value.contains("rgba")) fail(where, "needs \"hu\" and \"rgba\"");
  return {finiteNumber(value.at("hu"), where + ".hu"),
          unitVector<4>(value.at("rgba"), where + ".rgba")};
}

// The renderer interpolates between neighbours, so the points must come in HU order; equal HU
// values are allowed and make a step.
std::vector<TransferFunctionPoint> pointsFromJson(const json& value, const std::string& where) {
  if (!value.is_array()) fail(where, "must be an array");
  std::vector<TransferFunctionPoint> points;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string at = where + "[" + std::to_string(i) + "]";
    points.push_back(pointFromJson(value.at(i), at));
    if (i > 0 && points[i].hu < points[i - 1].hu) {
      fail(at + ".hu", "is below the one before it; points must be sorted by hu");
    }
  }
  return points;
}

TransferFunction transferFunctionFromJson(const json& value, const std::string& where) {
  jsonfields::requireObject(value, where);
  // The preset of new cases, not TransferFunction{}'s empty list: a missing key keeps what a
  // new VisualState has.
  TransferFunction function = VisualState{}.transferFunction;
  readIfPresent(value, "enabled", where, function.enabled, jsonfields::boolean);
  readIfPresent(value, "unitDistance", where, function.unitDistanceMm, finiteNumber);
  readIfPresent(value, "greyscaleOpacity", where, function.greyscaleOpacity, unitFloat);
  readIfPresent(value, "points", where, function.points, pointsFromJson);
  if (!(function.unitDistanceMm > 0.0)) fail(where + ".unitDistance", "must be positive");
  return function;
}

json roiToJson(const RegionOfInterest& roi) {
  return json{{"enabled", roi.enabled},
              {"shape", roiShapeName(roi.shape)},
              {"center", vector3ToJson(roi.center)},
              {"halfSize", vector3ToJson(roi.halfSize)},
              {"rotation", vector3ToJson(roi.rotationDegrees)},
              {"clipMeshes", roi.clipMeshes}};
}

RoiShape roiShapeFromJson(const json& value, const std::string& where) {
  RoiShape shape = RoiShape::Box;
  const std::string name = jsonfields::text(value, where);
  if (!parseRoiShape(name, shape)) fail(where, "must be \"box\" or \"sphere\", not '" + name + "'");
  return shape;
}

RegionOfInterest roiFromJson(const json& value, const std::string& where) {
  jsonfields::requireObject(value, where);
  RegionOfInterest roi;
  readIfPresent(value, "enabled", where, roi.enabled, jsonfields::boolean);
  readIfPresent(value, "shape", where, roi.shape, roiShapeFromJson);
  readIfPresent(value, "center", where, roi.center, vector3);
  readIfPresent(value, "halfSize", where, roi.halfSize, vector3);
  readIfPresent(value, "rotation", where, roi.rotationDegrees, vector3);
  readIfPresent(value, "clipMeshes", where, roi.clipMeshes, jsonfields::boolean);
  // patientToUnit() divides by the half-size.
  if (!(roi.halfSize.x > 0.0 && roi.halfSize.y > 0.0 && roi.halfSize.z > 0.0)) {
    fail(where + ".halfSize", "components must be positive");
  }
  return roi;
}

json bookmarksToJson(const std::vector<CameraBookmark>& bookmarks) {
  json list = json::array();
  for (const CameraBookmark& bookmark : bookmarks) {
    list.push_back({{"name", bookmark.name}, {"camera", CameraFile::toJson(bookmark.camera)}});
  }
  return list;
}

std::vector<CameraBookmark> bookmarksFromJson(const json& value, const std::string& file,
                                              const std::string& where) {
  if (!value.is_array()) fail(where, "must be an array");
  std::vector<CameraBookmark> bookmarks;
  for (std::size_t i = 0; i < value.size(); ++i) {
    const std::string entry = where + "[" + std::to_string(i) + "]";
    jsonfields::requireObject(value[i], entry);
    if (!value[i].contains("name") || !value[i].contains("camera")) {
      fail(entry, "needs a name and a camera");
    }
    CameraBookmark bookmark;
    bookmark.name = jsonfields::text(value[i].at("name"), entry + ".name");
    bookmark.camera = CameraFile::fromJson(value[i].at("camera"), file,
                                           DiagnosticCode::CaseFileInvalid, entry + ".camera");
    bookmarks.push_back(std::move(bookmark));
  }
  return bookmarks;
}

json visualStateToJson(const VisualState& state) {
  json result{{"windowing", {{"level", state.windowing.level}, {"width", state.windowing.width}}},
              {"renderMode", renderModeName(state.renderMode)},
              {"colorAdjustment", colorAdjustmentToJson(state.colorAdjustment)},
              {"transferFunction", transferFunctionToJson(state.transferFunction)},
              {"roi", roiToJson(state.roi)},
              {"gradientShading", state.gradientShading},
              {"background", colorToJson(state.background)}};
  if (state.camera) result["camera"] = CameraFile::toJson(*state.camera);
  if (!state.cameraBookmarks.empty())
    result["cameraBookmarks"] = bookmarksToJson(state.cameraBookmarks);
  return result;
}

Windowing windowingFromJson(const json& value, const std::string& where) {
  jsonfields::requireObject(value, where);
  Windowing windowing;
  readIfPresent(value, "level", where, windowing.level, finiteNumber);
  readIfPresent(value, "width", where, windowing.width, finiteNumber);
  if (!(windowing.width > 0.0)) fail(where + ".width", "must be positive");
  return windowing;
}

void visualStateFromJson(const json& value, VisualState& state, const std::string& file) {
  const std::string where = "visualState";
  jsonfields::requireObject(value, where);
  readIfPresent(value, "windowing", where, state.windowing, windowingFromJson);
  if (value.contains("renderMode")) {
    const std::string mode = jsonfields::text(value.at("renderMode"), where + ".renderMode");
    if (!parseRenderMode(mode, state.renderMode)) {
      invalid(file, "unknown render mode '" + mode + "'");
    }
  }
  readIfPresent(value, "colorAdjustment", where, state.colorAdjustment, colorAdjustmentFromJson);
  readIfPresent(value, "transferFunction", where, state.transferFunction, transferFunctionFromJson);
  readIfPresent(value, "roi", where, state.roi, roiFromJson);
  readIfPresent(value, "gradientShading", where, state.gradientShading, jsonfields::boolean);
  readIfPresent(value, "background", where, state.background, colorFromJson);
  // Absent or null: no saved camera, the viewer frames the case itself.
  if (value.contains("camera") && !value.at("camera").is_null()) {
    state.camera = CameraFile::fromJson(value.at("camera"), file, DiagnosticCode::CaseFileInvalid,
                                        where + ".camera");
  }
  if (value.contains("cameraBookmarks")) {
    state.cameraBookmarks =
        bookmarksFromJson(value.at("cameraBookmarks"), file, where + ".cameraBookmarks");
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
             {"opacity", floatToJson(appearance.opacity)},
             {"visible", appearance.visible}};
  if (!segment.terminologyCode.empty()) entry["terminology"] = segment.terminologyCode;
  return entry;
}

void segmentFromJson(const json& entry, const fs::path& folder, const std::string& file,
                     Case& result) {
  const std::string where = "segments[" + std::to_string(result.segments.size()) + "]";
  if (!entry.is_object()) invalid(file, "each segment must be an object");
  Segment segment;
  segment.name = entry.at("name").get<std::string>();
  const json& source = entry.at("source");
  segment.source.kind = parseSourceKind(source.at("kind").get<std::string>(), file);
  segment.source.path = resolve(folder, source.at("path").get<std::string>());
  segment.source.label = source.value("label", 0);
  segment.source.space = source.value("space", std::string());
  if (!segment.source.space.empty() && segment.source.space != "LPS" &&
      segment.source.space != "RAS") {
    invalid(file, "a mesh space must be \"LPS\" or \"RAS\"");
  }
  segment.terminologyCode = entry.value("terminology", std::string());
  SegmentAppearance appearance;
  if (!entry.contains("color")) invalid(file, "\"" + where + ".color\" is missing");
  appearance.color = colorFromJson(entry.at("color"), where + ".color");
  readIfPresent(entry, "opacity", where, appearance.opacity, unitFloat);
  readIfPresent(entry, "visible", where, appearance.visible, jsonfields::boolean);
  segment.defaultColor = appearance.color;
  result.segments.push_back(std::move(segment));
  result.visualState.segments.push_back(appearance);
}

std::string readText(const std::string& path) {
  return jsonfields::readBoundedText(path, kMaxManifestBytes, DiagnosticCode::CaseFileInvalid);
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
  } catch (const jsonfields::FieldError& error) {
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
    const SegmentAppearance appearance =
        i < shownCase.visualState.segments.size()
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
