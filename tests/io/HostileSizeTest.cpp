// Every reader refuses a file that declares about 2 GB (or more) of data in a body of 500 KB,
// through the same entry point the app uses (CaseLoader), within a second and without allocating
// the declared size: a LoadError naming the file, code Truncated or SizeOverBudget. DICOM has the
// same test in DicomHostileTest (hugeDeclaredFramesAreRefusedFast), written with DCMTK.
#include <QTemporaryDir>
#include <QtTest>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>
#include "ZlibBytes.h"

#include "io/CaseLoader.h"
#include "model/LoadError.h"

using namespace diaphane;

namespace {

using Bytes = std::vector<unsigned char>;

constexpr std::size_t kBodyBytes = 500 * 1024;
constexpr long long kSecond = 1000;

// Random bytes compress to about their own size, so a compressed body is 500 KB too.
Bytes randomBody() {
  std::mt19937 generator(7);
  Bytes body(kBodyBytes);
  for (unsigned char& byte : body) byte = static_cast<unsigned char>(generator());
  return body;
}

Bytes deflateBytes(const Bytes& raw, bool gzipWrapper) {
  return test::deflateBytes(raw, gzipWrapper ? test::ZlibFraming::Gzip : test::ZlibFraming::Zlib);
}

Bytes text(const std::string& header) { return Bytes(header.begin(), header.end()); }

Bytes join(Bytes head, const Bytes& tail) {
  head.insert(head.end(), tail.begin(), tail.end());
  return head;
}

template <typename T>
void put(Bytes& bytes, std::size_t offset, T value) {
  std::memcpy(bytes.data() + offset, &value, sizeof value);
}

// A NIfTI-1 header for 32000 x 32000 x 1 int16 voxels: 2.05 GB.
Bytes niftiHeader() {
  Bytes header(352, 0);
  put<std::int32_t>(header, 0, 348);
  const std::int16_t dims[8] = {3, 32000, 32000, 1, 1, 1, 1, 1};
  for (int i = 0; i < 8; ++i)
    put<std::int16_t>(header, 40 + 2 * static_cast<std::size_t>(i), dims[i]);
  put<std::int16_t>(header, 70, 4);   // DT_INT16
  put<std::int16_t>(header, 72, 16);  // bits per voxel
  for (int i = 0; i < 8; ++i) put<float>(header, 76 + 4 * static_cast<std::size_t>(i), 1.0F);
  put<float>(header, 108, 352.0F);  // vox_offset
  std::memcpy(header.data() + 344, "n+1\0", 4);
  return header;
}

const std::string kNrrdHeader =
    "NRRD0004\ntype: short\ndimension: 3\nsizes: 32000 32000 1\nendian: little\n"
    "space: left-posterior-superior\nspace directions: (1,0,0) (0,1,0) (0,0,1)\nspace origin: "
    "(0,0,0)\n";

std::string metaImageHeader(bool compressed, const std::string& dataFile) {
  return "ObjectType = Image\nNDims = 3\nDimSize = 32000 32000 1\nElementType = MET_SHORT\n"
         "ElementSpacing = 1 1 1\nBinaryData = True\nBinaryDataByteOrderMSB = False\n" +
         std::string(compressed ? "CompressedData = True\n" : "") +
         "ElementDataFile = " + dataFile + "\n";
}

// 0..31999 x 0..31999 x 0..0 Int16 points, appended raw: 2.05 GB declared.
Bytes vtiFile(const Bytes& body) {
  const std::string head =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" "
      "byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n<ImageData WholeExtent=\"0 31999 0 31999 0 0\" Origin=\"0 0 0\" "
      "Spacing=\"1 1 1\">\n"
      "<Piece Extent=\"0 31999 0 31999 0 0\">\n<PointData Scalars=\"s\">\n"
      "<DataArray type=\"Int16\" Name=\"s\" format=\"appended\" "
      "offset=\"0\"/>\n</PointData>\n</Piece>\n"
      "</ImageData>\n<AppendedData encoding=\"raw\">\n_";
  Bytes file = text(head);
  Bytes size(8);
  put<std::uint64_t>(size, 0, 32000ULL * 32000ULL * 2ULL);
  file = join(join(file, size), body);
  return join(file, text("\n</AppendedData>\n</VTKFile>\n"));
}

// Binary STL declaring 100 million triangles (5 GB).
Bytes stlFile(const Bytes& body) {
  Bytes header(84, 0);
  put<std::uint32_t>(header, 80, 100'000'000U);
  return join(header, body);
}

const std::string kPlyHeader =
    "ply\nformat binary_little_endian 1.0\nelement vertex 200000000\nproperty float x\nproperty "
    "float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";

const std::string kLegacyVtkHeader =
    "# vtk DataFile Version 3.0\nhostile\nBINARY\nDATASET POLYDATA\nPOINTS 200000000 float\n";

struct Refusal {
  bool refused = false;
  DiagnosticCode code = DiagnosticCode::Malformed;
  std::string file;
  std::string message;
  long long milliseconds = 0;
};

Refusal openCase(const std::string& path) {
  Refusal result;
  const auto start = std::chrono::steady_clock::now();
  try {
    Diagnostics diagnostics;
    (void)CaseLoader::open({path}, diagnostics);
  } catch (const LoadError& error) {
    result.refused = true;
    result.code = error.diagnostic().code;
    result.file = error.diagnostic().file;
    result.message = error.what();
  }
  result.milliseconds = std::chrono::duration_cast<std::chrono::milliseconds>(
                            std::chrono::steady_clock::now() - start)
                            .count();
  return result;
}

// Peak resident memory of this process so far, in KiB (Linux).
long long peakResidentKib() {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) return std::stoll(line.substr(6));
  }
  return -1;
}

}  // namespace

class HostileSizeTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;

  std::string write(const QString& name, const Bytes& bytes) {
    const std::string path = dir_.filePath(name).toStdString();
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
    return path;
  }

 private slots:
  void hugeDeclarationsInASmallBodyAreRefusedWithinASecond_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QByteArray>("bytes");
    QTest::addColumn<QString>("detachedName");  // a second file the first one points at
    QTest::addColumn<QByteArray>("detachedBytes");
    const Bytes body = randomBody();
    const auto qbytes = [](const Bytes& bytes) {
      return QByteArray(reinterpret_cast<const char*>(bytes.data()),
                        static_cast<qsizetype>(bytes.size()));
    };
    const QByteArray none;
    QTest::newRow("NIfTI") << "huge.nii" << qbytes(join(niftiHeader(), body)) << QString() << none;
    QTest::newRow("NIfTI gzip") << "huge.nii.gz"
                                << qbytes(deflateBytes(join(niftiHeader(), body), true))
                                << QString() << none;
    QTest::newRow("NRRD raw") << "huge.nrrd"
                              << qbytes(join(text(kNrrdHeader + "encoding: raw\n\n"), body))
                              << QString() << none;
    QTest::newRow("NRRD gzip") << "huge-gz.nrrd"
                               << qbytes(join(text(kNrrdHeader + "encoding: gzip\n\n"),
                                              deflateBytes(body, true)))
                               << QString() << none;
    QTest::newRow("NRRD detached")
        << "huge.nhdr" << qbytes(text(kNrrdHeader + "encoding: raw\ndata file: huge-body.raw\n\n"))
        << "huge-body.raw" << qbytes(body);
    QTest::newRow("MetaImage") << "huge.mha"
                               << qbytes(join(text(metaImageHeader(false, "LOCAL")), body))
                               << QString() << none;
    QTest::newRow("MetaImage zlib")
        << "huge-z.mha"
        << qbytes(join(text(metaImageHeader(true, "LOCAL")), deflateBytes(body, false)))
        << QString() << none;
    QTest::newRow("MetaImage detached")
        << "huge.mhd" << qbytes(text(metaImageHeader(false, "huge.raw"))) << "huge.raw"
        << qbytes(body);
    QTest::newRow("VTK ImageData") << "huge.vti" << qbytes(vtiFile(body)) << QString() << none;
    QTest::newRow("STL") << "huge.stl" << qbytes(stlFile(body)) << QString() << none;
    QTest::newRow("PLY") << "huge.ply" << qbytes(join(text(kPlyHeader), body)) << QString() << none;
    QTest::newRow("legacy VTK") << "huge.vtk" << qbytes(join(text(kLegacyVtkHeader), body))
                                << QString() << none;
  }

  void hugeDeclarationsInASmallBodyAreRefusedWithinASecond() {
    QFETCH(QString, name);
    QFETCH(QByteArray, bytes);
    QFETCH(QString, detachedName);
    QFETCH(QByteArray, detachedBytes);
    const auto asBytes = [](const QByteArray& array) { return Bytes(array.begin(), array.end()); };
    if (!detachedName.isEmpty()) write(detachedName, asBytes(detachedBytes));
    const std::string path = write(name, asBytes(bytes));
    QVERIFY(bytes.size() < 600 * 1024);

    const long long peakBefore = peakResidentKib();
    const Refusal refusal = openCase(path);
    const long long peakGrowthMib = (peakResidentKib() - peakBefore) / 1024;

    QVERIFY2(refusal.refused, "the file was accepted");
    QVERIFY2(
        refusal.code == DiagnosticCode::Truncated || refusal.code == DiagnosticCode::SizeOverBudget,
        refusal.message.c_str());
    QVERIFY2(refusal.message.find(name.toStdString()) != std::string::npos ||
                 (!detachedName.isEmpty() &&
                  refusal.message.find(detachedName.toStdString()) != std::string::npos),
             refusal.message.c_str());
    QVERIFY2(refusal.milliseconds < kSecond,
             qPrintable(QString::number(refusal.milliseconds) + " ms"));
    // Allocating (and zeroing) the declared size would raise the peak by gigabytes.
    QVERIFY2(peakGrowthMib < 200,
             qPrintable(QString::number(peakGrowthMib) + " MiB more at the peak"));
  }
};

QTEST_GUILESS_MAIN(HostileSizeTest)
#include "HostileSizeTest.moc"
