// NrrdReader: golden geometry with rotated, anisotropic space directions in RAS and LPS, raw and
// gzip, attached and detached (.nhdr), voxel order, non-spatial component axis, ascii,
// .seg.nrrd segment descriptions, and hostile headers.
#include "ZlibBytes.h"

#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

#include "VolumeTestHelpers.h"
#include "io/volume/NrrdReader.h"
#include "io/volume/VolumeFileReader.h"
#include "model/LoadError.h"

using namespace diaphane;
using diaphane::test::checkRamp;
using diaphane::test::compareMatrix;
using diaphane::test::rampBytes;
using diaphane::test::toBytes;
using diaphane::test::writeFile;

namespace {

std::vector<unsigned char> gzip(const std::vector<unsigned char>& raw) {
  return test::deflateBytes(raw, test::ZlibFraming::Gzip);
}

// Rotated, anisotropic index->space matrix in the file's own space.
glm::dmat4 fileMatrix() {
  const glm::dmat4 r = glm::rotate(glm::dmat4(1.0), glm::radians(35.0), glm::dvec3(2, -1, 2) / 3.0);
  glm::dmat4 m(1.0);
  m[0] = r[0] * 0.7;
  m[1] = r[1] * 1.3;
  m[2] = r[2] * 2.9;
  m[3] = glm::dvec4(-100.25, 33.5, 12.0, 1.0);
  return m;
}

std::string vec(const glm::dvec4& v) {
  std::array<char, 200> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "(%.17g,%.17g,%.17g)", v.x, v.y, v.z);
  return buffer.data();
}

std::string geometryFields(const char* space, bool componentAxis = false) {
  const glm::dmat4 m = fileMatrix();
  return std::string("space: ") + space + "\nspace directions: " + (componentAxis ? "none " : "") +
         vec(m[0]) + " " + vec(m[1]) + " " + vec(m[2]) + "\nspace origin: " + vec(m[3]) + "\n";
}

glm::dmat4 flipXY(glm::dmat4 m) {
  for (int c = 0; c < 4; ++c) {
    m[c][0] = -m[c][0];
    m[c][1] = -m[c][1];
  }
  return m;
}

}  // namespace

class NrrdReaderTest : public QObject {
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
  void rasRawAttached() {
    const std::string file =
        write("ras.nrrd",
              "NRRD0004\n# a comment\ntype: short\ndimension: 3\nsizes: 4 3 2\n" +
                  geometryFields("right-anterior-superior") +
                  "kinds: domain domain domain\nendian: little\nencoding: raw\n\n",
              rampBytes(false));
    Diagnostics d;
    const Volume v = VolumeFileReader::read(file, d);
    checkRamp(v);
    compareMatrix(v.indexToPatient(), flipXY(fileMatrix()), 1e-9);
    QCOMPARE(v.info.sourceFormat, std::string("NRRD"));
    QVERIFY(d.empty());
  }

  void lpsGzipBigEndian() {
    const std::string file = write("lps.nrrd",
                                   "NRRD0005\ntype: int16\ndimension: 3\nsizes: 4 3 2\n" +
                                       geometryFields("LPS") + "endian: big\nencoding: gzip\n\n",
                                   gzip(rampBytes(true)));
    Diagnostics d;
    const Volume v = VolumeFileReader::read(file, d);
    checkRamp(v);
    compareMatrix(v.indexToPatient(), fileMatrix(), 1e-9);
  }

  void detachedHeaderWithSkips() {
    std::vector<unsigned char> raw = toBytes("junk line\nmore\nXYZ");
    const auto ramp = rampBytes(false);
    raw.insert(raw.end(), ramp.begin(), ramp.end());
    writeFile(path("data.raw"), raw);
    const std::string header = "NRRD0004\ntype: short\ndimension: 3\nsizes: 4 3 2\n" +
                               geometryFields("right-anterior-superior") +
                               "endian: little\nencoding: raw\nline skip: 2\nbyte skip: 3\n"
                               "data file: data.raw\n";
    const std::string file = path("detached.nhdr");
    writeFile(file, toBytes(header));
    Diagnostics d;
    const Volume v = VolumeFileReader::read(file, d);
    checkRamp(v);
    compareMatrix(v.indexToPatient(), flipXY(fileMatrix()), 1e-9);

    // byte skip -1: the data ends the file.
    writeFile(
        path("detached2.nhdr"),
        toBytes("NRRD0004\ntype: short\ndimension: 3\nsizes: 4 3 2\n" + geometryFields("LPS") +
                "endian: little\nencoding: raw\nbyte skip: -1\n"
                "datafile: data.raw\n\n"));
    checkRamp(VolumeFileReader::read(path("detached2.nhdr"), d));
  }

