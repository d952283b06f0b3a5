// Hostile and damaged input: declared sizes far beyond the data, JPEG 2000 codestreams that
// declare huge images, and truncated copies of real files must end in a diagnostic naming the
// file, quickly, without a crash or a large allocation.
#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcpixel.h>
#include <dcmtk/dcmdata/dcpixseq.h>
#include <dcmtk/dcmdata/dcpxitem.h>
#include <dcmtk/dcmdata/dcuid.h>

#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QtTest>
#include <algorithm>
#include <cstdint>
#include <vector>

#include "TestData.h"
#include "ZlibBytes.h"
#include "io/dicom/DicomSeriesReader.h"
#include "model/LoadError.h"
#include "util/MemoryBudget.h"

using namespace diaphane;

namespace {

void putImageHeader(DcmDataset& ds, int rows, int columns, const char* frames) {
  ds.putAndInsertString(DCM_SOPClassUID, UID_CTImageStorage);
  ds.putAndInsertString(DCM_SOPInstanceUID, "1.2.826.0.1.3680043.10.1002.1");
  ds.putAndInsertString(DCM_StudyInstanceUID, "1.2.826.0.1.3680043.10.1002");
  ds.putAndInsertString(DCM_SeriesInstanceUID, "1.2.826.0.1.3680043.10.1002.2");
  ds.putAndInsertString(DCM_Modality, "CT");
  ds.putAndInsertUint16(DCM_Rows, static_cast<Uint16>(rows));
  ds.putAndInsertUint16(DCM_Columns, static_cast<Uint16>(columns));
  ds.putAndInsertString(DCM_NumberOfFrames, frames);
  ds.putAndInsertUint16(DCM_SamplesPerPixel, 1);
  ds.putAndInsertString(DCM_PhotometricInterpretation, "MONOCHROME2");
  ds.putAndInsertUint16(DCM_BitsAllocated, 16);
  ds.putAndInsertUint16(DCM_BitsStored, 16);
  ds.putAndInsertUint16(DCM_HighBit, 15);
  ds.putAndInsertUint16(DCM_PixelRepresentation, 1);
}

// A JPEG 2000 file whose single fragment is `codestream`.
void writeJpeg2000(const QString& path, int rows, int columns, const char* frames,
                   const std::vector<Uint8>& codestream) {
  DcmFileFormat file;
  DcmDataset& ds = *file.getDataset();
  putImageHeader(ds, rows, columns, frames);
  auto* sequence = new DcmPixelSequence(DCM_PixelSequenceTag);
  sequence->insert(new DcmPixelItem(DCM_PixelItemTag));  // empty offset table
  auto* fragment = new DcmPixelItem(DCM_PixelItemTag);
  fragment->putUint8Array(codestream.data(), static_cast<Uint32>(codestream.size()));
  sequence->insert(fragment);
  auto* pixelData = new DcmPixelData(DCM_PixelData);
  pixelData->putOriginalRepresentation(EXS_JPEG2000LosslessOnly, nullptr, sequence);
  ds.insert(pixelData);
  QVERIFY(file.saveFile(path.toStdString().c_str(), EXS_JPEG2000LosslessOnly).good());
}

void put16(std::vector<Uint8>& out, unsigned value) {
  out.push_back(static_cast<Uint8>(value >> 8U));
  out.push_back(static_cast<Uint8>(value & 0xFFU));
}
void put32(std::vector<Uint8>& out, unsigned value) {
  put16(out, value >> 16U);
  put16(out, value & 0xFFFFU);
}

// SOC + SIZ of a one-component 16-bit image of width x height; with `complete`, also the COD,
// QCD, SOT and SOD markers, so that OpenJPEG accepts the main header. Then garbage.
std::vector<Uint8> codestreamHeader(unsigned width, unsigned height, bool complete = false) {
  std::vector<Uint8> out{0xFF, 0x4F, 0xFF, 0x51};
  put16(out, 41);  // Lsiz for one component
  put16(out, 0);   // Rsiz
  put32(out, width);
  put32(out, height);
  put32(out, 0);
  put32(out, 0);
  put32(out, width);  // one tile
  put32(out, height);
  put32(out, 0);
  put32(out, 0);
  put16(out, 1);      // components
  out.push_back(15);  // 16 bit unsigned
  out.push_back(1);
  out.push_back(1);
  if (complete) {
    // COD: LRCP, one layer, no MCT, no decomposition, 64x64 code blocks, reversible 5/3.
    for (const unsigned byte : {0xFFU, 0x52U, 0x00U, 0x0CU, 0x00U, 0x00U, 0x00U, 0x01U, 0x00U,
                                0x00U, 0x04U, 0x04U, 0x00U, 0x01U}) {
      out.push_back(static_cast<Uint8>(byte));
    }
    // QCD: no quantisation, two guard bits, one sub-band.
    for (const unsigned byte : {0xFFU, 0x5CU, 0x00U, 0x04U, 0x40U, 0x80U}) {
      out.push_back(static_cast<Uint8>(byte));
    }
    // SOT for tile 0 (length unknown), then SOD.
    for (const unsigned byte : {0xFFU, 0x90U, 0x00U, 0x0AU, 0x00U, 0x00U, 0x00U, 0x00U, 0x00U,
                                0x00U, 0x00U, 0x01U, 0xFFU, 0x93U}) {
      out.push_back(static_cast<Uint8>(byte));
    }
  }
  for (int i = 0; i < 200; ++i) out.push_back(static_cast<Uint8>(i * 37));
  return out;
}

struct Failure {
  DiagnosticCode code = DiagnosticCode::Cancelled;
  std::string file;
  std::string message;
  qint64 milliseconds = 0;
};

Failure failureOf(const std::string& path) {
  Failure failure;
  QElapsedTimer timer;
  timer.start();
  Diagnostics diagnostics;
  try {
    (void)DicomSeriesReader().read(path, "", diagnostics);
    failure.file = "<loaded>";
  } catch (const LoadError& error) {
    failure.code = error.diagnostic().code;
    failure.file = error.diagnostic().file;
    failure.message = error.what();
  }
  failure.milliseconds = timer.elapsed();
  return failure;
}

// A deflated Part 10 file split into its meta information and its inflated dataset, so that a
// test can damage the dataset DCMTK wrote and deflate it again.
struct DeflatedFile {
  std::vector<unsigned char> meta;
  std::vector<unsigned char> dataset;
};

std::uint32_t little32(const std::vector<unsigned char>& bytes, std::size_t at) {
  return static_cast<std::uint32_t>(bytes[at]) | (static_cast<std::uint32_t>(bytes[at + 1]) << 8U) |
         (static_cast<std::uint32_t>(bytes[at + 2]) << 16U) |
         (static_cast<std::uint32_t>(bytes[at + 3]) << 24U);
}

void appendLittle(std::vector<unsigned char>& out, std::uint32_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<unsigned char>(value >> (8 * i)));
}

