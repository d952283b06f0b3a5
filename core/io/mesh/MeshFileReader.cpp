#include "io/mesh/MeshFileReader.h"

#include <filesystem>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>

#include "io/mesh/AssimpMeshImporter.h"
#include "io/mesh/MeshFilePrecheck.h"
#include "io/mesh/MeshFormat.h"
#include "io/mesh/VtkMeshImporter.h"
#include "model/LoadError.h"
#include "util/MemoryBudget.h"

namespace diaphane {

namespace fs = std::filesystem;

namespace {

// The part of the file where each format keeps its header text.
std::string headerText(const std::string& path, MeshFormat format) {
  std::ifstream stream(path, std::ios::binary);
  std::string text(65536, '\0');
  stream.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(stream.gcount()));
  switch (format) {
    case MeshFormat::Stl:  // binary: the 80-byte header; ASCII: the "solid ..." line
      return text.substr(0, text.rfind("solid", 0) == 0 ? text.find('\n') : 80);
    case MeshFormat::Ply: return text.substr(0, text.find("end_header"));
    case MeshFormat::VtkLegacy: {  // the second line is the free-text header
      const auto first = text.find('\n');
      return first == std::string::npos ? text : text.substr(0, text.find('\n', first + 1));
    }
    case MeshFormat::Vtp:
    case MeshFormat::Obj: return text;
    default: return {};
  }
}

// RAS -> LPS: negate x and y (a rotation by 180 degrees about z; no change of winding).
const glm::dmat4 kRasToLps = glm::scale(glm::dmat4(1.0), glm::dvec3(-1.0, -1.0, 1.0));

// glTF (metres, +Y up, +Z forward, +X the model's left) -> LPS millimetres:
// x_L = x, y_P = -z, z_S = y, times 1000. Columns are the images of the glTF axes.
const glm::dmat4 kGltfToLps =
    glm::dmat4(glm::dvec4(1000.0, 0.0, 0.0, 0.0), glm::dvec4(0.0, 0.0, 1000.0, 0.0),
               glm::dvec4(0.0, -1000.0, 0.0, 0.0), glm::dvec4(0.0, 0.0, 0.0, 1.0));

void checkFile(const std::string& path) {
  std::error_code error;
  if (!fs::is_regular_file(path, error))
    throw LoadError(Diagnostic::of<DiagnosticCode::FileNotFound>(path));
  const auto size = fs::file_size(path, error);
  if (error)
    throw LoadError(
        Diagnostic::of<DiagnosticCode::FileUnreadable>(path, {"reason", error.message()}));
  if (size == 0) {
    throw LoadError(Diagnostic::of<DiagnosticCode::Truncated>(
        path, {"what", "mesh"}, {"expected", "at least one triangle"}, {"actual", "0 bytes"}));
  }
  // A reader holds at most a few times the file in memory (text formats expand less than that).
  MemoryBudget::require(static_cast<std::uint64_t>(size) * 4U, path, "mesh");
}

MeshSpace resolveSpace(const std::string& path, MeshFormat format, const MeshReadOptions& options) {
  if (options.space != MeshSpace::FromFile) return options.space;
  const MeshSpace declared =
      format == MeshFormat::Gltf ? MeshSpace::FromFile : MeshFileReader::declaredSpace(path);
  return declared == MeshSpace::Ras ? MeshSpace::Ras : MeshSpace::Lps;
}

}  // namespace

bool MeshFileReader::canRead(const std::string& path) {
  return MeshFormatDetector::fromPath(path) != MeshFormat::Unknown;
}

MeshSpace MeshFileReader::declaredSpace(const std::string& path) {
  try {
    const std::string header = headerText(path, MeshFormatDetector::fromPath(path));
    if (header.find("SPACE=RAS") != std::string::npos) return MeshSpace::Ras;
    if (header.find("SPACE=LPS") != std::string::npos) return MeshSpace::Lps;
  } catch (const std::exception&) {
    // unreadable: it declares nothing
  }
  return MeshSpace::FromFile;
}

Mesh MeshFileReader::read(const std::string& path, Diagnostics& diagnostics,
                          const MeshReadOptions& options) {
  const MeshFormat format = MeshFormatDetector::fromPath(path);
  if (format == MeshFormat::Unknown)
    throw LoadError(Diagnostic::of<DiagnosticCode::UnknownFormat>(path));
  checkFile(path);
  MeshFilePrecheck::check(path, format);
  const bool assimp = format == MeshFormat::Obj || format == MeshFormat::Gltf;
  Mesh mesh = assimp ? AssimpMeshImporter::import(path)
                     : VtkMeshImporter::import(path, format, diagnostics);
  if (mesh.triangleCount() == 0) throw LoadError(Diagnostic::of<DiagnosticCode::MeshEmpty>(path));
  for (const std::uint32_t index : mesh.indices) {
    if (index >= mesh.positions.size()) {
      throw LoadError(
          Diagnostic::of<DiagnosticCode::Malformed>(path, {"reason", "vertex index out of range"}));
    }
  }
  if (format == MeshFormat::Gltf) {
    mesh.transform(kGltfToLps);
    diagnostics.inform(Diagnostic::of<DiagnosticCode::MeshUnits>(
        path, {"reason", "glTF metres converted to millimetres"}));
    diagnostics.inform(Diagnostic::of<DiagnosticCode::MeshCoordinateSystem>(
        path, {"reason",
               "glTF +Y up, +Z forward mapped to superior, anterior (LPS x = x, y = -z, z = y)"}));
  }
  const MeshSpace space = resolveSpace(path, format, options);
  if (space == MeshSpace::Ras) {
    mesh.transform(kRasToLps);
    diagnostics.inform(Diagnostic::of<DiagnosticCode::MeshCoordinateSystem>(
        path, {"reason", "RAS converted to LPS"}));
  }
  if (mesh.normals.size() != mesh.positions.size()) {
    mesh.computeNormals();
    diagnostics.inform(Diagnostic::of<DiagnosticCode::MeshNormalsComputed>(path));
  }
  return mesh;
}

}  // namespace diaphane
