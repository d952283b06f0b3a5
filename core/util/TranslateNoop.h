#pragma once
// Marks an English string of core for translation without linking Qt: the macro is the string
// itself, and Qt's lupdate is told to read it as QT_TRANSLATE_NOOP (ui/CMakeLists.txt), so the
// UI can translate the string in `context` at run time.
#define DIAPHANE_TRANSLATE_NOOP(context, text) text
