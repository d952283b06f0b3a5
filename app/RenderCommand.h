#pragma once
#include <string>
#include <vector>

namespace diaphane::app {

// `diaphane render CASE_OR_DATA --out image.png [--size WxH] [--mode MODE] [--step MM]
// [--camera NAME|FILE.json] [--stats stats.json]`: renders headless with the GL renderer, using
// the visual state stored in the case file. Returns 0, 1 (input or GL error, printed) or 2 (usage).
int runRender(const std::vector<std::string>& arguments);

}  // namespace diaphane::app
