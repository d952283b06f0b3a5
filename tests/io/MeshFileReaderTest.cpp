// Mesh files of every supported format, written here byte by byte (and VTP by VTK's writer), read
// back in patient LPS mm: RAS headers converted, glTF metres and axes mapped, polygons
// triangulated, normals computed when missing, broken files refused naming the file.
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>
#include <QTemporaryDir>
#include <QtTest>
#include <cstring>

#include "geometry/MeshTopology.h"
#include "io/mesh/MeshFileReader.h"
#include "model/LoadError.h"

using namespace diaphane;

namespace {

// A box from (1, 2, 3) to (11, 22, 33): corners by bits (x, y, z); six quads, counter-clockwise
// seen from outside.
const glm::dvec3 kMin(1.0, 2.0, 3.0);
const glm::dvec3 kMax(11.0, 22.0, 33.0);
const double kBoxVolume = 10.0 * 20.0 * 30.0;

glm::dvec3 corner(int i) {
  return {(i & 1) ? kMax.x : kMin.x, (i & 2) ? kMax.y : kMin.y, (i & 4) ? kMax.z : kMin.z};
}
const int kQuads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                          {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};

std::vector<std::array<int, 3>> triangles() {
  std::vector<std::array<int, 3>> result;
  for (const auto& q : kQuads) {
    result.push_back({q[0], q[1], q[2]});
    result.push_back({q[0], q[2], q[3]});
  }
  return result;
}

void writeFile(const std::string& path, const std::string& bytes) {
  QFile file(QString::fromStdString(path));
  QVERIFY(file.open(QIODevice::WriteOnly));
  file.write(bytes.data(), static_cast<qint64>(bytes.size()));
}

template <typename T>
void appendBinary(std::string& bytes, T value) {
  char raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  bytes.append(raw, sizeof(T));
}

std::string binaryStl(const std::string& headerText, bool truncate = false) {
  std::string bytes = headerText;
  bytes.resize(80, ' ');
  const auto tris = triangles();
  appendBinary<std::uint32_t>(bytes, static_cast<std::uint32_t>(tris.size()));
  for (const auto& t : tris) {
    for (int i = 0; i < 3; ++i) appendBinary<float>(bytes, 0.0F);  // facet normal, unused
    for (const int v : t) {
      const glm::dvec3 p = corner(v);
      for (int i = 0; i < 3; ++i) appendBinary<float>(bytes, static_cast<float>(p[i]));
    }
    appendBinary<std::uint16_t>(bytes, 0);
  }
  if (truncate) bytes.resize(bytes.size() / 2);
  return bytes;
}

std::string vertexLines(const char* prefix) {
  std::string text;
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 p = corner(i);
    text +=
        prefix + std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
  }
  return text;
}

std::string plyText(bool withNormals, const std::string& comment) {
  std::string text = "ply\nformat ascii 1.0\n" + comment +
                     "element vertex 8\nproperty float x\nproperty float y\nproperty float z\n";
  if (withNormals) text += "property float nx\nproperty float ny\nproperty float nz\n";
  text += "element face 6\nproperty list uchar int vertex_indices\nend_header\n";
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 p = corner(i);
    text += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z);
    if (withNormals) {
      const glm::dvec3 n = glm::normalize(p - (kMin + kMax) * 0.5);
      text += " " + std::to_string(n.x) + " " + std::to_string(n.y) + " " + std::to_string(n.z);
    }
    text += "\n";
  }
  for (const auto& q : kQuads)
    text += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) +
            " " + std::to_string(q[3]) + "\n";
  return text;
}

std::string legacyVtk(const std::string& header) {
  std::string text = "# vtk DataFile Version 3.0\n" + header +
                     "\nASCII\nDATASET POLYDATA\nPOINTS 8 float\n" + vertexLines("");
  text += "POLYGONS 6 30\n";
  for (const auto& q : kQuads)
    text += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) +
            " " + std::to_string(q[3]) + "\n";
  return text;
}

