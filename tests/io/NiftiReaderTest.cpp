// NiftiReader: golden geometry from sform and from qform (rotated, anisotropic), voxel order,
// byte order, scaling and clamping, .nii.gz, the real TotalSegmentator CT (ct-3mm and its crop
// must agree voxel for voxel at the matching slice offset), and hostile headers.
#include <zlib.h>

#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <array>
#include <cstring>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

#include "TestData.h"
#include "VolumeTestHelpers.h"
#include "io/volume/NiftiReader.h"
#include "io/volume/VolumeFileReader.h"
#include "model/LoadError.h"
#include "util/MemoryBudget.h"

using namespace diaphane;
using diaphane::test::compareMatrix;
using diaphane::test::writeFile;

namespace {

// Byte-level NIfTI-1 writer (single file, vox_offset 352).
struct NiftiWriter {
  std::vector<unsigned char> bytes = std::vector<unsigned char>(352, 0);
  bool bigEndian = false;

  template <typename T>
  void put(std::size_t offset, T value) {
    std::array<unsigned char, sizeof(T)> raw{};
    std::memcpy(raw.data(), &value, sizeof(T));
    if (bigEndian) std::reverse(raw.begin(), raw.end());
    if (bytes.size() < offset + sizeof(T)) bytes.resize(offset + sizeof(T));
    std::memcpy(bytes.data() + offset, raw.data(), sizeof(T));
  }
  void header(std::array<std::int16_t, 8> dim, std::int16_t datatype, std::int16_t bitpix,
              std::array<float, 8> pixdim) {
    put<std::int32_t>(0, 348);
    for (std::size_t i = 0; i < 8; ++i) put<std::int16_t>(40 + 2 * i, dim[i]);
    put<std::int16_t>(70, datatype);
    put<std::int16_t>(72, bitpix);
    for (std::size_t i = 0; i < 8; ++i) put<float>(76 + 4 * i, pixdim[i]);
    put<float>(108, 352.0F);
    std::memcpy(bytes.data() + 344, "n+1\0", 4);
  }
  void sform(const std::array<std::array<float, 4>, 3>& rows) {
    put<std::int16_t>(254, 1);
    for (std::size_t r = 0; r < 3; ++r) {
      for (std::size_t c = 0; c < 4; ++c) put<float>(280 + 16 * r + 4 * c, rows[r][c]);
    }
  }
  void qform(float b, float c, float d, float x, float y, float z) {
    put<std::int16_t>(252, 1);
    put<float>(256, b);
    put<float>(260, c);
    put<float>(264, d);
    put<float>(268, x);
    put<float>(272, y);
    put<float>(276, z);
  }
  template <typename T>
  void data(const std::vector<T>& values) {
    bytes.resize(352);
    for (std::size_t n = 0; n < values.size(); ++n) put<T>(352 + n * sizeof(T), values[n]);
  }
};

void writeGzip(const std::string& path, const std::vector<unsigned char>& bytes) {
  gzFile gz = gzopen(path.c_str(), "wb");
  QVERIFY(gz != nullptr);
  QCOMPARE(gzwrite(gz, bytes.data(), static_cast<unsigned>(bytes.size())),
           static_cast<int>(bytes.size()));
  gzclose(gz);
}

// value(i,j,k) = i + 10 j + 100 k, stored i fastest.
std::vector<std::int16_t> ramp(int nx, int ny, int nz) {
  std::vector<std::int16_t> v;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) v.push_back(static_cast<std::int16_t>(i + 10 * j + 100 * k));
  return v;
}

void checkRamp(const Volume& v) {
  QCOMPARE(v.dimensions(), glm::ivec3(4, 3, 2));
  QCOMPARE(v.at(0, 0, 0), std::int16_t{0});
  QCOMPARE(v.at(3, 0, 0), std::int16_t{3});
  QCOMPARE(v.at(0, 2, 0), std::int16_t{20});
  QCOMPARE(v.at(1, 2, 1), std::int16_t{121});
  QCOMPARE(v.voxels()[1], std::int16_t{1});
  QCOMPARE(v.voxels()[4], std::int16_t{10});
  QCOMPARE(v.voxels()[12], std::int16_t{100});
}

