#pragma once
// Sizes in bytes as a person reads them, for messages: "512 bytes", "1.5 KiB", "390.6 TiB".
#include <cstdint>
#include <string>

namespace diaphane {

class ByteSize {
 public:
  // Binary units up to EiB, one decimal where it matters ("16 GiB", not "16.0 GiB").
  static std::string text(std::uint64_t bytes);
};

}  // namespace diaphane
