#pragma once
// Locates the shared real data for tests. A test that needs it and lacks it calls
// DIAPHANE_REQUIRE_SHARED_DATA(), which skips with "skipped: no shared data" and never fails.
#include <QString>
#include <QtTest>
#include <string>

namespace diaphane::test {

// Root of ../shared/data (or $DIAPHANE_SHARED_DATA); empty when absent.
QString sharedDataRoot();
// Absolute path of a file or folder inside the shared data; empty when the data is absent.
std::string sharedPath(const QString& relative);
// The repository's own data/ folder (demo case, test inputs).
std::string repoPath(const QString& relative);

}  // namespace diaphane::test

#define DIAPHANE_REQUIRE_SHARED_DATA()                                                \
  do {                                                                                \
    if (diaphane::test::sharedDataRoot().isEmpty()) QSKIP("skipped: no shared data"); \
  } while (false)
