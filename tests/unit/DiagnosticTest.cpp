// Every diagnostic code's template names exactly the parameters its table lists, in that order;
// a diagnostic made for any code fills every placeholder of its template; the German, French and
// Spanish templates keep the same placeholders. Call sites cannot pass other names: that is a
// compile error, checked by the unit.DiagnosticParameterCheck* tests (DiagnosticCompileCheck.cpp).
#include <QFile>
#include <QXmlStreamReader>
#include <QtTest>
#include <map>
#include <set>
#include <utility>

#include "model/Diagnostics.h"
#include "model/LoadError.h"

using namespace diaphane;

namespace {

std::vector<std::string> tableNames(DiagnosticCode code) {
  const DiagnosticParameterNames names = parameterNames(code);
  std::vector<std::string> list;
  for (std::size_t i = 0; i < names.count; ++i) list.emplace_back(names[i]);
  return list;
}

QString joined(const std::vector<std::string>& names) {
  QStringList list;
  for (const std::string& name : names) list << QString::fromStdString(name);
  return list.join(QStringLiteral(", "));
}

// The sample value of a parameter: its name in angle brackets, so that a test sees where it went.
std::string sampleValue(std::string_view name) { return "<" + std::string(name) + ">"; }

// A diagnostic of `Code` made the way call sites make them, every parameter given.
template <DiagnosticCode Code, std::size_t... Index>
Diagnostic sampleOf(std::index_sequence<Index...>) {
  return Diagnostic::of<Code>("sample.dcm",
                              DiagnosticParameter<Code, Index>{
                                  DiagnosticParameterName<Code, Index>(parameterNames(Code)[Index]),
                                  sampleValue(parameterNames(Code)[Index])}...);
}

template <std::size_t... K>
std::vector<Diagnostic> samplesOfEveryCode(std::index_sequence<K...>) {
  return {sampleOf<kAllDiagnosticCodes[K]>(
      std::make_index_sequence<parameterNames(kAllDiagnosticCodes[K]).count>())...};
}

// source -> translation of the "Diagnostic" context of a Qt Linguist file.
std::map<QString, QString> diagnosticTranslations(const QString& path) {
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly)) return {};
  std::map<QString, QString> messages;
  QXmlStreamReader xml(&file);
  QString context;
  QString source;
  while (!xml.atEnd()) {
    if (xml.readNext() != QXmlStreamReader::StartElement) continue;
    if (xml.name() == QLatin1String("name")) context = xml.readElementText();
    if (xml.name() == QLatin1String("source")) source = xml.readElementText();
    if (xml.name() == QLatin1String("translation") && context == QLatin1String("Diagnostic")) {
      messages[source] = xml.readElementText();
    }
  }
  return messages;
}

}  // namespace

class DiagnosticTest : public QObject {
  Q_OBJECT
 private slots:
  void everyCodeIsListedOnceWithItsOwnName() {
    std::set<std::string> names;
    for (const DiagnosticCode code : kAllDiagnosticCodes) {
      QVERIFY(std::string(codeName(code)) != "unknown");
      QVERIFY2(names.insert(codeName(code)).second, codeName(code));
    }
    QCOMPARE(names.size(), static_cast<std::size_t>(DiagnosticCode::Cancelled) + 1);
  }

  void templateNamesTheTableParameters_data() {
    QTest::addColumn<int>("code");
    for (const DiagnosticCode code : kAllDiagnosticCodes)
      QTest::newRow(codeName(code)) << static_cast<int>(code);
  }
  void templateNamesTheTableParameters() {
    QFETCH(int, code);
    const auto diagnosticCode = static_cast<DiagnosticCode>(code);
    const std::vector<std::string> placeholders =
        templatePlaceholders(messageTemplate(diagnosticCode));
    QVERIFY2(placeholders == tableNames(diagnosticCode),
             qPrintable(QStringLiteral("template \"%1\" has {%2}, parameterNames has {%3}")
                            .arg(QString::fromUtf8(messageTemplate(diagnosticCode)),
                                 joined(placeholders), joined(tableNames(diagnosticCode)))));
  }

