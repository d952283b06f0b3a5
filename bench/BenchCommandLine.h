#pragma once
// What the benchmark programs share around their work: parsing counts and sizes (throwing
// UsageError), naming the CPU, and a main() that reports errors the same way in each.
#include <functional>
#include <glm/glm.hpp>
#include <string>

#include "UsageError.h"

namespace diaphane::bench {

[[nodiscard]] int parseCount(const std::string& text, int lowest, int highest = 1000);
[[nodiscard]] glm::ivec2 parseSize(const std::string& text);
using OptionValue = std::function<std::string()>;
// Calls handle(argument, value) for each command-line argument after the program's name; value()
// takes the next argument as the option's value, or throws UsageError when there is none.
void forEachArgument(int argc, char** argv,
                     const std::function<void(const std::string&, const OptionValue&)>& handle);
// The CPU's model name, its hardware threads and the heap policy (util/HeapPolicy).
[[nodiscard]] std::string cpuDescription();
// Applies the heap policy, then runs `body`: a UsageError exits 2, a load error or any other
// exception exits 1, each printed after the program's name.
int guardedMain(const char* program, const std::function<int()>& body);

}  // namespace diaphane::bench
