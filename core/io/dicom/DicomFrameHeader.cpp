#include "io/dicom/DicomFrameHeader.h"

namespace diaphane {

std::uint64_t DicomFileHeader::frameBytes() const {
  return static_cast<std::uint64_t>(rows) * static_cast<std::uint64_t>(columns) *
         static_cast<std::uint64_t>(bitsAllocated / 8);
}

}  // namespace diaphane
