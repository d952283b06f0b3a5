#pragma once
// The camera as JSON: {"position": [x, y, z], "focalPoint": [x, y, z], "viewUp": [x, y, z],
// "viewAngle": degrees}, in patient LPS millimetres. The same object is the case file's
// "visualState.camera" and a file of its own (`diaphane render --camera FILE.json`); both go
// through fromJson, so they accept and refuse the same things. Missing keys keep the defaults
// of Camera; unknown keys are ignored, as in the case file.
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>

#include "model/Camera.h"
#include "model/Diagnostic.h"

namespace diaphane {

class CameraFile {
 public:
  static constexpr std::uint64_t kMaxFileBytes = 1ULL << 20;  // a camera is a few lines

  // Reads a camera file. Throws LoadError naming the file: FileNotFound, FileUnreadable, or
  // Malformed (too large, bad JSON, a bad or missing value).
  static Camera read(const std::string& path);
  // Parses the text of a camera file; errors are LoadError(Malformed) naming `fileForErrors`.
  static Camera fromJsonText(const std::string& text, const std::string& fileForErrors);
  // Pretty-printed, ending with a newline; fromJsonText gives back the same camera exactly.
  static std::string toJsonText(const Camera& camera);

  // The camera object inside a larger document. `where` is its key path in messages; errors are
  // LoadError(code) naming `fileForErrors`, so the case file reports them as its own.
  static Camera fromJson(const nlohmann::json& object, const std::string& fileForErrors,
                         ReasonCode code = DiagnosticCode::Malformed,
                         const std::string& where = "camera");
  static nlohmann::json toJson(const Camera& camera);
};

}  // namespace diaphane
