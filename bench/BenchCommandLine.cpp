#include "BenchCommandLine.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <thread>

#include "model/Diagnostic.h"
#include "model/LoadError.h"
#include "util/HeapPolicy.h"
#include "util/ImageSize.h"

namespace diaphane::bench {
namespace {

bool heapPolicyApplied = false;

}  // namespace

int parseCount(const std::string& text, int lowest, int highest) {
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (end == text.c_str() || *end != '\0' || value < lowest || value > highest) {
    throw UsageError("a count is a whole number from " + std::to_string(lowest) + " to " +
                     std::to_string(highest));
  }
  return static_cast<int>(value);
}

glm::ivec2 parseSize(const std::string& text) {
  const auto size = parseImageSize(text, 8192);
  if (!size) throw UsageError("a size is WxH, e.g. 640x360, not " + text);
  return *size;
}

void forEachArgument(int argc, char** argv,
                     const std::function<void(const std::string&, const OptionValue&)>& handle) {
  for (int i = 1; i < argc; ++i) {
    const std::string argument = argv[i];
    handle(argument, [&]() -> std::string {
      if (i + 1 >= argc) throw UsageError(argument + " needs a value");
      return argv[++i];
    });
  }
}

std::string cpuDescription() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string model = "unknown CPU";
  for (std::string line; std::getline(cpuinfo, line);) {
    const std::size_t colon = line.find(':');
    if (line.rfind("model name", 0) == 0 && colon != std::string::npos) {
      model = line.substr(line.find_first_not_of(" \t", colon + 1));
      break;
    }
  }
  return model + ", " + std::to_string(std::thread::hardware_concurrency()) +
         " hardware threads, heap: " +
         (heapPolicyApplied ? "freed memory kept for reuse" : "the C library's default");
}

int guardedMain(const char* program, const std::function<int()>& body) {
  heapPolicyApplied = HeapPolicy::applyToProcess();
  try {
    return body();
  } catch (const UsageError& error) {
    std::fprintf(stderr, "%s: %s\n", program, error.what());
    return 2;
  } catch (const LoadError& error) {
    std::fprintf(stderr, "%s: %s\n", program, describe(error.diagnostic()).c_str());
    return 1;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "%s: %s\n", program, error.what());
    return 1;
  }
}

}  // namespace diaphane::bench