// Rotated, anisotropic RAS sform (rows) and the LPS index->patient it must become.
const std::array<std::array<float, 4>, 3> kSform = {
    {{0.6F, -1.6F, 0.0F, -10.5F}, {0.8F, 1.2F, 0.0F, 20.25F}, {0.0F, 0.0F, 3.0F, -30.0F}}};

glm::dmat4 expectedFromSform() {
  glm::dmat4 m(1.0);
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 3; ++r) {
      const double value =
          static_cast<double>(kSform[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)]);
      m[c][r] = r < 2 ? -value : value;
    }
  }
  return m;
}

}  // namespace

class NiftiReaderTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;
  std::string path(const char* name) { return dir_.filePath(name).toStdString(); }

  NiftiWriter rampWithSform() {
    NiftiWriter w;
    w.header({3, 4, 3, 2, 1, 1, 1, 1}, 4, 16, {1.0F, 2.0F, 2.0F, 3.0F, 0, 0, 0, 0});
    w.sform(kSform);
    w.data(ramp(4, 3, 2));
    return w;
  }

  template <typename F>
  void expectError(const std::string& file, DiagnosticCode code, F&& prepare) {
    prepare();
    test::expectLoadError(file, code, file);
  }

 private slots:
  void sformGeometryAndVoxelOrder() {
    const std::string file = path("sform.nii");
    writeFile(file, rampWithSform().bytes);
    Diagnostics d;
    const Volume v = VolumeFileReader::read(file, d);
    checkRamp(v);
    compareMatrix(v.indexToPatient(), expectedFromSform(), 1e-6);
    QVERIFY(std::abs(v.spacing().x - 1.0) < 1e-6);  // float32 sform
    QVERIFY(std::abs(v.spacing().y - 2.0) < 1e-6);
    QVERIFY(std::abs(v.spacing().z - 3.0) < 1e-6);
    QCOMPARE(v.info.sourceFormat, std::string("NIfTI"));
    QVERIFY(d.empty());
  }

  void sformWinsOverQform() {
    NiftiWriter w = rampWithSform();
    w.qform(0.0F, 0.0F, 1.0F, 5.0F, 5.0F, 5.0F);
    const std::string file = path("both.nii");
    writeFile(file, w.bytes);
    Diagnostics d;
    compareMatrix(VolumeFileReader::read(file, d).indexToPatient(), expectedFromSform(), 1e-6);
  }

  void qformGeometry_data() {
    QTest::addColumn<double>("qfac");
    QTest::newRow("qfac +1") << 1.0;
    QTest::newRow("qfac -1") << -1.0;
  }
  void qformGeometry() {
    QFETCH(double, qfac);
    // Rotation of 40 degrees about the unit axis (1, 2, 2)/3, as a quaternion (a, b, c, d).
    const double angle = glm::radians(40.0);
    const glm::dvec3 axis = glm::dvec3(1, 2, 2) / 3.0;
    const glm::dvec3 bcd = axis * std::sin(angle / 2);
    NiftiWriter w;
    w.header({3, 4, 3, 2, 1, 1, 1, 1}, 4, 16,
             {static_cast<float>(qfac), 0.7F, 1.3F, 2.9F, 0, 0, 0, 0});
    w.qform(static_cast<float>(bcd.x), static_cast<float>(bcd.y), static_cast<float>(bcd.z), 12.0F,
            -7.5F, 40.0F);
    w.data(ramp(4, 3, 2));
    const std::string file = path("qform.nii");
    writeFile(file, w.bytes);
    Diagnostics d;
    const Volume v = VolumeFileReader::read(file, d);
    checkRamp(v);
    // Independent expectation: glm's axis-angle rotation, columns scaled by the spacing.
    const glm::dmat4 rotation = glm::rotate(glm::dmat4(1.0), angle, axis);
    glm::dmat4 ras(1.0);
    ras[0] = rotation[0] * 0.7;
    ras[1] = rotation[1] * 1.3;
    ras[2] = rotation[2] * 2.9 * qfac;
    ras[3] = glm::dvec4(12.0, -7.5, 40.0, 1.0);
    glm::dmat4 lps = ras;
    for (int c = 0; c < 4; ++c) {
      lps[c][0] = -ras[c][0];
      lps[c][1] = -ras[c][1];
    }
    // The quaternion is stored as float32: allow its rounding (about 1e-7 relative).
    compareMatrix(v.indexToPatient(), lps, 2e-6);
  }

  void noTransformFallsBackToPixdimWithWarning() {
    NiftiWriter w;
    w.header({3, 4, 3, 2, 1, 1, 1, 1}, 4, 16, {1.0F, 2.0F, 2.5F, 3.0F, 0, 0, 0, 0});
    w.data(ramp(4, 3, 2));
    const std::string file = path("analyze.nii");
    writeFile(file, w.bytes);
    Diagnostics d;
    const Volume v = VolumeFileReader::read(file, d);
    QVERIFY(d.has(DiagnosticCode::GeometryMismatch));
    glm::dmat4 expected(1.0);
    expected[0][0] = -2.0;
    expected[1][1] = -2.5;
    expected[2][2] = 3.0;
    compareMatrix(v.indexToPatient(), expected, 1e-12);
  }

  void bigEndianAndGzip() {
    NiftiWriter w;
    w.bigEndian = true;
    w.header({3, 4, 3, 2, 1, 1, 1, 1}, 4, 16, {1.0F, 2.0F, 2.0F, 3.0F, 0, 0, 0, 0});
    w.sform(kSform);
    w.data(ramp(4, 3, 2));
    const std::string file = path("big.nii");
    writeFile(file, w.bytes);
    Diagnostics d;
    Volume v = VolumeFileReader::read(file, d);
    checkRamp(v);
    compareMatrix(v.indexToPatient(), expectedFromSform(), 1e-6);

    const std::string gz = path("big.nii.gz");
    writeGzip(gz, w.bytes);
    v = VolumeFileReader::read(gz, d);
    checkRamp(v);
    compareMatrix(v.indexToPatient(), expectedFromSform(), 1e-6);
    // Sniffed by content when the name says nothing.
    const std::string anonymous = path("big.bin");
    writeGzip(anonymous, w.bytes);
    QVERIFY(VolumeFileReader::canRead(anonymous));
    checkRamp(VolumeFileReader::read(anonymous, d));
  }

  void floatScalingRoundsAndClamps() {
    NiftiWriter w;
    w.header({3, 5, 1, 1, 1, 1, 1, 1}, 16, 32, {1.0F, 1.0F, 1.0F, 1.0F, 0, 0, 0, 0});
    w.sform(kSform);
    w.put<float>(112, 2.0F);      // scl_slope
    w.put<float>(116, -1024.0F);  // scl_inter
    w.data(std::vector<float>{0.0F, 0.25F, 0.75F, 1.0e6F, -1.0e6F});
    const std::string file = path("float.nii");
    writeFile(file, w.bytes);
    Diagnostics d;
    const Volume v = VolumeFileReader::read(file, d);
    QCOMPARE(v.at(0, 0, 0), std::int16_t{-1024});
    QCOMPARE(v.at(1, 0, 0), std::int16_t{-1024});  // -1023.5 rounds away from zero
    QCOMPARE(v.at(2, 0, 0), std::int16_t{-1023});  // -1022.5 rounds away from zero
    QCOMPARE(v.at(3, 0, 0), std::int16_t{32767});
    QCOMPARE(v.at(4, 0, 0), std::int16_t{-32768});
    QVERIFY(d.has(DiagnosticCode::ValuesClamped));
  }

  void slopeZeroMeansNoScaling() {
    NiftiWriter w;
    w.header({3, 3, 1, 1, 1, 1, 1, 1}, 512, 16, {1.0F, 1.0F, 1.0F, 1.0F, 0, 0, 0, 0});
    w.sform(kSform);
    w.put<float>(116, 100.0F);  // inter is ignored when slope is 0
    w.data(std::vector<std::uint16_t>{0, 32767, 40000});
    const std::string file = path("u16.nii");
    writeFile(file, w.bytes);
    Diagnostics d;
    const Volume v = VolumeFileReader::read(file, d);
    QCOMPARE(v.at(0, 0, 0), std::int16_t{0});
    QCOMPARE(v.at(1, 0, 0), std::int16_t{32767});
    QCOMPARE(v.at(2, 0, 0), std::int16_t{32767});
    QVERIFY(d.has(DiagnosticCode::ValuesClamped));
  }

  void fourDimensionsKeepFirstVolume() {
    NiftiWriter w;
    w.header({4, 4, 3, 2, 2, 1, 1, 1}, 4, 16, {1.0F, 2.0F, 2.0F, 3.0F, 1.0F, 0, 0, 0});
    w.sform(kSform);
    std::vector<std::int16_t> values = ramp(4, 3, 2);
    const std::vector<std::int16_t> second(24, 999);
    values.insert(values.end(), second.begin(), second.end());
    w.data(values);
    const std::string file = path("4d.nii");
    writeFile(file, w.bytes);
    Diagnostics d;
    checkRamp(VolumeFileReader::read(file, d));
    QVERIFY(d.has(DiagnosticCode::UnsupportedPixelData));
  }

  // ---- real data ----
  void realCtIsPlausibleHu() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    Diagnostics d;
    const Volume v =
        VolumeFileReader::read(test::sharedPath("totalseg-abdomen-ct/ct-3mm.nii.gz"), d);
    QCOMPARE(v.dimensions(), glm::ivec3(122, 101, 112));
    QVERIFY(std::abs(v.spacing().x - 3.0) < 0.01);
    QVERIFY(std::abs(v.spacing().y - 3.0) < 0.01);
    QVERIFY(std::abs(v.spacing().z - 3.0) < 0.01);
    const auto [lo, hi] = v.valueRange();
    QVERIFY2(lo >= -1300 && lo <= -900, qPrintable(QString::number(lo)));  // air, resampled
    // Most voxels outside the body are air, about -1000 HU.
    const auto airish = std::count_if(v.voxels().begin(), v.voxels().end(),
                                      [](std::int16_t x) { return x < -900; });
    QVERIFY(airish > static_cast<long>(v.voxelCount() / 10));
    QVERIFY2(hi >= 1000 && hi <= 4000, qPrintable(QString::number(hi)));  // bone/contrast
    QVERIFY(!d.has(DiagnosticCode::ValuesClamped));
    // Determinant non-zero, no shear beyond rounding.
    QVERIFY(std::abs(glm::determinant(glm::dmat3(v.indexToPatient()))) > 1.0);
  }

  void cropIsExactlySlicesOfTheFullCt() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    Diagnostics d;
    const Volume full =
        VolumeFileReader::read(test::sharedPath("totalseg-abdomen-ct/ct-3mm.nii.gz"), d);
    const Volume crop =
        VolumeFileReader::read(test::sharedPath("totalseg-abdomen-ct/ct-3mm-crop.nii.gz"), d);
    QCOMPARE(crop.dimensions(), glm::ivec3(122, 101, 30));
    const auto sliceSize = static_cast<std::size_t>(122 * 101);
    int match = -1;
    for (int offset = 0; offset + 30 <= 112; ++offset) {
      const auto a =
          full.voxels().subspan(static_cast<std::size_t>(offset) * sliceSize, 30 * sliceSize);
      if (std::equal(a.begin(), a.end(), crop.voxels().begin())) {
        QVERIFY2(match < 0, "crop matches at two offsets");
        match = offset;
      }
    }
    QVERIFY2(match >= 0, "crop is not a slab of the full CT");
    QCOMPARE(match, 82);
    // Same axes: columns 0..2 agree.
    for (int c = 0; c < 3; ++c) {
      QVERIFY(glm::length(glm::dvec3(crop.indexToPatient()[c] - full.indexToPatient()[c])) < 1e-4);
    }
    // Crop index (i,j,k) holds full index (i,j,k+82), so its origin should lie 82 slices further
    // along column 2. The shared data's crop header keeps the full CT's origin unchanged (both
    // sforms are identical, checked byte for byte with a script), so this fails on the data, not
    // on the reader: XFAIL until the data is fixed; an XPASS then tells us to drop the marker.
    const glm::dvec3 a = crop.toPatient(glm::dvec3(0, 0, 0));
    const glm::dvec3 b = full.toPatient(glm::dvec3(0, 0, match));
    QCOMPARE(glm::length(a - full.toPatient(glm::dvec3(0, 0, 0))), 0.0);  // identical headers
    QEXPECT_FAIL("", "ct-3mm-crop.nii.gz keeps the uncropped origin (data issue)", Continue);
    QVERIFY2(glm::length(a - b) < 1e-3,
             qPrintable(QString("offset %1: %2 mm apart").arg(match).arg(glm::length(a - b))));
  }

  void cropMasksAlignWithCropVoxels() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    // Whatever the origin, the crop's label maps must sit on the crop's own voxels: the liver
    // mask covers soft tissue (mean about 40..200 HU), not air or bone.
    Diagnostics d;
    const Volume crop =
        VolumeFileReader::read(test::sharedPath("totalseg-abdomen-ct/ct-3mm-crop.nii.gz"), d);
    const Volume mask = VolumeFileReader::read(
        test::sharedPath("totalseg-abdomen-ct/ct-3mm-crop-masks/liver.nii.gz"), d);
    QCOMPARE(mask.dimensions(), crop.dimensions());
    double sum = 0;
    std::size_t count = 0;
    for (std::size_t n = 0; n < crop.voxelCount(); ++n) {
      if (mask.voxels()[n] != 0) {
        sum += crop.voxels()[n];
        ++count;
      }
    }
    QVERIFY(count > 100);
    const double mean = sum / static_cast<double>(count);
    QVERIFY2(mean > 20 && mean < 250, qPrintable(QString::number(mean)));
  }

  void labelMapsAndMasks() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    Diagnostics d;
    const Volume crop =
        VolumeFileReader::read(test::sharedPath("totalseg-abdomen-ct/ct-3mm-crop.nii.gz"), d);
    const Volume labels = VolumeFileReader::read(
        test::sharedPath("totalseg-abdomen-ct/ct-3mm-crop-labels.nii.gz"), d);
    QCOMPARE(labels.dimensions(), crop.dimensions());
    compareMatrix(labels.indexToPatient(), crop.indexToPatient(), 1e-3);
    const auto [lo, hi] = labels.valueRange();
    QCOMPARE(lo, std::int16_t{0});
    QVERIFY(hi > 1 && hi <= 200);

    const Volume mask = VolumeFileReader::read(
        test::sharedPath("totalseg-abdomen-ct/ct-3mm-crop-masks/liver.nii.gz"), d);
    QCOMPARE(mask.dimensions(), crop.dimensions());
    const auto [mlo, mhi] = mask.valueRange();
    QCOMPARE(mlo, std::int16_t{0});
    QCOMPARE(mhi, std::int16_t{1});
    QVERIFY(std::count(mask.voxels().begin(), mask.voxels().end(), std::int16_t{1}) > 100);

    const Volume dicomLabels =
        VolumeFileReader::read(test::sharedPath("totalseg-abdomen-ct/ct-dicom-labels.nii.gz"), d);
    QCOMPARE(dicomLabels.dimensions(), glm::ivec3(512, 512, 20));
    QVERIFY(dicomLabels.spacing().x < 1.0);
  }

  // ---- hostile ----
  void truncatedBody() {
    const std::string file = path("truncated.nii");
    expectError(file, DiagnosticCode::Truncated, [&] {
      NiftiWriter w = rampWithSform();
      w.bytes.resize(w.bytes.size() - 3);
      writeFile(file, w.bytes);
    });
  }
  void truncatedHeader() {
    const std::string file = path("short.nii");
    expectError(file, DiagnosticCode::Truncated, [&] {
      NiftiWriter w = rampWithSform();
      w.bytes.resize(200);
      writeFile(file, w.bytes);
    });
  }
  void hugeDimsInSmallBody() {
    const std::string file = path("huge.nii");
    expectError(file, DiagnosticCode::Truncated, [&] {
      NiftiWriter w = rampWithSform();
      w.put<std::int16_t>(42, 32000);
      w.put<std::int16_t>(44, 32000);
      w.put<std::int16_t>(46, 1);  // 2 GB of int16
      w.bytes.resize(500 * 1024);
      writeFile(file, w.bytes);
    });
  }
  void hugeDimsOverBudget() {
    const std::string file = path("overbudget.nii");
    const auto saved = MemoryBudget::limitBytes();
    MemoryBudget::setLimitBytes(1 << 20);
    expectError(file, DiagnosticCode::SizeOverBudget, [&] {
      NiftiWriter w = rampWithSform();
      w.put<std::int16_t>(42, 32000);
      w.put<std::int16_t>(44, 32000);
      w.put<std::int16_t>(46, 32000);
      writeFile(file, w.bytes);
    });
    MemoryBudget::setLimitBytes(saved);
  }
  void hugeDimsInSmallGzip() {
    const std::string file = path("huge.nii.gz");
    expectError(file, DiagnosticCode::Truncated, [&] {
      NiftiWriter w = rampWithSform();
      w.put<std::int16_t>(42, 32000);
      w.put<std::int16_t>(44, 32000);
      w.put<std::int16_t>(46, 1);
      w.bytes.resize(500 * 1024, 7);
      writeGzip(file, w.bytes);
    });
  }
  void zeroAndNegativeDims() {
    for (const std::int16_t bad : {std::int16_t{0}, std::int16_t{-5}}) {
      const std::string file = path("zero.nii");
      expectError(file, DiagnosticCode::Malformed, [&] {
        NiftiWriter w = rampWithSform();
        w.put<std::int16_t>(44, bad);
        writeFile(file, w.bytes);
      });
    }
  }
  void badGzip() {
    const std::string file = path("bad.nii.gz");
    expectError(file, DiagnosticCode::DecodeFailed, [&] {
      std::vector<unsigned char> bytes = {0x1F, 0x8B, 8, 0, 0, 0, 0, 0, 0, 3};
      bytes.resize(4000, 0xFF);
      writeFile(file, bytes);
    });
  }
  void truncatedGzip() {
    const std::string file = path("cut.nii.gz");
    expectError(file, DiagnosticCode::Truncated, [&] {
      NiftiWriter w = rampWithSform();
      std::vector<std::int16_t> big(100000);
      for (std::size_t n = 0; n < big.size(); ++n) big[n] = static_cast<std::int16_t>(n * 7919);
      w.put<std::int16_t>(42, 100);
      w.put<std::int16_t>(44, 100);
      w.put<std::int16_t>(46, 10);
      w.data(big);
      writeGzip(file, w.bytes);
      std::vector<unsigned char> gz;
      {
        std::ifstream in(file, std::ios::binary);
        gz.assign(std::istreambuf_iterator<char>(in), {});
      }
      gz.resize(gz.size() / 2);
      writeFile(file, gz);
    });
  }
  void notNifti() {
    const std::string file = path("garbage.nii");
    expectError(file, DiagnosticCode::Malformed,
                [&] { writeFile(file, std::vector<unsigned char>(1000, 'x')); });
  }
  void missingFile() {
    const std::string file = path("does-not-exist.nii");
    expectError(file, DiagnosticCode::FileNotFound, [] {});
  }
};

QTEST_GUILESS_MAIN(NiftiReaderTest)
#include "NiftiReaderTest.moc"
