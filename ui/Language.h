#pragma once
// The user interface language: the system locale unless the user chose one in the settings
// (QSettings "ui/language"). Applying a language swaps the installed translators; Qt then sends
// every widget a LanguageChange event, on which the window translates itself again.
#include <QList>
#include <QString>

namespace diaphane::ui {

class Language {
 public:
  struct Choice {
    QString code;        // "de", "fr", ...; empty for the system language
    QString nativeName;  // the language's name in itself (never translated)
  };

  // English (the source language) and every translation compiled in.
  [[nodiscard]] static QList<Choice> choices();
  // The saved choice; empty: follow the system locale.
  [[nodiscard]] static QString saved();
  static void save(const QString& code);
  // Installs our translation and Qt's own for `code` (empty: the system locale).
  static void apply(const QString& code);
  // The language in effect ("en" when nothing is translated).
  [[nodiscard]] static QString current();
};

}  // namespace diaphane::ui