  // The mistake this guards against: the gantry-tilt warning passed "angle" to a template that
  // wants {degrees}, and read "gantry tilt of  degrees".
  void placeholdersAreFoundInOrderOnce() {
    QCOMPARE(templatePlaceholders("gantry tilt of {degrees} degrees"),
             std::vector<std::string>{"degrees"});
    QCOMPARE(templatePlaceholders("{a} and {b}, then {a}"), (std::vector<std::string>{"a", "b"}));
    QVERIFY(templatePlaceholders("no placeholder").empty());
    QVERIFY(templatePlaceholders("gantry tilt of {degrees} degrees") !=
            std::vector<std::string>{"angle"});
  }

  void everyCodeFillsEveryPlaceholder() {
    const std::vector<Diagnostic> samples =
        samplesOfEveryCode(std::make_index_sequence<kAllDiagnosticCodes.size()>());
    QCOMPARE(samples.size(), kAllDiagnosticCodes.size());
    for (const Diagnostic& sample : samples) {
      const std::string text = problemText(sample);
      QVERIFY2(text.find('{') == std::string::npos && text.find('}') == std::string::npos,
               text.c_str());
      for (const std::string& name : tableNames(sample.code)) {
        QVERIFY2(text.find(sampleValue(name)) != std::string::npos,
                 (text + ": no " + name).c_str());
      }
      QCOMPARE(sample.params.size(), parameterNames(sample.code).count);
      QCOMPARE(describe(sample), "error: sample.dcm: " + text);
    }
  }

  void gantryTiltReadsItsDegrees() {
    const Diagnostic tilt = Diagnostic::of<DiagnosticCode::GantryTilt>("a.dcm", {"degrees", "15"});
    QCOMPARE(problemText(tilt),
             std::string("gantry tilt of 15 degrees; the sheared geometry is kept"));
    QCOMPARE(tilt.param("degrees"), std::string("15"));
  }

  void warnAndInformSetTheSeverity() {
    Diagnostics diagnostics;
    diagnostics.warn(Diagnostic::of<DiagnosticCode::MeshUnits>("m.gltf", {"reason", "metres"}));
    diagnostics.inform(Diagnostic::of<DiagnosticCode::MeshNormalsComputed>("m.gltf"));
    diagnostics.add(Diagnostic::of<DiagnosticCode::FileNotFound>("x.nii"));
    const std::vector<Diagnostic> items = diagnostics.items();
    QCOMPARE(items.size(), std::size_t{3});
    QCOMPARE(items[0].severity, Severity::Warning);
    QCOMPARE(items[1].severity, Severity::Info);
    QCOMPARE(items[2].severity, Severity::Error);
  }

  void reasonCodesCarryTheReason() {
    const LoadError error(
        Diagnostic::withReason(DiagnosticCode::CaseFileInvalid, "c.diaphane.json", "bad"));
    QCOMPARE(error.diagnostic().code, DiagnosticCode::CaseFileInvalid);
    QCOMPARE(std::string(error.what()),
             std::string("error: c.diaphane.json: invalid case file: bad"));
  }

  // A translation that dropped or renamed a placeholder would show a blank in the UI.
  void translationsKeepThePlaceholders_data() {
    QTest::addColumn<QString>("language");
    for (const char* language : {"de", "fr", "es"})
      QTest::newRow(language) << QString::fromLatin1(language);
  }
  void translationsKeepThePlaceholders() {
    QFETCH(QString, language);
    const QString path =
        QStringLiteral(DIAPHANE_SOURCE_DIR "/translations/diaphane_%1.ts").arg(language);
    const std::map<QString, QString> translations = diagnosticTranslations(path);
    QVERIFY2(!translations.empty(), qPrintable(path));
    for (const DiagnosticCode code : kAllDiagnosticCodes) {
      const QString source = QString::fromUtf8(messageTemplate(code));
      const auto found = translations.find(source);
      QVERIFY2(found != translations.end(),
               qPrintable(language + QStringLiteral(": no translation of ") + source));
      std::vector<std::string> translated = templatePlaceholders(found->second.toStdString());
      std::vector<std::string> expected = tableNames(code);
      std::sort(translated.begin(), translated.end());  // word order may differ between languages
      std::sort(expected.begin(), expected.end());
      QVERIFY2(translated == expected, qPrintable(language + QStringLiteral(": ") + found->second));
    }
  }
};

QTEST_GUILESS_MAIN(DiagnosticTest)
#include "DiagnosticTest.moc"
