#include "util/MemoryBudget.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>

#include "model/LoadError.h"
#include "util/ByteSize.h"

namespace diaphane {
namespace {

std::uint64_t defaultLimit() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGE_SIZE);
  constexpr std::uint64_t cap = 16ULL << 30;
  if (pages <= 0 || pageSize <= 0) return 4ULL << 30;
  const auto physical = static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize);
  return std::min(physical / 2, cap);
}

std::atomic<std::uint64_t>& limit() {
  static std::atomic<std::uint64_t> value{defaultLimit()};
  return value;
}

}  // namespace

std::uint64_t MemoryBudget::limitBytes() { return limit().load(); }

void MemoryBudget::setLimitBytes(std::uint64_t bytes) { limit().store(bytes); }

std::uint64_t MemoryBudget::checkedProduct(std::initializer_list<std::uint64_t> factors,
                                           const std::string& file, const std::string& what) {
  std::uint64_t product = 1;
  for (const std::uint64_t factor : factors) {
    if (factor != 0 && product > UINT64_MAX / factor) {
      throw LoadError(Diagnostic::of<DiagnosticCode::SizeOverBudget>(
          file, {"what", what}, {"size", "more than 16 EiB"},
          {"limit", ByteSize::text(limitBytes())}));
    }
    product *= factor;
  }
  require(product, file, what);
  return product;
}

void MemoryBudget::require(std::uint64_t bytes, const std::string& file, const std::string& what) {
  if (bytes > limitBytes()) {
    throw LoadError(Diagnostic::of<DiagnosticCode::SizeOverBudget>(
        file, {"what", what}, {"size", ByteSize::text(bytes)},
        {"limit", ByteSize::text(limitBytes())}));
  }
}

void MemoryBudget::requireBytesPresent(std::uint64_t needed, std::uint64_t available,
                                       const std::string& file, const std::string& what) {
  if (available < needed) {
    throw LoadError(Diagnostic::of<DiagnosticCode::Truncated>(
        file, {"what", what}, {"expected", ByteSize::text(needed)},
        {"actual", ByteSize::text(available)}));
  }
}

}  // namespace diaphane
