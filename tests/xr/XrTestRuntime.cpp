#include "XrTestRuntime.h"

#include <dlfcn.h>

namespace diaphane::test {

TestXrRuntimeControl* selectTestXrRuntime(QString& error) {
  qputenv("XR_RUNTIME_JSON", DIAPHANE_TEST_XR_RUNTIME_JSON);
  // The loader opens the library by the manifest's absolute path: opening the same path gives
  // the same copy, and so the same control block.
  void* library = dlopen(DIAPHANE_TEST_XR_RUNTIME_LIBRARY, RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    error = QString::fromLocal8Bit(dlerror());
    return nullptr;
  }
  using Control = TestXrRuntimeControl* (*)();
  auto control = reinterpret_cast<Control>(dlsym(library, "diaphaneTestXrRuntimeControl"));
  if (control == nullptr) {
    error = QStringLiteral("the test runtime has no control block");
    return nullptr;
  }
  return control();
}

void selectNoXrRuntime(const QTemporaryDir& folder) {
  qputenv("XR_RUNTIME_JSON",
          folder.filePath(QStringLiteral("no-runtime-installed.json")).toLocal8Bit());
}

}  // namespace diaphane::test
