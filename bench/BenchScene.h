#pragma once
// One scene of the benchmark: a case, the camera its frames start from, and how it was made.
#include <memory>
#include <string>

#include "model/Camera.h"
#include "model/Case.h"

namespace diaphane::bench {

struct BenchScene {
  std::string name;         // the `scene` key of results.json
  std::string description;  // one line for the report
  std::shared_ptr<Case> sceneCase;
  Camera camera;
};

}  // namespace diaphane::bench