  void componentAxisIsSkipped() {
    const std::string file = write("vector.nrrd",
                                   "NRRD0004\ntype: short\ndimension: 4\nsizes: 2 4 3 2\n" +
                                       geometryFields("RAS", true) +
                                       "kinds: vector domain domain domain\n"
                                       "endian: little\nencoding: raw\n\n",
                                   rampBytes(false, 2));
    Diagnostics d;
    const Volume v = VolumeFileReader::read(file, d);
    checkRamp(v);
    compareMatrix(v.indexToPatient(), flipXY(fileMatrix()), 1e-9);
    QVERIFY(d.has(DiagnosticCode::UnsupportedPixelData));
  }

  void asciiFloat() {
    const std::string file =
        write("ascii.nrrd",
              "NRRD0004\ntype: float\ndimension: 2\nsizes: 3 2\nencoding: ascii\n"
              "space: left-posterior-superior\nspace directions: (0,2,0) (-1.5,0,0)\n"
              "space origin: (1,2,3)\n\n",
              toBytes("1.4 -2.5 3\n100000 4 5.5\n"));
    Diagnostics d;
    const Volume v = VolumeFileReader::read(file, d);
    QCOMPARE(v.dimensions(), glm::ivec3(3, 2, 1));
    QCOMPARE(v.at(0, 0, 0), std::int16_t{1});
    QCOMPARE(v.at(1, 0, 0), std::int16_t{-3});
    QCOMPARE(v.at(0, 1, 0), std::int16_t{32767});
    QCOMPARE(v.at(2, 1, 0), std::int16_t{6});
    QVERIFY(d.has(DiagnosticCode::ValuesClamped));
    QCOMPARE(glm::dvec3(v.indexToPatient()[0]), glm::dvec3(0, 2, 0));
    QCOMPARE(glm::dvec3(v.indexToPatient()[1]), glm::dvec3(-1.5, 0, 0));
    QCOMPARE(glm::dvec3(v.indexToPatient()[2]), glm::dvec3(0, 0, 1));  // completed: x cross y
    QCOMPARE(glm::dvec3(v.indexToPatient()[3]), glm::dvec3(1, 2, 3));
  }

  void segNrrdLabelDescriptions() {
    const std::string header =
        "NRRD0004\ntype: unsigned char\ndimension: 3\nsizes: 4 3 2\n" + geometryFields("RAS") +
        "encoding: gzip\n"
        "Segment0_Color:=0.5 0.25 1\nSegment0_ID:=liver\nSegment0_LabelValue:=5\n"
        "Segment0_Layer:=0\nSegment0_Name:=Liver\nSegment0_Extent:=0 3 0 2 0 1\n"
        "Segment0_Terminology:=Segmentation category and type - 3D Slicer General Anatomy "
        "list~SCT^123037004^Anatomical Structure~SCT^10200004^Liver~^^~Anatomic codes - DICOM "
        "master list~^^~^^\n"
        "Segment1_Color:=1 0 0\nSegment1_LabelValue:=7\nSegment1_Layer:=0\nSegment1_Name:=Aorta\n"
        "Segment2_LabelValue:=1\nSegment2_Layer:=1\nSegment2_Name:=Overlapping\n"
        // Out of int range (atoi's overflow is undefined): warned and left out.
        "Segment3_LabelValue:=99999999999\nSegment3_Layer:=0\nSegment3_Name:=Huge\n\n";
    std::vector<unsigned char> labels(24, 0);
    labels[5] = 5;
    labels[23] = 7;
    const std::string file = write("labels.seg.nrrd", header, gzip(labels));
    Diagnostics d;
    const auto descriptions = VolumeFileReader::readLabelDescriptions(file, d);
    QCOMPARE(descriptions.size(), std::size_t{2});
    QCOMPARE(descriptions[0].name, std::string("Liver"));
    QCOMPARE(descriptions[0].value, 5);
    QVERIFY(descriptions[0].hasColor);
    QCOMPARE(descriptions[0].color, glm::vec3(0.5F, 0.25F, 1.0F));
    QCOMPARE(descriptions[0].terminologyCode, std::string("SCT:10200004"));
    QCOMPARE(descriptions[1].name, std::string("Aorta"));
    QCOMPARE(descriptions[1].value, 7);
    QVERIFY(descriptions[1].terminologyCode.empty());
    QVERIFY(d.has(DiagnosticCode::UnsupportedPixelData));  // the layer-1 segment
    QVERIFY(d.has(DiagnosticCode::Malformed));             // the out-of-range label value
    const Volume v = VolumeFileReader::read(file, d);
    QCOMPARE(v.at(1, 1, 0), std::int16_t{5});
    QCOMPARE(v.at(3, 2, 1), std::int16_t{7});

    // Other formats have no descriptions.
    const std::string plain = write("plain.nrrd",
                                    "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1 1 1\n"
                                    "encoding: raw\n\n",
                                    {0});
    QVERIFY(VolumeFileReader::readLabelDescriptions(plain, d).empty());
  }

