#include "MakeCaseCommand.h"

#include <cctype>
#include <filesystem>
#include <iostream>

#include "io/CaseFile.h"
#include "io/CaseLoader.h"
#include "io/mesh/MeshFileWriter.h"
#include "model/LoadError.h"

namespace diaphane::app {
namespace {

namespace fs = std::filesystem;

std::string fileSlug(const std::string& name) {
  std::string slug;
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    slug += std::isalnum(u) != 0 ? static_cast<char>(std::tolower(u)) : '_';
  }
  return slug.empty() ? std::string("segment") : slug;
}

void writeMeshes(Case& result, const fs::path& meshFolder) {
  fs::create_directories(meshFolder);
  for (Segment& segment : result.segments) {
    if (segment.source.kind == SegmentSourceKind::MeshFile) continue;
    const fs::path file = meshFolder / (fileSlug(segment.name) + ".vtp");
    MeshFileWriter::writeVtp(*segment.mesh, file.string());
    segment.source = SegmentSource{SegmentSourceKind::MeshFile, file.string(), 0, ""};
  }
}

}  // namespace

int runMakeCase(const std::string& output, const std::vector<std::string>& inputs,
                const std::string& name) {
  Diagnostics diagnostics;
  try {
    Case result = CaseLoader::open(inputs, diagnostics);
    if (!name.empty()) result.name = name;
    const fs::path target = fs::absolute(output);
    writeMeshes(result, target.parent_path() / "meshes");
    CaseFile::write(result, target.string());
    for (const Diagnostic& warning : diagnostics.items()) std::cerr << describe(warning) << "\n";
    std::cout << "wrote " << output << " with " << result.segments.size() << " segments\n";
    return 0;
  } catch (const LoadError& error) {
    std::cerr << describe(error.diagnostic()) << "\n";
  } catch (const std::exception& error) {
    std::cerr << "error: " << error.what() << "\n";
  }
  return 1;
}

}  // namespace diaphane::app
