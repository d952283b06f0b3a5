#pragma once
// The case file: a JSON manifest naming the volume source, the segments (mesh or mask source,
// name, colour, opacity, visibility) and the visual state. Paths are stored relative to the
// file. The format is documented in docs/case-file.md.
#include <string>

#include "model/Case.h"
#include "model/Diagnostics.h"

namespace diaphane {

class CaseFile {
 public:
  static constexpr int kFormatVersion = 1;

  // Parses the manifest: sources become absolute paths, segment meshes stay null, and the
  // visual state is filled. Throws LoadError(CaseFileInvalid) naming the file and the problem.
  static Case readManifest(const std::string& path, Diagnostics& diagnostics);
  // Serialises the manifest of `shownCase` with paths relative to the folder of `path`.
  static std::string toJson(const Case& shownCase, const std::string& path);
  // Writes atomically (temporary file, then rename); the old file survives any failure.
  static void write(const Case& shownCase, const std::string& path);
  // True for a readable JSON file whose "format" is "diaphane-case".
  static bool looksLikeCaseFile(const std::string& path);
};

}  // namespace diaphane
