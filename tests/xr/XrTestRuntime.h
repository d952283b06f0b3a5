#pragma once
// Selects the test double of an OpenXR runtime for this process (XR_RUNTIME_JSON) and reaches
// its control block, or selects a runtime manifest that does not exist (no runtime installed).
#include <QTemporaryDir>

#include "TestXrRuntimeControl.h"

namespace diaphane::test {

// The test double's control block, shared with the copy the loader loads; null with `error`.
TestXrRuntimeControl* selectTestXrRuntime(QString& error);
// XR_RUNTIME_JSON names a file in `folder` that does not exist: the loader finds no runtime,
// whatever is installed on the machine.
void selectNoXrRuntime(const QTemporaryDir& folder);

}  // namespace diaphane::test
