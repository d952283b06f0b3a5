#pragma once
// How the mesh prechecks (MeshFilePrecheck, PlyFilePrecheck, VtkLegacyPrecheck) refuse a file:
// a LoadError naming it, Malformed with the reason, or Truncated when its header declares more
// data than the file holds (refused before VTK would allocate it).
#include <cstdint>
#include <string>

namespace diaphane {

class MeshPrecheckFailure {
 public:
  [[noreturn]] static void malformed(const std::string& path, const std::string& reason);
  [[noreturn]] static void truncated(const std::string& path, const std::string& what,
                                     std::uint64_t expected, std::uint64_t actual);
};

}  // namespace diaphane
