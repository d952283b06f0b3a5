#pragma once
// How a stereo pair is shown on a desktop screen (StereoCompositor).
namespace diaphane::render {

enum class StereoMode {
  Off,         // one mono frame
  SideBySide,  // the left eye in the left half, the right eye in the right half
  Anaglyph,    // red from the left eye, green and blue from the right (red-cyan glasses)
};

}  // namespace diaphane::render
