#pragma once
// The kinds of continuous edit (a slider drag, a handle drag, a run of wheel steps). Commands of
// the same kind and serial merge into one history entry (VisualStateCommand::mergeWith), so every
// panel takes its ids from this one list to keep them apart. kNone never merges.
namespace diaphane::ui::EditId {

enum : int {
  kNone = -1,
  kWindowLevel = 1,
  kWindowWidth,
  kSliceWindowDrag,
  kTransferPointDrag,
  kTransferPointColor,
  kHue,
  kSaturation,
  kBrightness,
  kContrast,
  kRoiField,
  kRoiHandleDrag,
  kSegmentOpacity,
  kCameraOrbit,
  kCameraPan,
  kCameraZoom,
  kGreyscaleOpacity,
  kRoiHeadsetGrab,
};

// A new serial for the next continuous edit, from one counter for the whole process: panels are
// rebuilt when the language changes, and a serial reused by a new panel would merge its first
// drag into an old entry of the same kind.
inline int nextEditSerial() {
  static int serial = 0;
  return ++serial;
}

}  // namespace diaphane::ui::EditId
