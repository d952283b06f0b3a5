#include "io/dicom/DicomPixelDecoder.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcpixel.h>
#include <dcmtk/dcmdata/dcpixseq.h>
#include <dcmtk/dcmdata/dcpxitem.h>
#include <dcmtk/dcmdata/dcxfer.h>

#include <cstring>
#include <span>

#include "io/dicom/DicomHeaderReader.h"
#include "io/dicom/DicomTransferSyntax.h"
#include "io/dicom/DicomValueMapper.h"
#include "io/dicom/Jpeg2000Decoder.h"
#include "model/LoadError.h"
#include "util/MemoryBudget.h"

namespace diaphane {
namespace {

using Fragment = std::span<const std::uint8_t>;

[[noreturn]] void decodeFailed(const std::string& file, const std::string& reason) {
  throw LoadError(Diagnostic::of<DiagnosticCode::DecodeFailed>(file, {"reason", reason}));
}

std::size_t pixelsPerFrame(const DicomFileHeader& file) {
  return static_cast<std::size_t>(file.rows) * static_cast<std::size_t>(file.columns);
}

DcmElement& pixelElement(DcmDataset& dataset, const std::string& file) {
  DcmElement* element = nullptr;
  if (dataset.findAndGetElement(DCM_PixelData, element).bad() || element == nullptr) {
    decodeFailed(file, "no pixel data");
  }
  return *element;
}

template <typename Raw>
std::uint64_t mapFrames(const Raw* data, const DicomFileHeader& file,
                        const std::vector<DicomFrameTarget>& targets) {
  std::uint64_t clamped = 0;
  const std::size_t pixels = pixelsPerFrame(file);
  for (const DicomFrameTarget& target : targets) {
    DicomValueMapper mapper(file, *target.frame);
    mapper.mapRaw(data + static_cast<std::size_t>(target.frame->frame) * pixels, pixels,
                  target.destination);
    clamped += mapper.clampedCount();
  }
  return clamped;
}

bool startsFrame(Fragment fragment) {
  static constexpr std::uint8_t kCodestream[] = {0xFF, 0x4F, 0xFF, 0x51};
  static constexpr std::uint8_t kJp2[] = {0x00, 0x00, 0x00, 0x0C, 0x6A, 0x50, 0x20, 0x20};
  const auto startsWith = [&](const std::uint8_t* prefix, std::size_t size) {
    return fragment.size() >= size && std::memcmp(fragment.data(), prefix, size) == 0;
  };
  return startsWith(kCodestream, sizeof kCodestream) || startsWith(kJp2, sizeof kJp2);
}

std::vector<Fragment> fragmentsOf(DcmDataset& dataset, const std::string& file) {
  auto* pixelData = dynamic_cast<DcmPixelData*>(&pixelElement(dataset, file));
  DcmPixelSequence* sequence = nullptr;
  if (pixelData == nullptr ||
      pixelData->getEncapsulatedRepresentation(dataset.getOriginalXfer(), nullptr, sequence)
          .bad() ||
      sequence == nullptr) {
    decodeFailed(file, "pixel data is not encapsulated");
  }
  std::vector<Fragment> fragments;
  // Item 0 is the Basic Offset Table; frames are found from the codestream markers instead,
  // because the table is optional and often empty.
  for (unsigned long index = 1; index < sequence->card(); ++index) {
    DcmPixelItem* item = nullptr;
    Uint8* bytes = nullptr;
    if (sequence->getItem(item, index).bad() || item->getUint8Array(bytes).bad()) {
      decodeFailed(file, "unreadable pixel data fragment");
    }
    if (bytes != nullptr && item->getLength() > 0) fragments.emplace_back(bytes, item->getLength());
  }
  return fragments;
}

// One codestream per frame, possibly split over several fragments.
std::vector<std::vector<std::uint8_t>> codestreamsOf(const std::vector<Fragment>& fragments,
                                                     const DicomFileHeader& file) {
  std::vector<std::vector<std::uint8_t>> frames;
  for (const Fragment& fragment : fragments) {
    if (frames.empty() || (file.numberOfFrames > 1 && startsFrame(fragment))) frames.emplace_back();
    frames.back().insert(frames.back().end(), fragment.begin(), fragment.end());
  }
  if (frames.size() != static_cast<std::size_t>(file.numberOfFrames)) {
    decodeFailed(file.path, "found " + std::to_string(frames.size()) + " JPEG 2000 frames, " +
                                std::to_string(file.numberOfFrames) + " declared");
  }
  return frames;
}

// 32-bit samples arrive in an OW element, which DCMTK swaps as 16-bit words; rebuild them in
// the file's byte order.
std::vector<std::uint32_t> words32(DcmDataset& dataset, DcmElement& element,
                                   const DicomFileHeader& file) {
  Uint16* words = nullptr;
  if (element.getUint16Array(words).bad() || words == nullptr) {
    decodeFailed(file.path, "32 bit data");
  }
  const bool bigEndian = DcmXfer(dataset.getOriginalXfer()).getByteOrder() == EBO_BigEndian;
  const std::size_t count = pixelsPerFrame(file) * static_cast<std::size_t>(file.numberOfFrames);
  std::vector<std::uint32_t> values(count);
  for (std::size_t index = 0; index < count; ++index) {
    const std::uint32_t first = words[2 * index];
    const std::uint32_t second = words[2 * index + 1];
    values[index] = bigEndian ? (first << 16U) | second : (second << 16U) | first;
  }
  return values;
}

}  // namespace

std::uint64_t DicomPixelDecoder::decode(const DicomFileHeader& file,
                                        const std::vector<DicomFrameTarget>& targets) {
  DcmFileFormat fileFormat;
  DicomHeaderReader::load(fileFormat, file.path);
  DcmDataset& dataset = *fileFormat.getDataset();
  switch (DicomTransferSyntax::decoderFor(file.transferSyntaxUid)) {
    case DicomDecoderKind::Native: return decodeUncompressed(dataset, file, targets);
    case DicomDecoderKind::DcmtkCodec: {
      const OFCondition condition = dataset.chooseRepresentation(EXS_LittleEndianExplicit, nullptr);
      if (condition.bad() || !dataset.canWriteXfer(EXS_LittleEndianExplicit)) {
        decodeFailed(file.path, condition.bad() ? condition.text() : "codec failed");
      }
      return decodeUncompressed(dataset, file, targets);
    }
    case DicomDecoderKind::OpenJpeg: return decodeJpeg2000(dataset, file, targets);
    case DicomDecoderKind::Unsupported: break;
  }
  throw LoadError(Diagnostic::of<DiagnosticCode::UnsupportedTransferSyntax>(
      file.path, {"uid", file.transferSyntaxUid},
      {"name", DicomTransferSyntax::nameOf(file.transferSyntaxUid)}));
}

std::uint64_t DicomPixelDecoder::decodeUncompressed(DcmDataset& dataset,
                                                    const DicomFileHeader& file,
                                                    const std::vector<DicomFrameTarget>& targets) {
  DcmElement& element = pixelElement(dataset, file.path);
  const std::uint64_t needed = file.frameBytes() * static_cast<std::uint64_t>(file.numberOfFrames);
  MemoryBudget::requireBytesPresent(needed, element.getLength(), file.path, "pixel data");
  // DCMTK swaps big-endian data to host order when the value is first accessed.
  if (file.bitsAllocated == 8) {
    Uint8* data = nullptr;
    if (element.getUint8Array(data).bad() || data == nullptr) decodeFailed(file.path, "8 bit data");
    return mapFrames(data, file, targets);
  }
  if (file.bitsAllocated == 16) {
    Uint16* data = nullptr;
    if (element.getUint16Array(data).bad() || data == nullptr) {
      decodeFailed(file.path, "16 bit data");
    }
    return mapFrames(data, file, targets);
  }
  return mapFrames(words32(dataset, element, file).data(), file, targets);
}

std::uint64_t DicomPixelDecoder::decodeJpeg2000(DcmDataset& dataset, const DicomFileHeader& file,
                                                const std::vector<DicomFrameTarget>& targets) {
  const auto codestreams = codestreamsOf(fragmentsOf(dataset, file.path), file);
  std::uint64_t clamped = 0;
  for (const DicomFrameTarget& target : targets) {
    Jpeg2000Image image =
        Jpeg2000Decoder::decode(codestreams[static_cast<std::size_t>(target.frame->frame)],
                                file.columns, file.rows, file.path);
    // Some encoders store signed DICOM data as unsigned codestream samples: restore the sign.
    if (file.pixelRepresentation == 1 && !image.isSigned && image.precision > 0 &&
        image.precision < 32) {
      const std::int32_t half = std::int32_t{1} << (image.precision - 1);
      for (std::int32_t& value : image.samples) {
        if (value >= half) value -= 2 * half;
      }
    }
    DicomValueMapper mapper(file, *target.frame);
    mapper.mapStored(image.samples.data(), image.samples.size(), target.destination);
    clamped += mapper.clampedCount();
  }
  return clamped;
}

}  // namespace diaphane