// Tag, explicit VR and 4-byte length of an element with a long VR.
void appendLongElementHeader(std::vector<unsigned char>& out, std::uint16_t group,
                             std::uint16_t element, const char* vr, std::uint32_t length) {
  appendLittle(out, group, 2);
  appendLittle(out, element, 2);
  out.push_back(static_cast<unsigned char>(vr[0]));
  out.push_back(static_cast<unsigned char>(vr[1]));
  appendLittle(out, 0, 2);
  appendLittle(out, length, 4);
}

// A 16 x 16 CT image in Deflated Explicit VR Little Endian, as DCMTK writes it.
DeflatedFile deflatedImage(const QString& path) {
  DcmFileFormat file;
  putImageHeader(*file.getDataset(), 16, 16, "1");
  std::vector<Uint16> pixels(256, 7);
  file.getDataset()->putAndInsertUint16Array(DCM_PixelData, pixels.data(), pixels.size());
  if (file.saveFile(path.toStdString().c_str(), EXS_DeflatedLittleEndianExplicit).bad()) return {};
  QFile in(path);
  if (!in.open(QIODevice::ReadOnly)) return {};
  const QByteArray bytes = in.readAll();
  const std::vector<unsigned char> all(bytes.begin(), bytes.end());
  // (0002,0000) UL group length: its value at 140 counts the meta bytes after it.
  const std::size_t metaEnd = 144 + little32(all, 140);
  DeflatedFile deflated;
  deflated.meta.assign(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(metaEnd));
  deflated.dataset =
      test::inflateRawBytes({all.begin() + static_cast<std::ptrdiff_t>(metaEnd), all.end()});
  return deflated;
}

