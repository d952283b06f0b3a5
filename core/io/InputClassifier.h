#pragma once
// Decides what a path the user gave holds, so that one "open" accepts any of them.
#include <string>

namespace diaphane {

enum class InputKind { CaseFile, Dicom, VolumeFile, Segmentation, MeshFile, Unknown };

class InputClassifier {
 public:
  static InputKind classify(const std::string& path);
  static const char* name(InputKind kind);
};

}  // namespace diaphane
