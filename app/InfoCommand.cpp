#include "InfoCommand.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "geometry/MeshVolume.h"
#include "io/CaseFile.h"
#include "io/CaseLoader.h"
#include "io/InputClassifier.h"
#include "io/dicom/DicomSeriesReader.h"
#include "io/mesh/MeshFileReader.h"
#include "io/segmentation/SegmentationReader.h"
#include "io/volume/VolumeFileReader.h"
#include "model/LoadError.h"
#include "util/UidLabel.h"

namespace diaphane::app {
namespace {

using nlohmann::json;

// Patient name, ID and dates are deliberately left out: this output ends up in logs and tickets.
json describeVolume(const Volume& volume) {
  const glm::ivec3 dims = volume.dimensions();
  const glm::dvec3 spacing = volume.spacing();
  const glm::dmat4& m = volume.indexToPatient();
  json matrix = json::array();
  for (int row = 0; row < 4; ++row) {
    matrix.push_back({m[0][row], m[1][row], m[2][row], m[3][row]});
  }
  const auto [low, high] = volume.valueRange();
  return json{{"format", volume.info.sourceFormat},
              {"modality", volume.info.modality},
              {"manufacturer", volume.info.manufacturer},
              {"seriesDescription", volume.info.seriesDescription},
              {"transferSyntax", volume.info.transferSyntax},
              {"files", volume.info.fileCount},
              {"dimensions", {dims.x, dims.y, dims.z}},
              {"spacing", {spacing.x, spacing.y, spacing.z}},
              {"indexToPatient", matrix},
              {"valueRange", {low, high}},
              {"valueUnit", volume.info.valueUnit}};
}

// A number, or null when it is not finite: JSON has no NaN, and no figure comes from one.
json finiteOrNull(double value) { return std::isfinite(value) ? json(value) : json(nullptr); }

json describeMesh(const Mesh& mesh) {
  const Bounds box = mesh.bounds();
  const MeshVolume volume = MeshVolume::of(mesh);
  return json{
      {"triangles", mesh.triangleCount()},
      {"vertices", mesh.positions.size()},
      {"boundsMin", {finiteOrNull(box.min.x), finiteOrNull(box.min.y), finiteOrNull(box.min.z)}},
      {"boundsMax", {finiteOrNull(box.max.x), finiteOrNull(box.max.y), finiteOrNull(box.max.z)}},
      {"volumeMm3", volume.measured() ? json(volume.cubicMillimetres()) : json(nullptr)},
      {"volumeStatus", volume.statusName()},
      {"inwardFacing", volume.inwardFacing()},
      {"areaMm2", finiteOrNull(mesh.surfaceArea())}};
}

json describeSegments(const std::vector<Segment>& segments) {
  json list = json::array();
  for (const Segment& segment : segments) {
    json entry = describeMesh(*segment.mesh);
    entry["name"] = segment.name;
    if (!segment.terminologyCode.empty()) entry["terminology"] = segment.terminologyCode;
    list.push_back(std::move(entry));
  }
  return list;
}

// The scan's warnings; throws the scan's error when it found no series at all.
std::vector<DicomSeriesEntry> scanDicom(const DicomSeriesReader& reader, const std::string& path,
                                        Diagnostics& diagnostics) {
  Diagnostics scanned;
  std::vector<DicomSeriesEntry> entries = reader.scan(path, scanned);
  std::optional<Diagnostic> error;
  for (const Diagnostic& item : scanned.items()) {
    if (item.severity == Severity::Error && !error) {
      error = item;
    } else {
      diagnostics.add(item);
    }
  }
  if (entries.empty())
    throw LoadError(error ? *error : Diagnostic::of<DiagnosticCode::NoImageSeries>(path));
  if (error) diagnostics.add(*error);
  return entries;
}

json describeDicom(const std::string& path, Diagnostics& diagnostics) {
  const DicomSeriesReader reader;
  json series = json::array();
  for (const DicomSeriesEntry& entry : scanDicom(reader, path, diagnostics)) {
    json item = describeVolume(reader.read(path, entry.key, diagnostics));
    item["key"] = entry.key;
    series.push_back(std::move(item));
  }
  return series;
}

json describePath(const std::string& path, InputKind kind, Diagnostics& diagnostics) {
  json result{{"path", path}, {"kind", InputClassifier::name(kind)}};
  switch (kind) {
    case InputKind::Dicom: result["series"] = describeDicom(path, diagnostics); break;
    case InputKind::VolumeFile:
      result["series"] = json::array({describeVolume(VolumeFileReader::read(path, diagnostics))});
      break;
    case InputKind::MeshFile:
      result["mesh"] = describeMesh(MeshFileReader::read(path, diagnostics));
      break;
    case InputKind::Segmentation:
      result["segments"] = describeSegments(SegmentationReader::read(path, diagnostics));
      break;
    case InputKind::CaseFile: {
      const std::string caseFile = InputClassifier::caseFileFor(path);
      if (caseFile != path) result["caseFile"] = caseFile;
      const Case loaded = CaseLoader::open({caseFile}, diagnostics);
      result["name"] = loaded.name;
      if (loaded.volume) result["series"] = json::array({describeVolume(*loaded.volume)});
      result["segments"] = describeSegments(loaded.segments);
      break;
    }
    case InputKind::Unknown: (void)CaseLoader::open({path}, diagnostics); break;  // throws why
  }
  return result;
}

json diagnosticsToJson(const Diagnostics& diagnostics) {
  json list = json::array();
  for (const Diagnostic& d : diagnostics.items()) {
    list.push_back({{"severity", severityName(d.severity)},
                    {"code", codeName(d.code)},
                    {"file", d.file},
                    {"message", describe(d)}});
  }
  return list;
}

std::string formatVector(const json& values, int precision) {
  std::ostringstream text;
  text.setf(std::ios::fixed);
  text.precision(precision);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) text << " x ";
    text << values[i].get<double>();
  }
  return text.str();
}

