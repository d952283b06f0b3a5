#pragma once
// Small, valid files of every format the fuzz targets read, built in code: the generated half of
// the seed corpora (the other half is real DICOM from ../shared/data, see scripts/run-fuzz.sh),
// and the sources that fuzz_case_file's manifests can name. Each is a few voxels or a cube, so
// the fuzzer mutates headers rather than data.
#include <map>
#include <string>
#include <vector>

namespace diaphane {

class FuzzSampleFiles {
 public:
  using Files = std::map<std::string, std::string>;  // file name -> bytes

  // Seeds per target name (fuzz_nifti, fuzz_mesh_stl, ...); names carry the extension.
  static std::map<std::string, Files> seedsByTarget();
  // Written beside a fuzzed case file so that its sources can resolve: box.stl, box.obj,
  // tiny.nrrd, labels.nii.gz.
  static Files caseSources();
};

}  // namespace diaphane
