#include "io/dicom/DicomTransferSyntax.h"

#include <array>
#include <string_view>

namespace diaphane {
namespace {

struct SyntaxRow {
  std::string_view uid;
  std::string_view name;
  DicomDecoderKind kind;
};

// The syntaxes we decode. OpenJPEG 2.5.0 decodes HTJ2K (Part 15) codestreams too.
constexpr std::array kSyntaxes{
    SyntaxRow{"1.2.840.10008.1.2", "Implicit VR Little Endian", DicomDecoderKind::Native},
    SyntaxRow{"1.2.840.10008.1.2.1", "Explicit VR Little Endian", DicomDecoderKind::Native},
    SyntaxRow{"1.2.840.10008.1.2.1.99", "Deflated Explicit VR Little Endian",
              DicomDecoderKind::Native},
    SyntaxRow{"1.2.840.10008.1.2.2", "Explicit VR Big Endian", DicomDecoderKind::Native},
    SyntaxRow{"1.2.840.10008.1.2.4.50", "JPEG Baseline", DicomDecoderKind::DcmtkCodec},
    SyntaxRow{"1.2.840.10008.1.2.4.51", "JPEG Extended", DicomDecoderKind::DcmtkCodec},
    SyntaxRow{"1.2.840.10008.1.2.4.57", "JPEG Lossless", DicomDecoderKind::DcmtkCodec},
    SyntaxRow{"1.2.840.10008.1.2.4.70", "JPEG Lossless SV1", DicomDecoderKind::DcmtkCodec},
    SyntaxRow{"1.2.840.10008.1.2.4.80", "JPEG-LS Lossless", DicomDecoderKind::DcmtkCodec},
    SyntaxRow{"1.2.840.10008.1.2.4.81", "JPEG-LS Near-Lossless", DicomDecoderKind::DcmtkCodec},
    SyntaxRow{"1.2.840.10008.1.2.5", "RLE Lossless", DicomDecoderKind::DcmtkCodec},
    SyntaxRow{"1.2.840.10008.1.2.4.90", "JPEG 2000 Lossless", DicomDecoderKind::OpenJpeg},
    SyntaxRow{"1.2.840.10008.1.2.4.91", "JPEG 2000", DicomDecoderKind::OpenJpeg},
    SyntaxRow{"1.2.840.10008.1.2.4.201", "HTJ2K Lossless", DicomDecoderKind::OpenJpeg},
    SyntaxRow{"1.2.840.10008.1.2.4.202", "HTJ2K Lossless RPCL", DicomDecoderKind::OpenJpeg},
    SyntaxRow{"1.2.840.10008.1.2.4.203", "HTJ2K", DicomDecoderKind::OpenJpeg},
    // Known but refused: named so that the diagnostic says what the file is.
    SyntaxRow{"1.2.840.10008.1.2.4.92", "JPEG 2000 Part 2 Lossless", DicomDecoderKind::Unsupported},
    SyntaxRow{"1.2.840.10008.1.2.4.93", "JPEG 2000 Part 2", DicomDecoderKind::Unsupported},
    SyntaxRow{"1.2.840.10008.1.2.4.94", "JPIP Referenced", DicomDecoderKind::Unsupported},
    SyntaxRow{"1.2.840.10008.1.2.4.95", "JPIP Referenced Deflate", DicomDecoderKind::Unsupported},
    SyntaxRow{"1.2.840.10008.1.2.4.100", "MPEG2 Main Profile", DicomDecoderKind::Unsupported},
    SyntaxRow{"1.2.840.10008.1.2.4.101", "MPEG2 High Profile", DicomDecoderKind::Unsupported},
    SyntaxRow{"1.2.840.10008.1.2.4.102", "MPEG-4 AVC/H.264", DicomDecoderKind::Unsupported},
    SyntaxRow{"1.2.840.10008.1.2.4.103", "MPEG-4 AVC/H.264 BD", DicomDecoderKind::Unsupported},
    SyntaxRow{"1.2.840.10008.1.2.4.110", "JPEG XL Lossless", DicomDecoderKind::Unsupported},
    SyntaxRow{"1.2.840.10008.1.2.4.112", "JPEG XL", DicomDecoderKind::Unsupported},
    SyntaxRow{"1.2.840.10008.1.2.4.89", "JPEG Extended (Process 3 & 5, retired)",
              DicomDecoderKind::Unsupported},
    SyntaxRow{"1.2.840.113619.5.2", "GE Private Implicit VR Big Endian",
              DicomDecoderKind::Unsupported},
};

const SyntaxRow* find(const std::string& uid) {
  for (const auto& row : kSyntaxes) {
    if (row.uid == uid) return &row;
  }
  return nullptr;
}

}  // namespace

DicomDecoderKind DicomTransferSyntax::decoderFor(const std::string& uid) {
  const SyntaxRow* row = find(uid);
  return row != nullptr ? row->kind : DicomDecoderKind::Unsupported;
}

std::string DicomTransferSyntax::nameOf(const std::string& uid) {
  const SyntaxRow* row = find(uid);
  return row != nullptr ? std::string(row->name) : std::string("unknown");
}

}  // namespace diaphane
