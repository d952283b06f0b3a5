#include "io/volume/FileBytes.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "model/LoadError.h"
#include "util/ByteSize.h"
#include "util/MemoryBudget.h"

namespace diaphane {

std::uint64_t FileBytes::size(const std::string& path) {
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (error || !std::filesystem::exists(status)) {
    throw LoadError(Diagnostic::of<DiagnosticCode::FileNotFound>(path));
  }
  if (!std::filesystem::is_regular_file(status)) {
    throw LoadError(
        Diagnostic::of<DiagnosticCode::FileUnreadable>(path, {"reason", "not a regular file"}));
  }
  const auto bytes = std::filesystem::file_size(path, error);
  if (error)
    throw LoadError(
        Diagnostic::of<DiagnosticCode::FileUnreadable>(path, {"reason", error.message()}));
  return bytes;
}

std::vector<unsigned char> FileBytes::read(const std::string& path, std::uint64_t offset,
                                           std::uint64_t count, const std::string& what) {
  const std::uint64_t total = size(path);
  MemoryBudget::require(count, path, what);
  const std::uint64_t available = offset <= total ? total - offset : 0;
  MemoryBudget::requireBytesPresent(count, available, path, what);
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw LoadError(
        Diagnostic::of<DiagnosticCode::FileUnreadable>(path, {"reason", "cannot open"}));
  std::vector<unsigned char> bytes(static_cast<std::size_t>(count));
  in.seekg(static_cast<std::streamoff>(offset));
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): byte buffer for istream
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(count));
  if (static_cast<std::uint64_t>(in.gcount()) != count) {
    throw LoadError(Diagnostic::of<DiagnosticCode::Truncated>(
        path, {"what", what}, {"expected", ByteSize::text(count)},
        {"actual", ByteSize::text(static_cast<std::uint64_t>(in.gcount()))}));
  }
  return bytes;
}

std::vector<unsigned char> FileBytes::readPrefix(const std::string& path, std::uint64_t maxBytes) {
  const std::uint64_t total = size(path);
  return read(path, 0, std::min(total, maxBytes), "header");
}

std::vector<unsigned char> FileBytes::readAll(const std::string& path, const std::string& what) {
  return read(path, 0, size(path), what);
}

bool FileBytes::hasSuffix(const std::string& path, const std::string& lowerSuffix) {
  if (path.size() < lowerSuffix.size()) return false;
  return std::equal(lowerSuffix.begin(), lowerSuffix.end(),
                    path.end() - static_cast<std::ptrdiff_t>(lowerSuffix.size()),
                    [](char a, char b) {
                      return a == static_cast<char>(std::tolower(static_cast<unsigned char>(b)));
                    });
}

std::string FileBytes::directoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

}  // namespace diaphane
