// An exported image carries no patient text unless the user turns it on: with the default
// options, a volume whose header names a patient gives exactly the pixels of one with no identity,
// and the PNG file holds the identity nowhere (no text chunk, no caption). Turning the option on
// draws the caption.
#include <QBuffer>
#include <QImage>
#include <QtTest>
#include <memory>

#include "model/Case.h"
#include "model/Volume.h"
#include "ui/ExportAnnotation.h"
#include "ui/ExportOptions.h"

using diaphane::Case;
using diaphane::Volume;
using diaphane::ui::ExportOptions;

namespace {

const std::string kName = "Doe^Jane";
const std::string kId = "PID-4711";
const std::string kBirthDate = "19610203";
const std::string kStudyDate = "20200417";

Case caseWith(bool identity) {
  auto volume = std::make_shared<Volume>(glm::ivec3(2, 2, 2), glm::dmat4(1.0),
                                         std::vector<std::int16_t>(8, 0));
  if (identity) {
    volume->info.patientName = kName;
    volume->info.patientId = kId;
    volume->info.patientBirthDate = kBirthDate;
    volume->info.studyDate = kStudyDate;
    volume->info.studyDescription = "CT abdomen";
  }
  Case shownCase;
  shownCase.volume = volume;
  return shownCase;
}

QImage rendering() {
  QImage image(640, 360, QImage::Format_RGB32);
  image.fill(QColor(40, 60, 80));
  return image;
}

QByteArray pngBytes(const QImage& image) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  image.save(&buffer, "PNG");
  return bytes;
}

}  // namespace

class ExportPrivacyTest : public QObject {
  Q_OBJECT

 private slots:
  void patientTextIsOffByDefault() {
    const ExportOptions defaults;
    QVERIFY(!defaults.patientText);
    const QImage withIdentity =
        diaphane::ui::annotateForExport(rendering(), caseWith(true), defaults);
    const QImage without = diaphane::ui::annotateForExport(rendering(), caseWith(false), defaults);
    QCOMPARE(withIdentity, without);  // the identity changed no pixel
    QVERIFY(withIdentity !=
            rendering().convertToFormat(QImage::Format_RGB32));  // the mark is drawn
    const QByteArray file = pngBytes(withIdentity);
    for (const std::string& value :
         {kName, kId, kBirthDate, kStudyDate, std::string("Doe"), std::string("Jane")}) {
      QVERIFY2(!file.contains(value.c_str()), "the PNG holds an identifying value");
    }
    QVERIFY(withIdentity.textKeys().isEmpty());
  }

  void patientTextAppearsOnlyWhenTurnedOn() {
    ExportOptions options;
    options.patientText = true;
    const QImage withIdentity =
        diaphane::ui::annotateForExport(rendering(), caseWith(true), options);
    const QImage without = diaphane::ui::annotateForExport(rendering(), caseWith(false), options);
    QVERIFY(withIdentity != without);  // the caption is drawn
    // Drawn into the pixels only: still no text chunk in the file.
    QVERIFY(!pngBytes(withIdentity).contains(kName.c_str()));
  }
};

QTEST_MAIN(ExportPrivacyTest)
#include "ExportPrivacyTest.moc"
