#pragma once
// Which decoder handles a transfer syntax UID.
#include <string>

namespace diaphane {

enum class DicomDecoderKind {
  Native,       // uncompressed (and deflate): DCMTK parses, values read directly
  DcmtkCodec,   // JPEG, JPEG-LS, RLE: DCMTK's registered decoders
  OpenJpeg,     // JPEG 2000 and HTJ2K: fragments decoded by OpenJPEG
  Unsupported,  // everything else (MPEG, HEVC, JPIP, JPEG XL ...)
};

class DicomTransferSyntax {
 public:
  static DicomDecoderKind decoderFor(const std::string& uid);
  // A readable name for diagnostics, or "unknown".
  static std::string nameOf(const std::string& uid);
};

}  // namespace diaphane
