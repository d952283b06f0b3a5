#pragma once
// The three standard reformatted slice orientations, named for the patient plane they show, and
// the four edges of a slice on screen (where the orientation letters go).
namespace diaphane {

enum class SliceOrientation { Axial, Coronal, Sagittal };

enum class ScreenEdge { Left, Right, Top, Bottom };

// "Axial", "Coronal" or "Sagittal": for object names and logs, not for the user.
[[nodiscard]] inline const char* sliceOrientationName(SliceOrientation orientation) {
  switch (orientation) {
    case SliceOrientation::Axial: return "Axial";
    case SliceOrientation::Coronal: return "Coronal";
    case SliceOrientation::Sagittal: return "Sagittal";
  }
  return "Axial";
}

}  // namespace diaphane
