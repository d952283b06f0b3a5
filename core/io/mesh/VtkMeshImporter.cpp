#include "io/mesh/VtkMeshImporter.h"

#include <vtkAlgorithm.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPLYReader.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>
#include <vtkXMLPolyDataReader.h>
#include <mutex>

#include "model/LoadError.h"

namespace diaphane {

namespace {

// Swallows everything VTK would print; errors reach us through ErrorObserver instead.
class SilentOutputWindow : public vtkOutputWindow {
 public:
  static SilentOutputWindow* New();
  vtkTypeMacro(SilentOutputWindow, vtkOutputWindow) void DisplayText(const char*) override {}
  void DisplayErrorText(const char*) override {}
  void DisplayWarningText(const char*) override {}
  void DisplayGenericWarningText(const char*) override {}
  void DisplayDebugText(const char*) override {}
};
vtkStandardNewMacro(SilentOutputWindow)

    void silenceVtkOutput() {
  static std::once_flag once;
  std::call_once(once, [] {
    vtkNew<SilentOutputWindow> window;
    vtkOutputWindow::SetInstance(window);
    vtkLogger::SetStderrVerbosity(
        vtkLogger::VERBOSITY_OFF);  // VTK 9 also logs errors through loguru
  });
}

// Records the first error and warning an algorithm raises. With an observer attached,
// vtkErrorMacro and vtkWarningMacro invoke it instead of printing.
class ErrorObserver : public vtkCommand {
 public:
  static ErrorObserver* New() { return new ErrorObserver; }
  void Execute(vtkObject*, unsigned long event, void* callData) override {
    const std::string text = callData != nullptr ? static_cast<const char*>(callData) : "";
    if (event == vtkCommand::ErrorEvent && !failed) {
      failed = true;
      message = text;
    }
    if (event == vtkCommand::WarningEvent && !warned) {
      warned = true;
      warning = text;
    }
  }
  bool failed = false;
  bool warned = false;
  std::string message;
  std::string warning;
};

vtkSmartPointer<vtkAlgorithm> makeReader(const std::string& path, MeshFormat format) {
  switch (format) {
    case MeshFormat::Stl: {
      auto reader = vtkSmartPointer<vtkSTLReader>::New();
      reader->SetFileName(path.c_str());
      return reader;
    }
    case MeshFormat::Ply: {
      auto reader = vtkSmartPointer<vtkPLYReader>::New();
      reader->SetFileName(path.c_str());
      return reader;
    }
    case MeshFormat::VtkLegacy: {
      auto reader = vtkSmartPointer<vtkPolyDataReader>::New();
      reader->SetFileName(path.c_str());
      return reader;
    }
    case MeshFormat::Vtp: {
      auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
      reader->SetFileName(path.c_str());
      return reader;
    }
    default: throw LoadError(Diagnostic::of<DiagnosticCode::UnknownFormat>(path));
  }
}

// VTK's messages carry the source file and line first; keep the part after the last ": ".
std::string shortReason(const std::string& message) {
  std::string text = message;
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  const auto cut = text.rfind(": ");
  return cut == std::string::npos ? text : text.substr(cut + 2);
}

Mesh toMesh(vtkPolyData& data) {
  Mesh mesh;
  const vtkIdType pointCount = data.GetNumberOfPoints();
  mesh.positions.reserve(static_cast<std::size_t>(pointCount));
  for (vtkIdType i = 0; i < pointCount; ++i) {
    double p[3];
    data.GetPoint(i, p);
    mesh.positions.emplace_back(static_cast<float>(p[0]), static_cast<float>(p[1]),
                                static_cast<float>(p[2]));
  }
  vtkCellArray* polys = data.GetPolys();
  vtkNew<vtkIdList> cell;
  for (polys->InitTraversal(); polys->GetNextCell(cell) != 0;) {
    if (cell->GetNumberOfIds() != 3) continue;  // the triangle filter leaves only triangles
    for (vtkIdType c = 0; c < 3; ++c)
      mesh.indices.push_back(static_cast<std::uint32_t>(cell->GetId(c)));
  }
  vtkDataArray* normals = data.GetPointData()->GetNormals();
  if (normals != nullptr && normals->GetNumberOfTuples() == pointCount &&
      normals->GetNumberOfComponents() == 3) {
    mesh.normals.reserve(mesh.positions.size());
    for (vtkIdType i = 0; i < pointCount; ++i) {
      const double* n = normals->GetTuple3(i);
      mesh.normals.emplace_back(static_cast<float>(n[0]), static_cast<float>(n[1]),
                                static_cast<float>(n[2]));
    }
  }
  return mesh;
}

}  // namespace

Mesh VtkMeshImporter::import(const std::string& path, MeshFormat format, Diagnostics& diagnostics) {
  silenceVtkOutput();
  vtkSmartPointer<vtkAlgorithm> reader = makeReader(path, format);
  vtkNew<ErrorObserver> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->AddObserver(vtkCommand::WarningEvent, errors);
  vtkNew<vtkTriangleFilter>
      triangles;  // polygons and strips to triangles; lines and vertices dropped
  triangles->AddObserver(vtkCommand::ErrorEvent, errors);
  triangles->SetInputConnection(reader->GetOutputPort());
  triangles->PassLinesOff();
  triangles->PassVertsOff();
  triangles->Update();
  if (errors->failed || reader->GetErrorCode() != 0) {
    throw LoadError(
        Diagnostic::of<DiagnosticCode::Malformed>(path, {"reason", shortReason(errors->message)}));
  }
  vtkPolyData* output = triangles->GetOutput();
  if (output == nullptr)
    throw LoadError(Diagnostic::of<DiagnosticCode::Malformed>(path, {"reason", "no poly data"}));
  Mesh mesh = toMesh(*output);
  // Reader warnings mean a mismatch between declared and present data (e.g. a truncated file):
  // fatal when nothing usable came out, else reported with what was read.
  if (errors->warned) {
    if (mesh.triangleCount() == 0) {
      throw LoadError(Diagnostic::of<DiagnosticCode::Malformed>(
          path, {"reason", shortReason(errors->warning)}));
    }
    diagnostics.warn(
        Diagnostic::of<DiagnosticCode::Malformed>(path, {"reason", shortReason(errors->warning)}));
  }
  return mesh;
}

}  // namespace diaphane
