#pragma once
// Bounded file access for the volume readers: every read is checked against the file size and
// the memory budget before anything is allocated.
#include <cstdint>
#include <string>
#include <vector>

namespace diaphane {

class FileBytes {
 public:
  // Size of the file; throws LoadError(FileNotFound / FileUnreadable) naming `path`.
  static std::uint64_t size(const std::string& path);
  // Reads `count` bytes from `offset`; throws LoadError(Truncated) when the file is shorter and
  // LoadError(SizeOverBudget) when `count` exceeds the memory budget. `what` names the part.
  static std::vector<unsigned char> read(const std::string& path, std::uint64_t offset,
                                         std::uint64_t count, const std::string& what);
  // Reads at most `maxBytes` from the start of the file (fewer when the file is shorter).
  static std::vector<unsigned char> readPrefix(const std::string& path, std::uint64_t maxBytes);
  // Reads the whole file, refusing files over the memory budget.
  static std::vector<unsigned char> readAll(const std::string& path, const std::string& what);
  // Lower-case file name extension test ("x.NII.GZ" ends with ".nii.gz").
  static bool hasSuffix(const std::string& path, const std::string& lowerSuffix);
  // Folder part of a path with a trailing '/', or "" for a bare file name.
  static std::string directoryOf(const std::string& path);
};

}  // namespace diaphane
