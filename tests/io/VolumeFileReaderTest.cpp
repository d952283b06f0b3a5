// VolumeFileReader: format choice by extension and by content, unknown and missing files,
// cancellation through LoadOptions, and label descriptions only for NRRD.
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>
#include <string>

#include "TestData.h"
#include "io/volume/VolumeFileReader.h"
#include "model/LoadError.h"

using namespace diaphane;

class VolumeFileReaderTest : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;
  std::string write(const char* name, const std::string& content) {
    const std::string file = dir_.filePath(name).toStdString();
    std::ofstream(file, std::ios::binary) << content;
    return file;
  }

 private slots:
  void unknownFormatIsRefused() {
    const std::string file = write("notes.txt", "just some text\n");
    QVERIFY(!VolumeFileReader::canRead(file));
    Diagnostics d;
    try {
      (void)VolumeFileReader::read(file, d);
      QFAIL("no LoadError");
    } catch (const LoadError& error) {
      QCOMPARE(error.diagnostic().code, DiagnosticCode::UnknownFormat);
      QVERIFY(std::string(error.what()).find("notes.txt") != std::string::npos);
    }
  }
  void missingFile() {
    const std::string file = dir_.filePath("absent.nrrd").toStdString();
    QVERIFY(!VolumeFileReader::canRead(file));
    Diagnostics d;
    QVERIFY_THROWS_EXCEPTION(LoadError, (void)VolumeFileReader::read(file, d));
  }
  void metaImageSniffedAndCancelled() {
    std::string content =
        "NDims = 3\nDimSize = 2 1 1\nElementType = MET_UCHAR\n"
        "ElementDataFile = LOCAL\n";
    content += std::string("\x05\x07", 2);
    const std::string file = write("image.dat", content);
    QVERIFY(VolumeFileReader::canRead(file));
    Diagnostics d;
    const Volume v = VolumeFileReader::read(file, d);
    QCOMPARE(v.at(1, 0, 0), std::int16_t{7});
    QCOMPARE(v.info.sourceFormat, std::string("MetaImage"));
    QVERIFY(VolumeFileReader::readLabelDescriptions(file, d).empty());

    LoadOptions options;
    options.progress = [](double) { return false; };
    try {
      (void)VolumeFileReader::read(file, d, options);
      QFAIL("not cancelled");
    } catch (const LoadError& error) {
      QCOMPARE(error.diagnostic().code, DiagnosticCode::Cancelled);
    }
  }
  void extensionsAreRecognised() {
    for (const char* name :
         {"a.nii", "b.NII.GZ", "c.nrrd", "d.nhdr", "e.seg.nrrd", "f.mha", "g.MHD", "h.vti"}) {
      QVERIFY2(VolumeFileReader::canRead(write(name, "x")), name);
    }
  }
};

QTEST_GUILESS_MAIN(VolumeFileReaderTest)
#include "VolumeFileReaderTest.moc"
