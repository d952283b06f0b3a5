// MemoryBudget refuses sizes that overflow 64 bits or exceed the budget, and truncated bodies.
#include <QtTest>

#include "model/LoadError.h"
#include "util/MemoryBudget.h"

using namespace diaphane;

class MemoryBudgetTest : public QObject {
  Q_OBJECT
 private slots:
  void productWithinBudgetIsReturned() {
    QCOMPARE(MemoryBudget::checkedProduct({512, 512, 140, 2}, "a.dcm", "volume"),
             std::uint64_t{512} * 512 * 140 * 2);
  }
  void overflowIsRefusedNamingTheFile() {
    try {
      (void)MemoryBudget::checkedProduct({1ULL << 40, 1ULL << 40}, "huge.nii", "voxels");
      QFAIL("no error");
    } catch (const LoadError& error) {
      QCOMPARE(error.diagnostic().code, DiagnosticCode::SizeOverBudget);
      QVERIFY(std::string(error.what()).find("huge.nii") != std::string::npos);
    }
  }
  void overBudgetIsRefused() {
    const auto saved = MemoryBudget::limitBytes();
    MemoryBudget::setLimitBytes(1000);
    QVERIFY_THROWS_EXCEPTION(LoadError, MemoryBudget::require(1001, "f", "x"));
    MemoryBudget::require(1000, "f", "x");
    MemoryBudget::setLimitBytes(saved);
  }
  // "pixel data needs 429483622500000 bytes" said nothing to a person: sizes read in units.
  void refusalSaysTheSizesInUnits() {
    const auto saved = MemoryBudget::limitBytes();
    MemoryBudget::setLimitBytes(16ULL << 30U);
    try {
      MemoryBudget::require(429483622500000ULL, "huge.dcm", "pixel data");
      QFAIL("no error");
    } catch (const LoadError& error) {
      QCOMPARE(
          std::string(error.what()),
          std::string("error: huge.dcm: pixel data needs 390.6 TiB, over the limit of 16 GiB"));
    }
    MemoryBudget::setLimitBytes(saved);
  }
  void truncatedBodyIsRefused() {
    QVERIFY_THROWS_EXCEPTION(LoadError, MemoryBudget::requireBytesPresent(10, 9, "f", "pixels"));
    MemoryBudget::requireBytesPresent(10, 10, "f", "pixels");
  }
};

QTEST_GUILESS_MAIN(MemoryBudgetTest)
#include "MemoryBudgetTest.moc"
