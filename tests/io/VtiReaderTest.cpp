// VtiReader: golden geometry with a rotated direction matrix, anisotropic spacing and a
// non-zero extent start written by vtkXMLImageDataWriter; voxel order, components, hostile files.
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkShortArray.h>
#include <vtkXMLImageDataWriter.h>

#include <QTemporaryDir>
#include <QtTest>
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

#include "VolumeTestHelpers.h"
#include "io/volume/VolumeFileReader.h"
#include "io/volume/VtiReader.h"
#include "model/LoadError.h"

using namespace diaphane;
using diaphane::test::compareMatrix;
using diaphane::test::writeFile;

class VtiReaderTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;
  std::string path(const char* name) { return dir_.filePath(name).toStdString(); }

  void expectError(const std::string& file, DiagnosticCode code) {
    test::expectLoadError(file, code, file);
  }

 private slots:
  void rotatedDirectionAndExtent_data() {
    QTest::addColumn<int>("components");
    QTest::addColumn<bool>("compressed");
    QTest::newRow("scalar, zlib") << 1 << true;
    QTest::newRow("two components, uncompressed") << 2 << false;
  }
  void rotatedDirectionAndExtent() {
    QFETCH(int, components);
    QFETCH(bool, compressed);
    const glm::dmat3 r = glm::dmat3(
        glm::rotate(glm::dmat4(1.0), glm::radians(25.0), glm::dvec3(1, 1, -1) / std::sqrt(3.0)));
    const glm::dvec3 spacing(0.7, 1.3, 2.9);
    const glm::dvec3 origin(-100.25, 33.5, 12.0);
    vtkNew<vtkImageData> image;
    image->SetExtent(2, 5, -1, 1, 10, 11);  // 4 x 3 x 2 points
    image->SetSpacing(spacing.x, spacing.y, spacing.z);
    image->SetOrigin(origin.x, origin.y, origin.z);
    image->SetDirectionMatrix(r[0][0], r[1][0], r[2][0], r[0][1], r[1][1], r[2][1], r[0][2],
                              r[1][2], r[2][2]);  // row-major elements
    vtkNew<vtkShortArray> array;
    array->SetName("values");
    array->SetNumberOfComponents(components);
    array->SetNumberOfTuples(24);
    for (vtkIdType n = 0; n < 24; ++n) {
      const vtkIdType i = n % 4;
      const vtkIdType j = (n / 4) % 3;
      const vtkIdType k = n / 12;
      array->SetComponent(n, 0, static_cast<double>(i + 10 * j + 100 * k));
      if (components > 1) array->SetComponent(n, 1, 999.0);
    }
    image->GetPointData()->SetScalars(array);
    const std::string file = path("rot.vti");
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetFileName(file.c_str());
    writer->SetInputData(image);
    if (!compressed) writer->SetCompressorTypeToNone();
    QCOMPARE(writer->Write(), 1);

    Diagnostics d;
    const Volume v = VolumeFileReader::read(file, d);
    QCOMPARE(v.dimensions(), glm::ivec3(4, 3, 2));
    QCOMPARE(v.at(0, 0, 0), std::int16_t{0});
    QCOMPARE(v.at(3, 0, 0), std::int16_t{3});
    QCOMPARE(v.at(0, 2, 0), std::int16_t{20});
    QCOMPARE(v.at(1, 2, 1), std::int16_t{121});
    QCOMPARE(v.voxels()[12], std::int16_t{100});
    QCOMPARE(d.has(DiagnosticCode::UnsupportedPixelData), components > 1);
    glm::dmat4 expected(1.0);
    for (int c = 0; c < 3; ++c) expected[c] = glm::dvec4(r[c] * spacing[c], 0.0);
    // Voxel (0,0,0) is point (2,-1,10) of the extent.
    const glm::dvec3 first = origin + r * (spacing * glm::dvec3(2, -1, 10));
    expected[3] = glm::dvec4(first, 1.0);
    compareMatrix(v.indexToPatient(), expected, 1e-9);
    QCOMPARE(v.info.sourceFormat, std::string("VTI"));
  }

  void hostile() {
    const std::string huge = path("huge.vti");
    writeFile(huge,
              "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" "
              "byte_order=\"LittleEndian\">\n<ImageData WholeExtent=\"0 31999 0 31999 0 0\" "
              "Origin=\"0 0 0\" Spacing=\"1 1 1\">\n</ImageData>\n</VTKFile>\n");
    expectError(huge, DiagnosticCode::Truncated);
    const std::string negative = path("negative.vti");
    writeFile(negative,
              "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\">\n"
              "<ImageData WholeExtent=\"0 3 5 0 0 0\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n"
              "</ImageData>\n</VTKFile>\n");
    expectError(negative, DiagnosticCode::Malformed);
    const std::string broken = path("broken.vti");
    writeFile(broken,
              "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\">\n"
              "<ImageData WholeExtent=\"0 1 0 1 0 0\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n"
              "<Piece Extent=\"0 1 0 1 0 0\"><PointData Scalars=\"v\">\n"
              "<DataArray type=\"Int16\" Name=\"v\" format=\"ascii\">1 2</DataArray>\n");
    expectError(broken, DiagnosticCode::DecodeFailed);
    expectError(path("absent.vti"), DiagnosticCode::FileNotFound);
  }
};

QTEST_GUILESS_MAIN(VtiReaderTest)
#include "VtiReaderTest.moc"
