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
#include <vector>

#include "TestData.h"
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
  }
  failure.milliseconds = timer.elapsed();
  return failure;
}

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
    QVERIFY(failure.code == DiagnosticCode::SizeOverBudget || failure.code == DiagnosticCode::Truncated);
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
