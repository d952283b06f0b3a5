#pragma once
// Turns what the user points at into a Case: a case file, or any mix of one image (DICOM folder
// or file, volume file), mesh files and segmentations.
#include <string>
#include <vector>

#include "io/LoadOptions.h"
#include "model/Case.h"
#include "model/Diagnostics.h"

namespace diaphane {

class CaseLoader {
 public:
  // Throws LoadError naming the file when an input cannot be loaded; warnings go to
  // `diagnostics`. Nothing is half-applied: the caller gets a whole Case or an error.
  static Case open(const std::vector<std::string>& paths, Diagnostics& diagnostics,
                   const LoadOptions& options = {});
  // Loads the volume and segment meshes a manifest names (CaseFile::readManifest).
  static void loadSources(Case& manifest, Diagnostics& diagnostics,
                          const LoadOptions& options = {});
  // The image at `path` (DICOM folder/file or volume file); `seriesKey` picks a DICOM series.
  static Volume loadVolume(const std::string& path, const std::string& seriesKey,
                           Diagnostics& diagnostics, const LoadOptions& options = {});
};

}  // namespace diaphane
