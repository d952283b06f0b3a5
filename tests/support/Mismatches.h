#pragma once
// Counts the failures of a check run in a loop (every pixel, every random case) and keeps the
// first message, so that a broken image reports once instead of once per pixel.
#include <string>

namespace diaphane::test {

class Mismatches {
 public:
  template <typename Describe>
  void require(bool ok, Describe describe) {
    if (ok) return;
    if (count_++ == 0) first_ = describe();
  }
  [[nodiscard]] bool none() const { return count_ == 0; }
  [[nodiscard]] int count() const { return count_; }
  [[nodiscard]] std::string summary() const {
    return std::to_string(count_) + " mismatches; first: " + first_;
  }

 private:
  int count_ = 0;
  std::string first_;
};

}  // namespace diaphane::test