void writeDeflated(const QString& path, const DeflatedFile& deflated) {
  QFile out(path);
  QVERIFY(out.open(QIODevice::WriteOnly | QIODevice::Truncate));
  std::vector<unsigned char> bytes = deflated.meta;
  const auto compressed = test::deflateBytes(deflated.dataset, test::ZlibFraming::Raw);
  bytes.insert(bytes.end(), compressed.begin(), compressed.end());
  QCOMPARE(
      out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<qint64>(bytes.size())),
      static_cast<qint64>(bytes.size()));
}

constexpr std::uint32_t kHugeLength = 0xF0000000U;

bool cleanDamageCode(DiagnosticCode code) {
  return code == DiagnosticCode::Truncated || code == DiagnosticCode::DecodeFailed ||
         code == DiagnosticCode::Malformed || code == DiagnosticCode::UnknownFormat;
}

}  // namespace

class DicomHostileTest : public QObject {
  Q_OBJECT
 private slots:
  void hugeDeclaredFramesAreRefusedFast() {
    QTemporaryDir dir;
    const QString path = dir.filePath("huge.dcm");
    DcmFileFormat file;
    putImageHeader(*file.getDataset(), 65535, 65535, "1000");
    std::vector<Uint16> body(250 * 1024, 7);  // 500 KB
    file.getDataset()->putAndInsertUint16Array(DCM_PixelData, body.data(),
                                               static_cast<unsigned long>(body.size()));
    QVERIFY(file.saveFile(path.toStdString().c_str(), EXS_LittleEndianExplicit).good());
    const Failure failure = failureOf(path.toStdString());
    QVERIFY(failure.code == DiagnosticCode::SizeOverBudget ||
            failure.code == DiagnosticCode::Truncated);
    QCOMPARE(failure.file, path.toStdString());
    QVERIFY2(failure.milliseconds < 1000, qPrintable(QString::number(failure.milliseconds)));
  }

  void declaredSizeLargerThanBodyIsTruncated() {
    QTemporaryDir dir;
    const QString path = dir.filePath("short.dcm");
    DcmFileFormat file;
    putImageHeader(*file.getDataset(), 512, 512, "4");  // needs 2 MiB
    std::vector<Uint16> body(250 * 1024, 7);
    file.getDataset()->putAndInsertUint16Array(DCM_PixelData, body.data(),
                                               static_cast<unsigned long>(body.size()));
    QVERIFY(file.saveFile(path.toStdString().c_str(), EXS_LittleEndianExplicit).good());
    const Failure failure = failureOf(path.toStdString());
    QCOMPARE(failure.code, DiagnosticCode::Truncated);
    QCOMPARE(failure.file, path.toStdString());
  }

  void compressedHugeDeclarationIsRefusedBeforeDecoding() {
    QTemporaryDir dir;
    const QString path = dir.filePath("huge-j2k.dcm");
    writeJpeg2000(path, 65535, 65535, "1000", codestreamHeader(65535, 65535));
    const Failure failure = failureOf(path.toStdString());
    QCOMPARE(failure.code, DiagnosticCode::SizeOverBudget);
    QVERIFY(failure.milliseconds < 1000);
  }

  // The DICOM header is small and honest; the codestream inside claims 60000 x 60000.
  void codestreamDeclaringHugeImageIsRefused() {
    QTemporaryDir dir;
    const QString path = dir.filePath("lying-codestream.dcm");
    writeJpeg2000(path, 64, 64, "1", codestreamHeader(60000, 60000, true));
    const auto saved = MemoryBudget::limitBytes();
    MemoryBudget::setLimitBytes(1ULL << 30);  // 60000^2 x 4 bytes is 13.4 GiB
    const Failure failure = failureOf(path.toStdString());
    MemoryBudget::setLimitBytes(saved);
    QCOMPARE(failure.code, DiagnosticCode::SizeOverBudget);
    QCOMPARE(failure.file, path.toStdString());
    QVERIFY(failure.milliseconds < 1000);
  }

