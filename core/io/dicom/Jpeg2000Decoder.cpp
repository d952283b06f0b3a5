#include "io/dicom/Jpeg2000Decoder.h"

#include <openjpeg.h>

#include <algorithm>
#include <cstring>
#include <memory>

#include "model/LoadError.h"
#include "util/MemoryBudget.h"

namespace diaphane {
namespace {

// OpenJPEG reads through callbacks; this one serves a memory buffer.
struct MemoryStream {
  std::span<const std::uint8_t> data;
  std::size_t offset = 0;
};

OPJ_SIZE_T readBytes(void* buffer, OPJ_SIZE_T count, void* user) {
  auto* stream = static_cast<MemoryStream*>(user);
  const std::size_t left = stream->data.size() - stream->offset;
  if (left == 0) return static_cast<OPJ_SIZE_T>(-1);
  const std::size_t taken = std::min<std::size_t>(count, left);
  std::memcpy(buffer, stream->data.data() + stream->offset, taken);
  stream->offset += taken;
  return taken;
}

OPJ_OFF_T skipBytes(OPJ_OFF_T count, void* user) {
  auto* stream = static_cast<MemoryStream*>(user);
  if (count < 0) return -1;
  const std::size_t left = stream->data.size() - stream->offset;
  const std::size_t taken = std::min<std::size_t>(static_cast<std::size_t>(count), left);
  stream->offset += taken;
  return static_cast<OPJ_OFF_T>(taken);
}

OPJ_BOOL seekBytes(OPJ_OFF_T position, void* user) {
  auto* stream = static_cast<MemoryStream*>(user);
  if (position < 0 || static_cast<std::uint64_t>(position) > stream->data.size()) return OPJ_FALSE;
  stream->offset = static_cast<std::size_t>(position);
  return OPJ_TRUE;
}

void keepMessage(const char* message, void* user) {
  if (message != nullptr) *static_cast<std::string*>(user) = message;
}

void ignoreMessage(const char* /*message*/, void* /*user*/) {}

struct CodecDeleter {
  void operator()(opj_codec_t* codec) const { opj_destroy_codec(codec); }
};
struct StreamDeleter {
  void operator()(opj_stream_t* stream) const { opj_stream_destroy(stream); }
};
struct ImageDeleter {
  void operator()(opj_image_t* image) const { opj_image_destroy(image); }
};

// JP2 files start with a signature box; everything else is taken as a raw codestream.
OPJ_CODEC_FORMAT formatOf(std::span<const std::uint8_t> data) {
  static constexpr std::uint8_t kJp2Signature[] = {0x00, 0x00, 0x00, 0x0C, 0x6A, 0x50, 0x20, 0x20};
  if (data.size() >= sizeof kJp2Signature &&
      std::memcmp(data.data(), kJp2Signature, sizeof kJp2Signature) == 0) {
    return OPJ_CODEC_JP2;
  }
  return OPJ_CODEC_J2K;
}

[[noreturn]] void fail(const std::string& file, const std::string& reason) {
  throw LoadError(Diagnostic::of<DiagnosticCode::DecodeFailed>(
      file, {"reason", "JPEG 2000: " + (reason.empty() ? "invalid codestream" : reason)}));
}

void checkHeader(const opj_image_t& image, int width, int height, const std::string& file) {
  if (image.numcomps != 1) {
    throw LoadError(Diagnostic::of<DiagnosticCode::UnsupportedPixelData>(
        file, {"reason", "colour images are not volumes"}));
  }
  const std::uint64_t imageWidth = image.x1 - image.x0;
  const std::uint64_t imageHeight = image.y1 - image.y0;
  // Refuse before decoding: OpenJPEG allocates what the codestream declares.
  (void)MemoryBudget::checkedProduct({imageWidth, imageHeight, 4}, file, "JPEG 2000 image");
  const opj_image_comp_t& component = image.comps[0];
  if (component.w != imageWidth || component.h != imageHeight || component.prec > 32 ||
      imageWidth != static_cast<std::uint64_t>(width) ||
      imageHeight != static_cast<std::uint64_t>(height)) {
    throw LoadError(Diagnostic::of<DiagnosticCode::SizeMismatch>(
        file, {"reason", "JPEG 2000 image is " + std::to_string(imageWidth) + "x" +
                             std::to_string(imageHeight) + ", header says " +
                             std::to_string(width) + "x" + std::to_string(height)}));
  }
}

}  // namespace

Jpeg2000Image Jpeg2000Decoder::decode(std::span<const std::uint8_t> data, int expectedWidth,
                                      int expectedHeight, const std::string& file) {
  if (data.size() < 16) fail(file, "fragment too short");
  MemoryStream source{data, 0};
  std::string error;
  std::unique_ptr<opj_codec_t, CodecDeleter> codec(opj_create_decompress(formatOf(data)));
  opj_set_error_handler(codec.get(), keepMessage, &error);
  opj_set_warning_handler(codec.get(), ignoreMessage, nullptr);
  opj_set_info_handler(codec.get(), ignoreMessage, nullptr);
  opj_dparameters_t parameters;
  opj_set_default_decoder_parameters(&parameters);
  if (opj_setup_decoder(codec.get(), &parameters) == OPJ_FALSE) fail(file, error);

  std::unique_ptr<opj_stream_t, StreamDeleter> stream(opj_stream_create(1U << 16U, OPJ_TRUE));
  opj_stream_set_user_data(stream.get(), &source, nullptr);
  opj_stream_set_user_data_length(stream.get(), data.size());
  opj_stream_set_read_function(stream.get(), readBytes);
  opj_stream_set_skip_function(stream.get(), skipBytes);
  opj_stream_set_seek_function(stream.get(), seekBytes);

  opj_image_t* rawImage = nullptr;
  const OPJ_BOOL headerRead = opj_read_header(stream.get(), codec.get(), &rawImage);
  std::unique_ptr<opj_image_t, ImageDeleter> image(rawImage);
  if (headerRead == OPJ_FALSE || image == nullptr) fail(file, error);
  checkHeader(*image, expectedWidth, expectedHeight, file);
  if (opj_decode(codec.get(), stream.get(), image.get()) == OPJ_FALSE ||
      opj_end_decompress(codec.get(), stream.get()) == OPJ_FALSE ||
      image->comps[0].data == nullptr) {
    fail(file, error);
  }
  Jpeg2000Image result;
  result.width = expectedWidth;
  result.height = expectedHeight;
  result.isSigned = image->comps[0].sgnd != 0;
  result.precision = static_cast<int>(image->comps[0].prec);
  const std::size_t count =
      static_cast<std::size_t>(expectedWidth) * static_cast<std::size_t>(expectedHeight);
  result.samples.assign(image->comps[0].data, image->comps[0].data + count);
  return result;
}

}  // namespace diaphane
