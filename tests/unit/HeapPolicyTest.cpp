// The heap policy keeps freed memory for the next frame: a second round of the software GL
// driver's 64 KiB blocks reuses the pages of the first instead of faulting them in again.
#include <sys/resource.h>

#include <QtTest>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "util/HeapPolicy.h"

using namespace diaphane;

namespace {

// More than the 64 MiB glibc's adaptive trim threshold can reach, so that the default policy
// returns the freed blocks whatever the process allocated before.
constexpr std::size_t kBlockBytes = 64 * 1024;
constexpr std::size_t kBlocks = 1280;  // 80 MiB
constexpr long kPagesPerRound = static_cast<long>(kBlocks * kBlockBytes / 4096);

long minorFaults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

// Allocates and touches every block, then frees them newest first (as llvmpipe frees a
// frame's bins); the page faults the round took.
long faultsOfOneRound() {
  std::vector<void*> blocks(kBlocks, nullptr);
  const long before = minorFaults();
  for (void*& block : blocks) {
    block = std::malloc(kBlockBytes);
    if (block != nullptr) std::memset(block, 1, kBlockBytes);
  }
  const long faults = minorFaults() - before;
  for (auto block = blocks.rbegin(); block != blocks.rend(); ++block) std::free(*block);
  return faults;
}

}  // namespace

class HeapPolicyTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() {
#if defined(__SANITIZE_ADDRESS__)
    QSKIP("AddressSanitizer's allocator does not take glibc's settings");
#endif
  }

  // First, while the process still has glibc's default: each round faults its pages in again.
  void theSystemHeapReturnsFreedBlocks() {
    qputenv("DIAPHANE_SYSTEM_HEAP", "1");
    QVERIFY(!HeapPolicy::applyToProcess());
    qunsetenv("DIAPHANE_SYSTEM_HEAP");
    (void)faultsOfOneRound();
    const long faults = faultsOfOneRound();
    QVERIFY2(faults > kPagesPerRound / 2, qPrintable(QString::number(faults)));
  }

  void theKeptHeapReusesFreedBlocks() {
    QVERIFY(HeapPolicy::applyToProcess());
    (void)faultsOfOneRound();
    const long faults = faultsOfOneRound();
    QVERIFY2(faults < kPagesPerRound / 20, qPrintable(QString::number(faults)));
  }
};

QTEST_GUILESS_MAIN(HeapPolicyTest)
#include "HeapPolicyTest.moc"