  void garbageCodestreamFailsToDecode() {
    QTemporaryDir dir;
    const QString path = dir.filePath("garbage-j2k.dcm");
    writeJpeg2000(path, 64, 64, "1", codestreamHeader(64, 64));
    const Failure failure = failureOf(path.toStdString());
    QCOMPARE(failure.code, DiagnosticCode::DecodeFailed);
    QVERIFY(failure.milliseconds < 1000);
  }

  // DCMTK cannot check lengths in a deflated dataset against the bytes left, and allocates what
  // a header declares; our walk of the inflated dataset refuses it.
  void deflatedFileLoads() {
    QTemporaryDir dir;
    const QString path = dir.filePath("deflated.dcm");
    writeDeflated(path, deflatedImage(path));
    QCOMPARE(failureOf(path.toStdString()).file, std::string("<loaded>"));
  }

  void deflatedElementLongerThanDatasetIsRefused() {
    QTemporaryDir dir;
    const QString path = dir.filePath("deflated-huge.dcm");
    DeflatedFile deflated = deflatedImage(path);
    const std::vector<unsigned char> pixelHeader{0xE0, 0x7F, 0x10, 0x00, 'O', 'W', 0, 0};
    const auto found = std::search(deflated.dataset.begin(), deflated.dataset.end(),
                                   pixelHeader.begin(), pixelHeader.end());
    QVERIFY(found != deflated.dataset.end());
    const auto lengthAt =
        static_cast<std::size_t>(found - deflated.dataset.begin()) + pixelHeader.size();
    for (std::size_t i = 0; i < 4; ++i)
      deflated.dataset[lengthAt + i] = static_cast<unsigned char>(kHugeLength >> (8 * i));
    writeDeflated(path, deflated);
    const Failure failure = failureOf(path.toStdString());
    QCOMPARE(failure.code, DiagnosticCode::Truncated);
    QCOMPARE(failure.file, path.toStdString());
    QVERIFY2(failure.message.find("element value of 4026531840 bytes") != std::string::npos,
             failure.message.c_str());
    QVERIFY2(failure.milliseconds < 1000, qPrintable(QString::number(failure.milliseconds)));
  }

  // File meta information whose transfer syntax lies past the precheck's first read (16 KiB) is
  // still found: (0002,0001), before it, is made 20 000 bytes long.
  void longMetaInformationIsStillChecked() {
    QTemporaryDir dir;
    const QString path = dir.filePath("deflated-long-meta.dcm");
    DeflatedFile deflated = deflatedImage(path);
    constexpr std::size_t versionAt = 144;  // (0002,0001) OB, right after the group length
    QCOMPARE(little32(deflated.meta, versionAt), 0x00010002U);
    constexpr std::uint32_t extraBytes = 20000;
    const std::uint32_t versionLength = little32(deflated.meta, versionAt + 8) + extraBytes;
    const std::uint32_t groupLength = little32(deflated.meta, 140) + extraBytes;
    for (std::size_t i = 0; i < 4; ++i) {
      deflated.meta[140 + i] = static_cast<unsigned char>(groupLength >> (8 * i));
      deflated.meta[versionAt + 8 + i] = static_cast<unsigned char>(versionLength >> (8 * i));
    }
    deflated.meta.insert(deflated.meta.begin() + static_cast<std::ptrdiff_t>(versionAt + 12),
                         extraBytes, 0);
    appendLongElementHeader(deflated.dataset, 0xFFFC, 0xFFFC, "OB", kHugeLength);
    writeDeflated(path, deflated);
    const Failure failure = failureOf(path.toStdString());
    QCOMPARE(failure.code, DiagnosticCode::Truncated);
    QVERIFY2(failure.message.find("element value of 4026531840 bytes") != std::string::npos,
             failure.message.c_str());
  }

