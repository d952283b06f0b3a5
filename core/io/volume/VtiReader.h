#pragma once
// VTK XML image data (.vti) through vtkXMLImageDataReader for the data; the geometry is composed
// here from the image's Origin, Spacing, Direction (VTK >= 9 writes a "Direction" attribute,
// read by VTK 9.1) and extent.
//
// VTK image coordinates carry no anatomical frame; Diaphane takes them as patient LPS
// millimetres (what ITK, Slicer's LPS export and VTK's own DICOM readers produce), so no axis is
// flipped. Point (i, j, k) of the extent lies at Origin + Direction * (Spacing * (i, j, k)); voxel
// (0,0,0) of the Volume is the first point of the whole extent. The active point scalars (or the
// first point data array) are read; multi-component arrays keep component 0 with an
// UnsupportedPixelData warning. Values are rounded and clamped to int16; valueUnit is "".
#include <string>

#include "io/LoadOptions.h"
#include "model/Diagnostics.h"
#include "model/Volume.h"

namespace diaphane {

class VtiReader {
 public:
  static Volume read(const std::string& path, Diagnostics& diagnostics,
                     const LoadOptions& options = {});
};

}  // namespace diaphane