  void sniffedWithoutExtension() {
    const std::string file = write("noext",
                                   "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1 1 1\n"
                                   "encoding: raw\n\n",
                                   {42});
    QVERIFY(VolumeFileReader::canRead(file));
    Diagnostics d;
    QCOMPARE(VolumeFileReader::read(file, d).at(0, 0, 0), std::int16_t{42});
    QVERIFY(d.has(DiagnosticCode::GeometryMismatch));  // no orientation
  }

  // ---- hostile ----
  void truncatedRaw() {
    auto body = rampBytes(false);
    body.pop_back();
    expectError(write("cut.nrrd",
                      "NRRD0004\ntype: short\ndimension: 3\nsizes: 4 3 2\n"
                      "endian: little\nencoding: raw\n\n",
                      body),
                DiagnosticCode::Truncated);
  }
  void hugeSizesInSmallBody() {
    const std::vector<unsigned char> body(500 * 1024, 0);
    expectError(write("huge.nrrd",
                      "NRRD0004\ntype: short\ndimension: 3\nsizes: 32000 32000 1\n"
                      "endian: little\nencoding: raw\n\n",
                      body),
                DiagnosticCode::Truncated);
    expectError(write("hugegz.nrrd",
                      "NRRD0004\ntype: short\ndimension: 3\nsizes: 32000 32000 1\n"
                      "endian: little\nencoding: gzip\n\n",
                      gzip(body)),
                DiagnosticCode::Truncated);
    expectError(write("overflow.nrrd",
                      "NRRD0004\ntype: double\ndimension: 3\n"
                      "sizes: 4000000000 4000000000 4000000000\nencoding: raw\n\n",
                      body),
                DiagnosticCode::SizeOverBudget);
  }
  void zeroAndNegativeSizes() {
    expectError(write("zero.nrrd",
                      "NRRD0004\ntype: short\ndimension: 3\nsizes: 4 0 2\n"
                      "encoding: raw\n\n",
                      rampBytes(false)),
                DiagnosticCode::Malformed);
    expectError(write("neg.nrrd",
                      "NRRD0004\ntype: short\ndimension: 3\nsizes: 4 -3 2\n"
                      "encoding: raw\n\n",
                      rampBytes(false)),
                DiagnosticCode::Malformed);
  }
  void badGzip() {
    std::vector<unsigned char> body = {0x1F, 0x8B, 8, 0, 0, 0, 0, 0, 0, 3};
    body.resize(200, 0xFF);
    expectError(write("badgz.nrrd",
                      "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 3 2\n"
                      "encoding: gzip\n\n",
                      body),
                DiagnosticCode::DecodeFailed);
  }
  void missingDataFileAndBadHeaders() {
    writeFile(path("nodata.nhdr"), toBytes("NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 3 2\n"
                                           "encoding: raw\ndata file: missing.raw\n"));
    expectError(path("nodata.nhdr"), DiagnosticCode::FileNotFound);
    expectError(
        write("nosizes.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nencoding: raw\n\n", {1, 2, 3}),
        DiagnosticCode::Malformed);
    expectError(
        write("badtype.nrrd", "NRRD0004\ntype: block\ndimension: 1\nsizes: 3\n\n", {1, 2, 3}),
        DiagnosticCode::UnsupportedPixelData);
    std::string endless = "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 4 3 2\n";
    endless.append(std::size_t{2} << 20, 'x');
    expectError(write("noblank.nrrd", endless, {}), DiagnosticCode::Malformed);
  }
};

QTEST_GUILESS_MAIN(NrrdReaderTest)
#include "NrrdReaderTest.moc"
