// MetaImageReader: golden geometry with a rotated, anisotropic TransformMatrix (ITK convention:
// numbers 3c..3c+2 are the direction of index axis c), .mha LOCAL raw and zlib-compressed,
// .mhd + detached raw with big-endian data, channels, the real LIDC chest CT, and hostile headers.
#include "ZlibBytes.h"

#include <QTemporaryDir>
#include <QtTest>
#include <array>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

#include "TestData.h"
#include "VolumeTestHelpers.h"
#include "io/volume/MetaImageReader.h"
#include "io/volume/VolumeFileReader.h"
#include "model/LoadError.h"

using namespace diaphane;
using diaphane::test::checkRamp;
using diaphane::test::compareMatrix;
using diaphane::test::rampBytes;
using diaphane::test::writeFile;

namespace {

std::vector<unsigned char> zlibCompress(const std::vector<unsigned char>& raw) {
  return test::deflateBytes(raw, test::ZlibFraming::Zlib);
}

const glm::dvec3 kSpacing(0.7, 1.3, 2.9);
const glm::dvec3 kOrigin(-100.25, 33.5, 12.0);

glm::dmat3 rotation() {
  return glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(50.0), glm::dvec3(-1, 2, 2) / 3.0));
}

glm::dmat4 expected() {
  const glm::dmat3 r = rotation();
  glm::dmat4 m(1.0);
  for (int c = 0; c < 3; ++c) m[c] = glm::dvec4(r[c] * kSpacing[c], 0.0);
  m[3] = glm::dvec4(kOrigin, 1.0);
  return m;
}

// The header as ITK writes it: TransformMatrix lists axis 0's direction, then axis 1's, ...
std::string geometryFields() {
  const glm::dmat3 r = rotation();
  std::string s = "TransformMatrix =";
  std::array<char, 160> buffer{};
  for (int c = 0; c < 3; ++c) {
    for (int row = 0; row < 3; ++row) {
      std::snprintf(buffer.data(), buffer.size(), " %.17g", r[c][row]);
      s += buffer.data();
    }
  }
  std::snprintf(buffer.data(), buffer.size(), "\nOffset = %.17g %.17g %.17g\n", kOrigin.x,
                kOrigin.y, kOrigin.z);
  s += buffer.data();
  std::snprintf(buffer.data(), buffer.size(), "ElementSpacing = %.17g %.17g %.17g\n", kSpacing.x,
                kSpacing.y, kSpacing.z);
  s += buffer.data();
  return s + "CenterOfRotation = 0 0 0\nAnatomicalOrientation = RAI\n";
}

}  // namespace

class MetaImageReaderTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;
  std::string path(const char* name) { return dir_.filePath(name).toStdString(); }

  std::string write(const char* name, const std::string& header,
                    const std::vector<unsigned char>& body) {
    return test::writeHeaderAndBody(path(name), header, body);
  }

  // Here the message must name the temporary folder (not necessarily the file itself).
  void expectError(const std::string& file, DiagnosticCode code) {
    test::expectLoadError(file, code, dir_.path().toStdString());
  }

 private slots:
  void mhaLocalWithTransformMatrix() {
    const std::string file =
        write("rot.mha",
              "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
              "CompressedData = False\n" +
                  geometryFields() +
                  "DimSize = 4 3 2\nElementType = MET_SHORT\nElementDataFile = LOCAL\n",
              rampBytes(false));
    Diagnostics d;
    const Volume v = VolumeFileReader::read(file, d);
    checkRamp(v);
    compareMatrix(v.indexToPatient(), expected(), 1e-9);
    QCOMPARE(v.info.sourceFormat, std::string("MetaImage"));
    QVERIFY(d.empty());
  }

  void mhaCompressed() {
    const auto compressed = zlibCompress(rampBytes(false));
    const std::string file =
        write("rotz.mha",
              "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
              "CompressedData = True\nCompressedDataSize = " +
                  std::to_string(compressed.size()) + "\n" + geometryFields() +
                  "DimSize = 4 3 2\nElementType = MET_SHORT\nElementDataFile = LOCAL\n",
              compressed);
    Diagnostics d;
    const Volume v = VolumeFileReader::read(file, d);
    checkRamp(v);
    compareMatrix(v.indexToPatient(), expected(), 1e-9);
  }

  void mhdDetachedBigEndian() {
    writeFile(path("rot.raw"), rampBytes(true));
    const std::string file =
        write("rot.mhd",
              "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = True\n" +
                  geometryFields() +
                  "DimSize = 4 3 2\nElementType = MET_SHORT\nElementDataFile = rot.raw\n",
              {});
    Diagnostics d;
    const Volume v = VolumeFileReader::read(file, d);
    checkRamp(v);
    compareMatrix(v.indexToPatient(), expected(), 1e-9);
    QCOMPARE(v.info.fileCount, 2);
  }

  void channelsKeepTheFirst() {
    const std::string file =
        write("rgb.mha",
              "NDims = 3\n" + geometryFields() +
                  "DimSize = 4 3 2\nElementNumberOfChannels = 2\nElementType = MET_USHORT\n"
                  "ElementDataFile = LOCAL\n",
              rampBytes(false, 2));
    Diagnostics d;
    checkRamp(VolumeFileReader::read(file, d));
    QVERIFY(d.has(DiagnosticCode::UnsupportedPixelData));
  }

  void noTransformIsIdentityDirection() {
    const std::string file =
        write("plain.mha",
              "NDims = 3\nDimSize = 2 1 1\nElementSpacing = 0.5 2 3\nPosition = 1 2 3\n"
              "ElementType = MET_FLOAT\nElementDataFile = LOCAL\n",
              [] {
                std::vector<unsigned char> b(8);
                const float values[2] = {-1.5F, 70000.0F};
                std::memcpy(b.data(), values, 8);
                return b;
              }());
    Diagnostics d;
    const Volume v = VolumeFileReader::read(file, d);
    QCOMPARE(v.at(0, 0, 0), std::int16_t{-2});
    QCOMPARE(v.at(1, 0, 0), std::int16_t{32767});
    QVERIFY(d.has(DiagnosticCode::ValuesClamped));
    glm::dmat4 m(1.0);
    m[0][0] = 0.5;
    m[1][1] = 2;
    m[2][2] = 3;
    m[3] = glm::dvec4(1, 2, 3, 1);
    compareMatrix(v.indexToPatient(), m, 0.0);
  }

  void realLidcChest() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    Diagnostics d;
    const Volume v = VolumeFileReader::read(test::sharedPath("lidc2-chest-ct/LIDC2_uint8.mhd"), d);
    QCOMPARE(v.dimensions(), glm::ivec3(256, 256, 133));
    QVERIFY(std::abs(v.spacing().x - 1.40625) < 1e-9);
    QVERIFY(std::abs(v.spacing().z - 2.5) < 1e-9);
    const auto [lo, hi] = v.valueRange();
    QVERIFY(lo >= 0 && hi <= 255 && hi > 100);  // pre-windowed to 8 bit
    QVERIFY(d.empty());
    // Lungs are dark, the body around them bright: the central slice has both.
    const int k = 66;
    int dark = 0;
    int bright = 0;
    for (int j = 0; j < 256; ++j)
      for (int i = 0; i < 256; ++i) {
        const int value = v.at(i, j, k);
        dark += value < 30 ? 1 : 0;
        bright += value > 100 ? 1 : 0;
      }
    QVERIFY(dark > 1000 && bright > 1000);
  }

  // ---- hostile ----
  void truncatedAndHuge() {
    auto body = rampBytes(false);
    body.resize(body.size() - 1);
    expectError(write("cut.mha",
                      "NDims = 3\nDimSize = 4 3 2\nElementType = MET_SHORT\n"
                      "ElementDataFile = LOCAL\n",
                      body),
                DiagnosticCode::Truncated);
    const std::vector<unsigned char> big(500 * 1024, 0);
    expectError(write("huge.mha",
                      "NDims = 3\nDimSize = 32000 32000 1\nElementType = MET_SHORT\n"
                      "ElementDataFile = LOCAL\n",
                      big),
                DiagnosticCode::Truncated);
    expectError(write("hugez.mha",
                      "NDims = 3\nDimSize = 32000 32000 1\nCompressedData = True\n"
                      "ElementType = MET_SHORT\nElementDataFile = LOCAL\n",
                      zlibCompress(big)),
                DiagnosticCode::Truncated);
    expectError(write("overflow.mha",
                      "NDims = 3\nDimSize = 2000000000 2000000000 2000000000\n"
                      "ElementType = MET_DOUBLE\nElementDataFile = LOCAL\n",
                      big),
                DiagnosticCode::SizeOverBudget);
  }
  void malformedHeaders() {
    expectError(write("zero.mha",
                      "NDims = 3\nDimSize = 4 0 2\nElementType = MET_SHORT\n"
                      "ElementDataFile = LOCAL\n",
                      rampBytes(false)),
                DiagnosticCode::Malformed);
    expectError(write("neg.mha",
                      "NDims = 3\nDimSize = 4 -3 2\nElementType = MET_SHORT\n"
                      "ElementDataFile = LOCAL\n",
                      rampBytes(false)),
                DiagnosticCode::Malformed);
    expectError(write("nofile.mha", "NDims = 3\nDimSize = 4 3 2\nElementType = MET_SHORT\n", {}),
                DiagnosticCode::Malformed);
    expectError(write("badtype.mha",
                      "NDims = 3\nDimSize = 4 3 2\nElementType = MET_STRING\n"
                      "ElementDataFile = LOCAL\n",
                      rampBytes(false)),
                DiagnosticCode::UnsupportedPixelData);
    expectError(write("missing.mhd",
                      "NDims = 3\nDimSize = 4 3 2\nElementType = MET_SHORT\n"
                      "ElementDataFile = gone.raw\n",
                      {}),
                DiagnosticCode::FileNotFound);
    std::vector<unsigned char> bad(100, 0xFF);
    bad[0] = 0x78;
    bad[1] = 0x9C;
    expectError(write("badz.mha",
                      "NDims = 3\nDimSize = 4 3 2\nCompressedData = True\n"
                      "ElementType = MET_SHORT\nElementDataFile = LOCAL\n",
                      bad),
                DiagnosticCode::DecodeFailed);
  }
};

QTEST_GUILESS_MAIN(MetaImageReaderTest)
#include "MetaImageReaderTest.moc"