  // An explicit UN of undefined length is read as a sequence in implicit VR: the huge length
  // inside it is found too.
  void hugeElementInsideImplicitSequenceIsRefused() {
    QTemporaryDir dir;
    const QString path = dir.filePath("deflated-un.dcm");
    DeflatedFile deflated = deflatedImage(path);
    appendLongElementHeader(deflated.dataset, 0x7FE1, 0x1010, "UN", 0xFFFFFFFFU);
    appendLittle(deflated.dataset, 0xE000FFFEU, 4);  // item of undefined length
    appendLittle(deflated.dataset, 0xFFFFFFFFU, 4);
    appendLittle(deflated.dataset, 0x10117FE1U, 4);  // implicit VR: tag, 4-byte length
    appendLittle(deflated.dataset, kHugeLength, 4);
    writeDeflated(path, deflated);
    const Failure failure = failureOf(path.toStdString());
    QCOMPARE(failure.code, DiagnosticCode::Truncated);
    QVERIFY2(failure.message.find("element value of 4026531840 bytes") != std::string::npos,
             failure.message.c_str());
  }

  // 64 MiB of zeros deflate to 64 KB; DCMTK would hold them all in memory.
  void deflateBombOverBudgetIsRefused() {
    QTemporaryDir dir;
    const QString path = dir.filePath("deflate-bomb.dcm");
    DeflatedFile deflated = deflatedImage(path);
    constexpr std::uint32_t bombBytes = 64U << 20U;
    appendLongElementHeader(deflated.dataset, 0xFFFC, 0xFFFC, "OB", bombBytes);
    deflated.dataset.resize(deflated.dataset.size() + bombBytes, 0);
    writeDeflated(path, deflated);
    QVERIFY(QFileInfo(path).size() < 1 << 20);
    const auto saved = MemoryBudget::limitBytes();
    MemoryBudget::setLimitBytes(16U << 20U);
    const Failure failure = failureOf(path.toStdString());
    MemoryBudget::setLimitBytes(saved);
    QCOMPARE(failure.code, DiagnosticCode::SizeOverBudget);
    QCOMPARE(failure.file, path.toStdString());
    QVERIFY2(failure.message.find("inflated DICOM dataset") != std::string::npos,
             failure.message.c_str());
    QVERIFY2(failure.milliseconds < 1000, qPrintable(QString::number(failure.milliseconds)));
  }

  // Cut real files (uncompressed, JPEG 2000, JPEG-LS, RLE) at many lengths.
  void truncatedRealFilesGiveCleanDiagnostics() {
    DIAPHANE_REQUIRE_SHARED_DATA();
    const QDir j2k(QString::fromStdString(test::sharedPath("totalseg-abdomen-ct/ct-dicom-j2k")));
    const QStringList sources{
        QString::fromStdString(test::sharedPath("wg04-compressed/data/WG04/REF/CT1_UNC.dcm")),
        j2k.filePath(j2k.entryList(QDir::Files, QDir::Name).first()),
        QString::fromStdString(test::sharedPath("wg04-compressed/data/WG04/JLSL/CT1_JLSL")),
        QString::fromStdString(test::sharedPath("wg04-compressed/data/WG04/RLE/MR1_RLE")),
        QString::fromStdString(test::sharedPath("wg04-compressed/data/WG04/JPLL/MR2_JPLL"))};
    QTemporaryDir dir;
    for (const QString& source : sources) {
      QFile in(source);
      QVERIFY(in.open(QIODevice::ReadOnly));
      const QByteArray bytes = in.readAll();
      for (const double fraction : {0.05, 0.3, 0.5, 0.9, 0.999}) {
        const QString path = dir.filePath(QStringLiteral("cut-%1").arg(fraction));
        QFile out(path);
        QVERIFY(out.open(QIODevice::WriteOnly));
        out.write(bytes.left(qsizetype(double(bytes.size()) * fraction)));
        out.close();
        const Failure failure = failureOf(path.toStdString());
        const QByteArray name = QFileInfo(source).fileName().toLatin1() + " cut at " +
                                QByteArray::number(fraction) + ": " + codeName(failure.code);
        QVERIFY2(cleanDamageCode(failure.code), name);
        QVERIFY2(failure.file == path.toStdString(), name);
      }
    }
  }
};

QTEST_GUILESS_MAIN(DicomHostileTest)
#include "DicomHostileTest.moc"
