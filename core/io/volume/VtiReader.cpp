#include "io/volume/VtiReader.h"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkMatrix3x3.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkType.h>
#include <vtkXMLImageDataReader.h>

#include <array>
#include <limits>
#include <regex>
#include <sstream>

#include "io/volume/FileBytes.h"
#include "io/volume/GzipInflater.h"
#include "io/volume/ScalarType.h"
#include "io/volume/VoxelConverter.h"
#include "model/LoadError.h"
#include "util/MemoryBudget.h"

namespace diaphane {
namespace {

struct ErrorSink {
  std::string message;
  bool failed = false;
};

void onVtkError(vtkObject* /*caller*/, unsigned long /*event*/, void* clientData, void* callData) {
  auto* sink = static_cast<ErrorSink*>(clientData);
  sink->failed = true;
  if (callData != nullptr && sink->message.empty()) {
    sink->message = static_cast<const char*>(callData);
  }
}

bool scalarTypeOf(int vtkType, ScalarType& type) {
  switch (vtkType) {
    case VTK_CHAR:
    case VTK_SIGNED_CHAR: type = ScalarType::Int8; return true;
    case VTK_UNSIGNED_CHAR: type = ScalarType::UInt8; return true;
    case VTK_SHORT: type = ScalarType::Int16; return true;
    case VTK_UNSIGNED_SHORT: type = ScalarType::UInt16; return true;
    case VTK_INT: type = ScalarType::Int32; return true;
    case VTK_UNSIGNED_INT: type = ScalarType::UInt32; return true;
    case VTK_LONG: type = sizeof(long) == 8 ? ScalarType::Int64 : ScalarType::Int32; return true;
    case VTK_UNSIGNED_LONG:
      type = sizeof(long) == 8 ? ScalarType::UInt64 : ScalarType::UInt32;
      return true;
    case VTK_LONG_LONG:
    case VTK_ID_TYPE: type = ScalarType::Int64; return true;
    case VTK_UNSIGNED_LONG_LONG: type = ScalarType::UInt64; return true;
    case VTK_FLOAT: type = ScalarType::Float32; return true;
    case VTK_DOUBLE: type = ScalarType::Float64; return true;
    default: return false;
  }
}

// Checks the WholeExtent that the XML header declares before VTK allocates anything.
void precheck(const std::string& path) {
  const std::uint64_t fileSize = FileBytes::size(path);
  const auto prefix = FileBytes::readPrefix(path, 1 << 16);
  const std::string text(prefix.begin(), prefix.end());
  if (text.find("<VTKFile") == std::string::npos ||
      text.find("type=\"ImageData\"") == std::string::npos) {
    throw LoadError(Diagnostic::of<DiagnosticCode::Malformed>(
        path, {"reason", "not a VTK XML ImageData file"}));
  }
  static const std::regex extentPattern("WholeExtent=\"([^\"]*)\"");
  std::smatch match;
  if (!std::regex_search(text, match, extentPattern)) {
    throw LoadError(Diagnostic::of<DiagnosticCode::Malformed>(path, {"reason", "no WholeExtent"}));
  }
  std::istringstream stream(match[1].str());
  std::array<long long, 6> e{};
  for (auto& v : e) {
    if (!(stream >> v)) {
      throw LoadError(
          Diagnostic::of<DiagnosticCode::Malformed>(path, {"reason", "bad WholeExtent"}));
    }
  }
  std::array<std::uint64_t, 3> n{};
  for (std::size_t a = 0; a < 3; ++a) {
    const long long count = e[2 * a + 1] - e[2 * a] + 1;
    if (count <= 0 || count > std::numeric_limits<int>::max()) {
      throw LoadError(Diagnostic::of<DiagnosticCode::Malformed>(
          path, {"reason", "WholeExtent gives a non-positive or huge size"}));
    }
    n[a] = static_cast<std::uint64_t>(count);
  }
  const std::uint64_t voxels =
      MemoryBudget::checkedProduct({n[0], n[1], n[2], 2}, path, "int16 volume") / 2;
  // At least one byte per voxel, possibly zlib-compressed by the writer.
  GzipInflater::requirePlausible(voxels, fileSize, path, "voxel data");
}

}  // namespace

Volume VtiReader::read(const std::string& path, Diagnostics& diagnostics,
                       const LoadOptions& options) {
  options.report(0.0, path);
  precheck(path);

  ErrorSink sink;
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(onVtkError);
  callback->SetClientData(&sink);
  vtkNew<vtkXMLImageDataReader> reader;
  reader->AddObserver(vtkCommand::ErrorEvent, callback);
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  if (sink.failed || image == nullptr) {
    throw LoadError(Diagnostic::of<DiagnosticCode::DecodeFailed>(
        path, {"reason", sink.message.empty() ? "VTK reader failed" : sink.message}));
  }
  options.report(0.6, path);

  std::array<int, 6> extent{};
  image->GetExtent(extent.data());
  const glm::ivec3 dims(extent[1] - extent[0] + 1, extent[3] - extent[2] + 1,
                        extent[5] - extent[4] + 1);
  vtkDataArray* array = image->GetPointData()->GetScalars();
  if (array == nullptr && image->GetPointData()->GetNumberOfArrays() > 0) {
    array = image->GetPointData()->GetArray(0);
  }
  if (array == nullptr || dims.x <= 0 || dims.y <= 0 || dims.z <= 0) {
    throw LoadError(Diagnostic::of<DiagnosticCode::UnsupportedPixelData>(
        path, {"reason", "no point data array in the image"}));
  }
  ScalarType type = ScalarType::UInt8;
  if (!scalarTypeOf(array->GetDataType(), type)) {
    throw LoadError(Diagnostic::of<DiagnosticCode::UnsupportedPixelData>(
        path, {"reason", std::string("VTK data type ") + array->GetDataTypeAsString()}));
  }
  const auto components = static_cast<std::uint64_t>(array->GetNumberOfComponents());
  if (components > 1) {
    diagnostics.warn(Diagnostic::of<DiagnosticCode::UnsupportedPixelData>(
        path, {"reason", "multi-component array; only component 0 is read"}));
  }
  const auto nx = static_cast<std::uint64_t>(dims.x);
  const auto ny = static_cast<std::uint64_t>(dims.y);
  const auto tuples = static_cast<std::uint64_t>(array->GetNumberOfTuples());
  if (tuples != nx * ny * static_cast<std::uint64_t>(dims.z) || components == 0) {
    throw LoadError(Diagnostic::of<DiagnosticCode::SizeMismatch>(
        path,
        {"reason", "array has " + std::to_string(tuples) + " tuples for " +
                       std::to_string(nx * ny * static_cast<std::uint64_t>(dims.z)) + " points"}));
  }
  std::uint64_t clamped = 0;
  const auto* bytes = static_cast<const unsigned char*>(array->GetVoidPointer(0));
  auto voxels = VoxelConverter::toInt16(
      bytes, tuples * components * scalarTypeSize(type), type, false, dims,
      {components, components * nx, components * nx * ny}, {}, path, clamped);
  VoxelConverter::reportClamped(clamped, path, diagnostics);

  std::array<double, 3> origin{};
  std::array<double, 3> spacing{};
  image->GetOrigin(origin.data());
  image->GetSpacing(spacing.data());
  vtkMatrix3x3* direction = image->GetDirectionMatrix();
  glm::dmat4 m(1.0);
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) {
      m[c][r] = direction->GetElement(r, c) * spacing[static_cast<std::size_t>(c)];
    }
  }
  const glm::dvec3 start(extent[0], extent[2], extent[4]);
  const glm::dvec3 first = glm::dvec3(origin[0], origin[1], origin[2]) + glm::dmat3(m) * start;
  m[3] = glm::dvec4(first, 1.0);
  if (std::abs(glm::determinant(glm::dmat3(m))) < 1e-12) {
    throw LoadError(Diagnostic::of<DiagnosticCode::Malformed>(
        path, {"reason", "spacing or direction is degenerate"}));
  }
  Volume volume(dims, m, std::move(voxels));
  volume.info.sourceFormat = "VTI";
  volume.info.valueUnit = "";
  volume.info.fileCount = 1;
  options.report(1.0, path);
  return volume;
}

}  // namespace diaphane
