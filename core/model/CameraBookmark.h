#pragma once
// A named camera the user saved, to come back to a view of the case (and to show it to others:
// bookmarks are saved in the case file).
#include <string>

#include "model/Camera.h"

namespace diaphane {

struct CameraBookmark {
  std::string name;
  Camera camera;
  bool operator==(const CameraBookmark&) const = default;
};

}  // namespace diaphane