void printVolumeText(const json& volume) {
  const std::string key = volume.value("key", std::string());
  std::cout << (key.empty() ? std::string("  image") : "  series " + UidLabel::of(key)) << " ("
            << volume["format"].get<std::string>()
            << (volume["modality"].get<std::string>().empty()
                    ? ""
                    : ", " + volume["modality"].get<std::string>())
            << ")\n";
  std::cout << "    dimensions: " << formatVector(volume["dimensions"], 0) << "\n";
  std::cout << "    spacing mm: " << formatVector(volume["spacing"], 4) << "\n";
  std::cout << "    index->patient (LPS mm):\n";
  for (const json& row : volume["indexToPatient"]) {
    std::ostringstream line;
    line.setf(std::ios::fixed);
    line.precision(4);
    for (const json& value : row) line << " " << value.get<double>();
    std::cout << "     " << line.str() << "\n";
  }
  std::cout << "    value range: " << volume["valueRange"][0] << " .. " << volume["valueRange"][1]
            << " " << volume["valueUnit"].get<std::string>() << "\n";
}

// "12345 mm3", or why there is no figure; never a number made from NaN or a cast that overflowed.
std::string volumeText(const json& mesh) {
  const std::string status = mesh["volumeStatus"].get<std::string>();
  if (status == "open-surface") return "unknown (open surface)";
  if (status == "empty") return "none (no triangles)";
  if (status == "folded") return "unknown (the surface folds over itself)";
  if (status != "measured" || !mesh["volumeMm3"].is_number())
    return "unknown (coordinates not finite)";
  const double mm3 = mesh["volumeMm3"].get<double>();
  std::array<char, 64> text{};
  std::snprintf(text.data(), text.size(), mm3 < 1e12 ? "%.0f mm3" : "%.3g mm3", mm3);
  return std::string(text.data()) +
         (mesh["inwardFacing"].get<bool>() ? " (triangles face inward)" : "");
}

void printText(const json& result) {
  std::cout << result["path"].get<std::string>() << ": " << result["kind"].get<std::string>()
            << "\n";
  if (result.contains("caseFile"))
    std::cout << "  case file: " << result["caseFile"].get<std::string>() << "\n";
  for (const json& volume : result.value("series", json::array())) printVolumeText(volume);
  if (result.contains("mesh")) {
    std::cout << "  triangles: " << result["mesh"]["triangles"] << "\n";
    std::cout << "  volume: " << volumeText(result["mesh"]) << "\n";
  }
  for (const json& segment : result.value("segments", json::array())) {
    std::cout << "  segment " << segment["name"].get<std::string>() << ": " << segment["triangles"]
              << " triangles, volume " << volumeText(segment) << "\n";
  }
  for (const json& warning : result.value("warnings", json::array())) {
    std::cout << "  " << warning["message"].get<std::string>() << "\n";
  }
}

}  // namespace

int runInfo(const std::vector<std::string>& paths, bool asJson) {
  json all = json::array();
  bool failed = false;
  for (const std::string& path : paths) {
    Diagnostics diagnostics;
    json result{{"path", path}};
    try {
      // The kind first, so that a file that fails to load still says what it was taken for.
      const InputKind kind = InputClassifier::classify(path);
      result["kind"] = InputClassifier::name(kind);
      result = describePath(path, kind, diagnostics);
    } catch (const LoadError& error) {
      result["error"] = describe(error.diagnostic());
      result["errorCode"] = codeName(error.diagnostic().code);
      failed = true;
    } catch (const std::exception& error) {
      result["error"] = std::string("error: ") + path + ": " + error.what();
      failed = true;
    }
    result["warnings"] = diagnosticsToJson(diagnostics);
    if (!asJson) {
      if (result.contains("error")) {
        // The warnings say what was skipped on the way to the error.
        std::cerr << result["error"].get<std::string>() << "\n";
        for (const json& warning : result["warnings"]) {
          std::cerr << "  " << warning["message"].get<std::string>() << "\n";
        }
      } else {
        printText(result);
      }
    }
    all.push_back(std::move(result));
  }
  if (asJson) std::cout << all.dump(2) << "\n";
  return failed ? 1 : 0;
}

}  // namespace diaphane::app
