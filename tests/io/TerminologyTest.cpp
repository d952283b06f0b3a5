// The compiled-in terminology: TotalSegmentator label values, SNOMED codes and colours, and the
// fallback for unknown names. Also checks that the generated table matches data/terminology/.
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QtTest>

#include "TestData.h"
#include "io/segmentation/Terminology.h"
#include "io/segmentation/TotalSegmentatorTerminology.h"

using namespace diaphane;

namespace {

bool sameColor(const glm::vec3& a, int r, int g, int b) {
  return glm::length(a - glm::vec3(float(r), float(g), float(b)) / 255.0F) < 1e-6F;
}

}  // namespace

class TerminologyTest : public QObject {
  Q_OBJECT
 private slots:
  void totalSegmentatorValuesHaveNames() {
    QCOMPARE(Terminology::totalSegmentatorName(1), std::string("spleen"));
    QCOMPARE(Terminology::totalSegmentatorName(5), std::string("liver"));
    QCOMPARE(Terminology::totalSegmentatorName(3), std::string("kidney_left"));
    QCOMPARE(Terminology::totalSegmentatorMaxValue(), 117);
    QVERIFY(Terminology::totalSegmentatorName(0).empty());
    QVERIFY(Terminology::totalSegmentatorName(118).empty());
  }

  void knownStructuresGetSnomedCodeAndColour() {
    const LabelDescription liver = Terminology::describe("liver", 5);
    QCOMPARE(liver.name, std::string("Liver"));
    QCOMPARE(liver.terminologyCode, std::string("SCT:10200004"));
    QCOMPARE(liver.value, 5);
    QVERIFY(sameColor(liver.color, 221, 130, 101));
    const LabelDescription spleen = Terminology::describe("spleen");
    QCOMPARE(spleen.terminologyCode, std::string("SCT:78961009"));
    QVERIFY(sameColor(spleen.color, 157, 108, 162));
    const LabelDescription kidney = Terminology::describe("kidney_left");
    QCOMPARE(kidney.name, std::string("Kidney left"));
    QCOMPARE(kidney.terminologyCode, std::string("SCT:64033007"));
    // Lookup tolerates the display spelling.
    QCOMPARE(Terminology::describe("Kidney left").terminologyCode, std::string("SCT:64033007"));
  }

  void unknownNamesGetStableDistinctColours() {
    const LabelDescription a = Terminology::describe("my_tumour");
    QCOMPARE(a.name, std::string("My tumour"));
    QVERIFY(a.terminologyCode.empty());
    QCOMPARE(a.color, Terminology::describe("my_tumour").color);
    QVERIFY(glm::length(a.color - Terminology::describe("my_tumour_2").color) > 0.05F);
    for (int c = 0; c < 3; ++c) QVERIFY(a.color[c] >= 0.0F && a.color[c] <= 1.0F);
    // A known structure without a recommended colour (heart) falls back too.
    QVERIFY(!Terminology::recommendedColor("heart"));
    QCOMPARE(Terminology::describe("heart").color, Terminology::fallbackColor("heart"));
    QCOMPARE(Terminology::describe("heart").terminologyCode, std::string("SCT:80891009"));
  }

  // The committed C++ table must be what scripts/generate-terminology.py makes of data/terminology.
  void generatedTableMatchesDataFiles() {
    QFile labels(QString::fromStdString(test::repoPath("data/terminology/labels-total-v2.json")));
    QVERIFY(labels.open(QIODevice::ReadOnly));
    const QJsonObject json = QJsonDocument::fromJson(labels.readAll()).object();
    QCOMPARE(static_cast<std::size_t>(json.size()), TotalSegmentatorTerminology::labels().size());
    for (auto it = json.begin(); it != json.end(); ++it) {
      QCOMPARE(Terminology::totalSegmentatorName(it.key().toInt()),
               it.value().toString().toStdString());
    }
    QFile csv(QString::fromStdString(test::repoPath("data/terminology/snomed-mapping.csv")));
    QVERIFY(csv.open(QIODevice::ReadOnly | QIODevice::Text));
    const QStringList header = QString::fromUtf8(csv.readLine()).trimmed().split(',');
    const auto column = [&header](const char* name) { return header.indexOf(QString(name)); };
    std::size_t rows = 0;
    while (!csv.atEnd()) {
      const QStringList fields = QString::fromUtf8(csv.readLine()).trimmed().split(',');
      if (fields.size() < header.size() - 2 || fields[0].isEmpty()) continue;
      ++rows;
      const std::string name = fields[0].toStdString();
      const LabelDescription d = Terminology::describe(name);
      const QString code =
          fields[column("Type_CodingScheme")] + ":" + fields[column("Type_CodeValue")];
      QCOMPARE(QString::fromStdString(d.terminologyCode), code);
      if (!fields[column("Color_R")].isEmpty()) {
        QVERIFY(sameColor(d.color, fields[column("Color_R")].toInt(),
                          fields[column("Color_G")].toInt(), fields[column("Color_B")].toInt()));
      }
    }
    QCOMPARE(rows, TotalSegmentatorTerminology::records().size());
  }
};

QTEST_GUILESS_MAIN(TerminologyTest)
#include "TerminologyTest.moc"
