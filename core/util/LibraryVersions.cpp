#include "util/LibraryVersions.h"

#include <assimp/version.h>
#include <dcmtk/dcmdata/dcuid.h>
#include <openjpeg.h>
#include <vtkVersion.h>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace diaphane {
namespace {

std::string dotted(unsigned major, unsigned minor, unsigned patch) {
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(patch);
}

}  // namespace

std::vector<std::pair<std::string, std::string>> libraryVersions() {
  return {{"DCMTK", OFFIS_DCMTK_VERSION_STRING},
          {"OpenJPEG", opj_version()},
          {"Assimp", dotted(aiGetVersionMajor(), aiGetVersionMinor(), aiGetVersionPatch())},
          {"VTK", vtkVersion::GetVTKVersion()},
          {"GLM", dotted(GLM_VERSION_MAJOR, GLM_VERSION_MINOR, GLM_VERSION_PATCH)},
          {"nlohmann-json", dotted(NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
                                   NLOHMANN_JSON_VERSION_PATCH)}};
}

}  // namespace diaphane
