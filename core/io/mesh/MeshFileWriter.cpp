#include "io/mesh/MeshFileWriter.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include "model/LoadError.h"
#include "util/AtomicFileWriter.h"

namespace diaphane {
namespace {

vtkNew<vtkPolyData> toPolyData(const Mesh& mesh) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.positions.size()));
  vtkNew<vtkFloatArray> normals;
  normals->SetName("Normals");
  normals->SetNumberOfComponents(3);
  normals->SetNumberOfTuples(static_cast<vtkIdType>(mesh.normals.size()));
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const auto id = static_cast<vtkIdType>(v);
    const glm::dvec3 position(mesh.positions[v]);  // VTK takes doubles
    points->SetPoint(id, position.x, position.y, position.z);
    if (v < mesh.normals.size()) {
      const glm::dvec3 normal(mesh.normals[v]);
      normals->SetTuple3(id, normal.x, normal.y, normal.z);
    }
  }
  vtkNew<vtkCellArray> triangles;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const vtkIdType corners[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    triangles->InsertNextCell(3, corners);
  }
  vtkNew<vtkPolyData> polyData;
  polyData->SetPoints(points);
  polyData->SetPolys(triangles);
  if (mesh.normals.size() == mesh.positions.size()) polyData->GetPointData()->SetNormals(normals);
  return polyData;
}

}  // namespace

void MeshFileWriter::writeVtp(const Mesh& mesh, const std::string& path) {
  const vtkNew<vtkPolyData> polyData = toPolyData(mesh);
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputData(polyData);
  writer->SetDataModeToBinary();
  writer->SetCompressorTypeToZLib();
  writer->WriteToOutputStringOn();
  if (writer->Write() != 1) {
    throw LoadError(Diagnostic::of<DiagnosticCode::WriteFailed>(
        path, {"reason", "VTK could not encode the mesh"}));
  }
  AtomicFileWriter::write(path, writer->GetOutputString());
}

}  // namespace diaphane
