#include "SkullCase.h"

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <vector>

#include "geometry/SurfaceExtractor.h"
#include "io/CaseFile.h"
#include "io/CaseLoader.h"
#include "io/mesh/MeshFileWriter.h"

namespace diaphane::bench {
namespace {

namespace fs = std::filesystem;

// The raw extraction of this series at this threshold gives about 7.1 M triangles.
constexpr double kRawTriangles = 7.1e6;

Volume boneMask(const Volume& ct) {
  std::vector<std::int16_t> mask(ct.voxels().size());
  for (std::size_t i = 0; i < mask.size(); ++i) {
    mask[i] = ct.voxels()[i] >= SkullCase::kBoneHu ? std::int16_t{1} : std::int16_t{0};
  }
  return {ct.dimensions(), ct.indexToPatient(), std::move(mask)};
}

}  // namespace

std::string SkullCase::ensure(const std::string& seriesFolder, const std::string& folder) {
  const fs::path caseFile = fs::path(folder) / "skull-400k.diaphane.json";
  if (fs::exists(caseFile)) return caseFile.string();
  Diagnostics diagnostics;
  Case skull = CaseLoader::open({seriesFolder}, diagnostics);
  if (!skull.volume) throw std::runtime_error("no volume in " + seriesFolder);
  SurfaceOptions options;
  options.decimateTargetReduction = 1.0 - kTargetTriangles / kRawTriangles;
  auto mesh =
      std::make_shared<Mesh>(SurfaceExtractor::extract(boneMask(*skull.volume), 0, options));
  fs::create_directories(fs::path(folder) / "meshes");
  const fs::path meshFile = fs::path(folder) / "meshes" / "skull.vtp";
  MeshFileWriter::writeVtp(*mesh, meshFile.string());
  Segment segment;
  segment.name = "Skull";
  segment.source =
      SegmentSource{SegmentSourceKind::MeshFile, fs::absolute(meshFile).string(), 0, ""};
  segment.defaultColor = glm::vec3(0.9F, 0.87F, 0.78F);
  segment.mesh = mesh;
  skull.name = "Philips head phantom with its skull";
  skull.segments = {segment};
  skull.syncAppearances();
  skull.visualState.segments[0].opacity = 1.0F;
  CaseFile::write(skull, caseFile.string());
  return caseFile.string();
}

}  // namespace diaphane::bench
