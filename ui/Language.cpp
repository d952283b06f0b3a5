#include "ui/Language.h"

#include <QCoreApplication>
#include <QLibraryInfo>
#include <QLocale>
#include <QSettings>
#include <QTranslator>

namespace diaphane::ui {
namespace {

const QString kSettingsKey = QStringLiteral("ui/language");

// Owned by the application object, so that they live as long as the translations are used.
QTranslator* ours = nullptr;
QTranslator* qtOwn = nullptr;
QString active = QStringLiteral("en");

void removeInstalled() {
  for (QTranslator** translator : {&ours, &qtOwn}) {
    if (*translator == nullptr) continue;
    QCoreApplication::removeTranslator(*translator);
    delete *translator;
    *translator = nullptr;
  }
}

}  // namespace

QList<Language::Choice> Language::choices() {
  return {{QStringLiteral("en"), QStringLiteral("English")},
          {QStringLiteral("de"), QStringLiteral("Deutsch")},
          {QStringLiteral("es"), QStringLiteral("Español")},
          {QStringLiteral("fr"), QStringLiteral("Français")}};
}

QString Language::saved() { return QSettings().value(kSettingsKey).toString(); }

void Language::save(const QString& code) { QSettings().setValue(kSettingsKey, code); }

void Language::apply(const QString& code) {
  removeInstalled();
  const QLocale locale = code.isEmpty() ? QLocale() : QLocale(code);
  active = QStringLiteral("en");
  auto* translation = new QTranslator(QCoreApplication::instance());
  if (translation->load(locale, QStringLiteral("diaphane"), QStringLiteral("_"),
                        QStringLiteral(":/i18n"))) {
    QCoreApplication::installTranslator(translation);
    ours = translation;
    active = translation->language().section(QLatin1Char('_'), 0, 0);
  } else {
    delete translation;
  }
  // Qt's own dialogs (file, colour, message boxes) in the same language.
  auto* qtTranslation = new QTranslator(QCoreApplication::instance());
  if (qtTranslation->load(locale, QStringLiteral("qtbase"), QStringLiteral("_"),
                          QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
    QCoreApplication::installTranslator(qtTranslation);
    qtOwn = qtTranslation;
  } else {
    delete qtTranslation;
  }
}

QString Language::current() { return active; }

}  // namespace diaphane::ui