std::string objText() {
  std::string text = "# box\n" + vertexLines("v ");
  for (const auto& q : kQuads)
    text += "f " + std::to_string(q[0] + 1) + " " + std::to_string(q[1] + 1) + " " +
            std::to_string(q[2] + 1) + " " + std::to_string(q[3] + 1) + "\n";
  return text;
}

std::string base64(const std::string& bytes) {
  return QByteArray(bytes.data(), static_cast<qsizetype>(bytes.size())).toBase64().toStdString();
}

// The box in metres (coordinates / 1000), as a glTF 2.0 file with an embedded buffer.
std::string gltfText() {
  std::string buffer;
  for (int i = 0; i < 8; ++i) {
    const glm::dvec3 p = corner(i) / 1000.0;
    for (int c = 0; c < 3; ++c) appendBinary<float>(buffer, static_cast<float>(p[c]));
  }
  for (const auto& t : triangles()) {
    for (const int v : t) appendBinary<std::uint16_t>(buffer, static_cast<std::uint16_t>(v));
  }
  const std::string size = std::to_string(buffer.size());
  return R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
         R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
         R"("buffers":[{"byteLength":)" +
         size + R"(,"uri":"data:application/octet-stream;base64,)" + base64(buffer) +
         R"("}],)"
         R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":96},{"buffer":0,"byteOffset":96,"byteLength":72}],)"
         R"("accessors":[{"bufferView":0,"componentType":5126,"count":8,"type":"VEC3","min":[0.001,0.002,0.003],"max":[0.011,0.022,0.033]},)"
         R"({"bufferView":1,"componentType":5123,"count":36,"type":"SCALAR"}]})";
}

void verifyBox(const Mesh& mesh, const glm::dvec3& expectedMin, const glm::dvec3& expectedMax) {
  const Bounds box = mesh.bounds();
  QVERIFY2(glm::length(box.min - expectedMin) < 1e-3 && glm::length(box.max - expectedMax) < 1e-3,
           qPrintable(QString("bounds %1 %2 %3 .. %4 %5 %6")
                          .arg(box.min.x)
                          .arg(box.min.y)
                          .arg(box.min.z)
                          .arg(box.max.x)
                          .arg(box.max.y)
                          .arg(box.max.z)));
  QCOMPARE(mesh.triangleCount(), std::size_t{12});
  QCOMPARE(mesh.normals.size(), mesh.positions.size());
  QVERIFY(std::abs(mesh.signedVolume() - kBoxVolume) < 1e-3 * kBoxVolume);  // still outward
}

// The box in RAS coordinates seen in LPS: x and y negated.
const glm::dvec3 kRasMin(-kMax.x, -kMax.y, kMin.z);
const glm::dvec3 kRasMax(-kMin.x, -kMin.y, kMax.z);

void verifyLoadErrorNamesFile(const std::string& path, DiagnosticCode expected) {
  Diagnostics diagnostics;
  try {
    (void)MeshFileReader::read(path, diagnostics);
    QFAIL(qPrintable(QString("no error for %1").arg(path.c_str())));
  } catch (const LoadError& error) {
    QCOMPARE(codeName(error.diagnostic().code), codeName(expected));
    QVERIFY(std::string(error.what()).find(path) != std::string::npos ||
            error.diagnostic().file == path);
  }
}

}  // namespace

