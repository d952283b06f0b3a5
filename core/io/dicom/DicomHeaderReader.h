#pragma once
// Parses the header of one DICOM file (pixel data stays on disk) into per-frame headers, and
// checks everything the decoder will rely on: transfer syntax, pixel format and declared sizes.
#include <string>
#include <vector>

#include "io/dicom/DicomFrameHeader.h"
#include "model/Diagnostics.h"

class DcmItem;
class DcmFileFormat;

namespace diaphane {

enum class DicomFileKind { Image, NotImage, Dicomdir };

struct DicomHeaderResult {
  DicomFileKind kind = DicomFileKind::Image;
  std::string sopClassUid;  // for the skip warning of non-image objects
  std::vector<DicomFrameHeader> frames;
};

class DicomHeaderReader {
 public:
  // Throws LoadError naming the file when it is not DICOM, is damaged, or cannot be decoded.
  static DicomHeaderResult read(const std::string& path, Diagnostics& diagnostics);
  // Loads a file with DCMTK, mapping its failures to LoadError. Large values stay on disk.
  static void load(DcmFileFormat& fileFormat, const std::string& path);

 private:
  static std::shared_ptr<DicomFileHeader> fileHeader(DcmFileFormat& fileFormat,
                                                     const std::string& path,
                                                     Diagnostics& diagnostics);
  static void checkPixelFormat(DcmItem& dataset, DicomFileHeader& header);
  static void checkPixelSizes(DcmItem& dataset, const DicomFileHeader& header, bool encapsulated);
  static std::vector<DicomFrameHeader> frameHeaders(
      DcmItem& dataset, const std::shared_ptr<const DicomFileHeader>& file);
};

}  // namespace diaphane
