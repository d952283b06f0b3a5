#include "DemoCase.h"

#include "TestData.h"
#include "io/CaseLoader.h"

namespace diaphane::test {

Case openDemoCase() {
  Diagnostics diagnostics;
  Case demo = CaseLoader::open({repoPath("data/demo/demo.diaphane.json")}, diagnostics);
  demo.syncAppearances();
  return demo;
}

}  // namespace diaphane::test