class MeshFileReaderTest : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  std::string path(const char* name) const { return dir_.filePath(name).toStdString(); }

 private slots:
  void stlWithRasHeaderIsConvertedToLps() {
    writeFile(path("ras.stl"), binaryStl("SPACE=RAS exported by a test"));
    QCOMPARE(MeshFileReader::declaredSpace(path("ras.stl")), MeshSpace::Ras);
    Diagnostics diagnostics;
    const Mesh mesh = MeshFileReader::read(path("ras.stl"), diagnostics);
    verifyBox(mesh, kRasMin, kRasMax);
    QCOMPARE(mesh.positions.size(), std::size_t{8});  // VTK merged the shared corners
    QVERIFY(MeshTopology::analyse(mesh).watertight());
    QVERIFY(diagnostics.has(DiagnosticCode::MeshCoordinateSystem));
    QVERIFY(diagnostics.has(DiagnosticCode::MeshNormalsComputed));
    // The user may override what the file says.
    verifyBox(MeshFileReader::read(path("ras.stl"), diagnostics, {MeshSpace::Lps}), kMin, kMax);
  }

  void silentStlIsLps() {
    writeFile(path("plain.stl"), binaryStl("binary stl"));
    QCOMPARE(MeshFileReader::declaredSpace(path("plain.stl")), MeshSpace::FromFile);
    Diagnostics diagnostics;
    verifyBox(MeshFileReader::read(path("plain.stl"), diagnostics), kMin, kMax);
    verifyBox(MeshFileReader::read(path("plain.stl"), diagnostics, {MeshSpace::Ras}), kRasMin,
              kRasMax);
  }

  void plyQuadsAreTriangulatedAndKeepTheirNormals() {
    writeFile(path("normals.ply"), plyText(true, "comment SPACE=LPS\n"));
    QCOMPARE(MeshFileReader::declaredSpace(path("normals.ply")), MeshSpace::Lps);
    Diagnostics diagnostics;
    const Mesh mesh = MeshFileReader::read(path("normals.ply"), diagnostics);
    verifyBox(mesh, kMin, kMax);
    QVERIFY(!diagnostics.has(DiagnosticCode::MeshNormalsComputed));
    const glm::dvec3 expected = glm::normalize(glm::dvec3(mesh.positions[0]) - (kMin + kMax) * 0.5);
    QVERIFY(glm::length(glm::dvec3(mesh.normals[0]) - expected) < 1e-4);
    writeFile(path("ras.ply"), plyText(false, "comment SPACE=RAS\n"));
    Diagnostics second;
    verifyBox(MeshFileReader::read(path("ras.ply"), second), kRasMin, kRasMax);
    QVERIFY(second.has(DiagnosticCode::MeshNormalsComputed));
  }

  void legacyVtkHeaderSpace() {
    writeFile(path("ras.vtk"), legacyVtk("SPACE=RAS"));
    Diagnostics diagnostics;
    verifyBox(MeshFileReader::read(path("ras.vtk"), diagnostics), kRasMin, kRasMax);
    writeFile(path("lps.vtk"), legacyVtk("a box"));
    verifyBox(MeshFileReader::read(path("lps.vtk"), diagnostics), kMin, kMax);
  }

  void vtpWrittenByVtk() {
    vtkNew<vtkPoints> points;
    for (int i = 0; i < 8; ++i) points->InsertNextPoint(corner(i).x, corner(i).y, corner(i).z);
    vtkNew<vtkCellArray> polys;
    for (const auto& q : kQuads) {
      const vtkIdType ids[4] = {q[0], q[1], q[2], q[3]};
      polys->InsertNextCell(4, ids);
    }
    vtkNew<vtkPolyData> data;
    data->SetPoints(points);
    data->SetPolys(polys);
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(path("box.vtp").c_str());
    writer->SetInputData(data);
    QCOMPARE(writer->Write(), 1);
    Diagnostics diagnostics;
    verifyBox(MeshFileReader::read(path("box.vtp"), diagnostics), kMin, kMax);
  }

  void objThroughAssimp() {
    writeFile(path("box.obj"), objText());
    Diagnostics diagnostics;
    verifyBox(MeshFileReader::read(path("box.obj"), diagnostics), kMin, kMax);
  }

  // glTF point (x, y, z) m -> LPS (1000 x, -1000 z, 1000 y) mm.
  void gltfMetresAndAxesBecomeLpsMillimetres() {
    writeFile(path("box.gltf"), gltfText());
    Diagnostics diagnostics;
    const Mesh mesh = MeshFileReader::read(path("box.gltf"), diagnostics);
    verifyBox(mesh, {kMin.x, -kMax.z, kMin.y}, {kMax.x, -kMin.z, kMax.y});
    QVERIFY(diagnostics.has(DiagnosticCode::MeshUnits));
    QVERIFY(diagnostics.has(DiagnosticCode::MeshCoordinateSystem));
  }

  // The PLY precheck must read lines as VTK does: "vertex_index" is VTK's other spelling, tabs and
  // carriage returns separate words, and a count word like "4+0" is the number 4 to VTK.
  void plyWordsAreReadAsVtkReadsThem() {
    std::string text = plyText(false, "");
    text.replace(text.find("vertex_indices"), 14, "vertex_index");
    writeFile(path("index.ply"), text);
    Diagnostics diagnostics;
    verifyBox(MeshFileReader::read(path("index.ply"), diagnostics), kMin, kMax);
    std::string tabs;
    for (const char c : plyText(false, "")) {
      if (c == ' ')
        tabs += '\t';
      else if (c == '\n')
        tabs += "\r\n";
      else
        tabs += c;
    }
    writeFile(path("tabs.ply"), tabs);
    verifyBox(MeshFileReader::read(path("tabs.ply"), diagnostics), kMin, kMax);
    text = plyText(false, "");
    const std::size_t firstFace = text.find("\n4 ") + 1;
    writeFile(path("count-word.ply"), std::string(text).replace(firstFace, 2, "4+0 "));
    verifyBox(MeshFileReader::read(path("count-word.ply"), diagnostics), kMin, kMax);
    // VTK would read a missing fourth index through a null word.
    const std::size_t lineEnd = text.find('\n', firstFace);
    writeFile(path("short-face.ply"),
              std::string(text).replace(firstFace, lineEnd - firstFace, "4+0 0 1"));
    verifyLoadErrorNamesFile(path("short-face.ply"), DiagnosticCode::Malformed);
  }

  void brokenFilesAreLoadErrorsNamingTheFile() {
    verifyLoadErrorNamesFile(path("missing.stl"), DiagnosticCode::FileNotFound);
    writeFile(path("empty.ply"), "");
    verifyLoadErrorNamesFile(path("empty.ply"), DiagnosticCode::Truncated);
    writeFile(path("truncated.stl"), binaryStl("cut", true));
    verifyLoadErrorNamesFile(path("truncated.stl"), DiagnosticCode::Truncated);
    writeFile(path("garbage.ply"),
              "ply\nformat ascii 1.0\nelement vertex 99999999\nend_header\n1 2\n");
    verifyLoadErrorNamesFile(path("garbage.ply"), DiagnosticCode::Malformed);
    writeFile(path("garbage.vtp"), "<VTKFile type=\"PolyData\"><broken");
    verifyLoadErrorNamesFile(path("garbage.vtp"), DiagnosticCode::Malformed);
    writeFile(path("garbage.gltf"), "{\"asset\": 3");
    verifyLoadErrorNamesFile(path("garbage.gltf"), DiagnosticCode::Malformed);
    std::string text = legacyVtk("x");
    // VTK's legacy reader reports a cut body only as a generic warning; VtkLegacyPrecheck walks
    // the sections first and refuses the cut POINTS as Malformed.
    writeFile(path("cut.vtk"), text.substr(0, text.size() / 2));
    verifyLoadErrorNamesFile(path("cut.vtk"), DiagnosticCode::Malformed);
    writeFile(path("points.obj"), "v 1 2 3\nv 4 5 6\n");
    verifyLoadErrorNamesFile(path("points.obj"), DiagnosticCode::MeshEmpty);
    verifyLoadErrorNamesFile(path("box.xyz"), DiagnosticCode::UnknownFormat);
    QVERIFY(MeshFileReader::canRead("a.STL") && MeshFileReader::canRead("b.glb") &&
            !MeshFileReader::canRead("c.nii"));
  }
};

QTEST_GUILESS_MAIN(MeshFileReaderTest)
#include "MeshFileReaderTest.moc"
