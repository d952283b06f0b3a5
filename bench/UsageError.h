#pragma once
// A mistake on a benchmark's command line: reported with the program's name, exit status 2.
#include <stdexcept>

namespace diaphane::bench {

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace diaphane::bench
