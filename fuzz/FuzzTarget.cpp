#include "FuzzTarget.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "model/LoadError.h"
#include "util/MemoryBudget.h"

namespace diaphane {
namespace {

namespace fs = std::filesystem;

// One folder per process (libFuzzer's -fork and -jobs run several), removed at a normal exit.
class PrivateFolder {
 public:
  PrivateFolder() {
    std::string pattern = (fs::temp_directory_path() / "diaphane-fuzz-XXXXXX").string();
    std::vector<char> buffer(pattern.begin(), pattern.end());
    buffer.push_back('\0');
    if (mkdtemp(buffer.data()) == nullptr)
      throw std::runtime_error("fuzz: cannot create a temporary folder");
    path_ = buffer.data();
  }
  ~PrivateFolder() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  PrivateFolder(const PrivateFolder&) = delete;
  PrivateFolder& operator=(const PrivateFolder&) = delete;
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

const fs::path& privateFolder() {
  static const PrivateFolder folder;
  return folder.path();
}

}  // namespace

std::string FuzzTarget::writeInput(const std::uint8_t* data, std::size_t size,
                                   const std::string& extension) {
  const std::string path = siblingPath("input" + extension);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-reinterpret-cast): bytes to an ostream
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) throw std::runtime_error("fuzz: cannot write " + path);
  return path;
}

std::string FuzzTarget::siblingPath(const std::string& name) {
  return (privateFolder() / name).string();
}

LoadOptions FuzzTarget::loadOptions() {
  LoadOptions options;
  options.threads = 1;
  return options;
}

void FuzzTarget::acceptLoadError(const std::function<void()>& read) {
  try {
    read();
  } catch (const LoadError&) {
    // the documented outcome for a file that cannot be turned into data
  }
}

}  // namespace diaphane

// libFuzzer calls this once before the first input.
extern "C" int LLVMFuzzerInitialize(int* /*argc*/, char*** /*argv*/) {
  diaphane::MemoryBudget::setLimitBytes(diaphane::FuzzTarget::kMemoryBudgetBytes);
  return 0;
}
