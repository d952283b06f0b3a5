#pragma once
// Decides what a path the user gave holds, so that one "open" accepts any of them.
#include <string>
#include <vector>

namespace diaphane {

enum class InputKind { CaseFile, Dicom, VolumeFile, Segmentation, MeshFile, Unknown };

class InputClassifier {
 public:
  // A folder that holds a case file (*.diaphane.json) is a case, whatever else it holds: the
  // case names its image and meshes, which would otherwise be read as a mask folder.
  static InputKind classify(const std::string& path);
  static const char* name(InputKind kind);
  // The case files directly inside `folder`, sorted; empty when it is not a folder.
  static std::vector<std::string> caseFilesIn(const std::string& folder);
  // The case file to open for a path classified CaseFile: the path itself, or the one case file
  // of a folder. Throws LoadError(CaseFolderAmbiguous) naming them when a folder holds several.
  static std::string caseFileFor(const std::string& path);
};

}  // namespace diaphane
