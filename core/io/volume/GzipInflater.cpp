#include "io/volume/GzipInflater.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <limits>

#include "model/LoadError.h"
#include "util/ByteSize.h"
#include "util/MemoryBudget.h"

namespace diaphane {

struct GzipInflater::State {
  z_stream stream{};
  const unsigned char* data = nullptr;
  std::size_t size = 0;
  std::size_t position = 0;  // input bytes handed to zlib so far
  std::string file;
  std::chrono::steady_clock::time_point deadline;
  bool ended = false;
  bool initialised = false;
  bool raw = false;
};

GzipInflater::GzipInflater(const unsigned char* data, std::size_t size, std::string file,
                           std::chrono::milliseconds timeLimit, Framing framing)
    : state_(std::make_unique<State>()) {
  state_->data = data;
  state_->size = size;
  state_->file = std::move(file);
  state_->deadline = std::chrono::steady_clock::now() + timeLimit;
  state_->raw = framing == Framing::RawDeflate;
  // 15 + 32: maximum window, detect gzip or zlib header automatically; -15: no header.
  if (inflateInit2(&state_->stream, state_->raw ? -15 : 15 + 32) != Z_OK) {
    throw LoadError(
        Diagnostic::of<DiagnosticCode::DecodeFailed>(state_->file, {"reason", "zlib init failed"}));
  }
  state_->initialised = true;
}

GzipInflater::~GzipInflater() {
  if (state_ && state_->initialised) inflateEnd(&state_->stream);
}

std::size_t GzipInflater::read(unsigned char* out, std::size_t count) {
  State& s = *state_;
  std::size_t produced = 0;
  constexpr std::size_t maxChunk = std::size_t{1} << 24;  // 16 MiB per zlib call
  while (produced < count && !s.ended) {
    if (std::chrono::steady_clock::now() > s.deadline) {
      throw LoadError(Diagnostic::of<DiagnosticCode::DecompressionLimit>(
          s.file, {"reason", "time limit exceeded"}));
    }
    if (s.stream.avail_in == 0) {
      if (s.position >= s.size) {
        s.ended = true;  // input exhausted before the end of the stream
        break;
      }
      const std::size_t chunk = std::min(maxChunk, s.size - s.position);
      s.stream.next_in = const_cast<unsigned char*>(s.data + s.position);  // zlib API: z_const
      s.stream.avail_in = static_cast<uInt>(chunk);
      s.position += chunk;
    }
    const std::size_t want = std::min(maxChunk, count - produced);
    s.stream.next_out = out + produced;
    s.stream.avail_out = static_cast<uInt>(want);
    const int rc = ::inflate(&s.stream, Z_NO_FLUSH);
    produced += want - s.stream.avail_out;
    if (rc == Z_STREAM_END) {
      // Another gzip member may follow (concatenated .gz files).
      const std::size_t next = s.position - s.stream.avail_in;
      if (!s.raw && next + 2 <= s.size && isGzip(s.data + next, s.size - next)) {
        inflateReset(&s.stream);
      } else {
        s.ended = true;
      }
    } else if (rc == Z_BUF_ERROR) {
      if (s.stream.avail_in == 0 && s.position >= s.size) s.ended = true;
    } else if (rc != Z_OK) {
      throw LoadError(Diagnostic::of<DiagnosticCode::DecodeFailed>(
          s.file, {"reason", s.stream.msg != nullptr ? s.stream.msg : "corrupt zlib data"}));
    }
  }
  return produced;
}

void GzipInflater::readExactly(unsigned char* out, std::size_t count, const std::string& what) {
  const std::size_t got = read(out, count);
  if (got != count) {
    throw LoadError(Diagnostic::of<DiagnosticCode::Truncated>(state_->file, {"what", what},
                                                              {"expected", ByteSize::text(count)},
                                                              {"actual", ByteSize::text(got)}));
  }
}

void GzipInflater::skip(std::uint64_t count, const std::string& what) {
  std::array<unsigned char, 65536> scratch{};
  std::uint64_t done = 0;
  while (done < count) {
    const auto want =
        static_cast<std::size_t>(std::min<std::uint64_t>(scratch.size(), count - done));
    const std::size_t got = read(scratch.data(), want);
    done += got;
    if (got != want) {
      throw LoadError(Diagnostic::of<DiagnosticCode::Truncated>(state_->file, {"what", what},
                                                                {"expected", ByteSize::text(count)},
                                                                {"actual", ByteSize::text(done)}));
    }
  }
}

std::vector<unsigned char> GzipInflater::readVector(std::uint64_t count, const std::string& what) {
  MemoryBudget::require(count, state_->file, what);
  std::vector<unsigned char> out;
  constexpr std::uint64_t step = std::uint64_t{64} << 20;
  std::uint64_t done = 0;
  while (done < count) {
    const std::uint64_t want = std::min(step, count - done);
    out.resize(static_cast<std::size_t>(done + want));
    const std::size_t got = read(out.data() + done, static_cast<std::size_t>(want));
    done += got;
    if (got != want) {
      throw LoadError(Diagnostic::of<DiagnosticCode::Truncated>(state_->file, {"what", what},
                                                                {"expected", ByteSize::text(count)},
                                                                {"actual", ByteSize::text(done)}));
    }
  }
  return out;
}

std::uint64_t GzipInflater::consumed() const { return state_->position - state_->stream.avail_in; }

std::uint64_t GzipInflater::maxInflatedSize(std::uint64_t compressedBytes) {
  constexpr std::uint64_t ratio = 1032;
  if (compressedBytes > std::numeric_limits<std::uint64_t>::max() / ratio - 1) {
    return std::numeric_limits<std::uint64_t>::max();
  }
  return compressedBytes * ratio + 1024;
}

void GzipInflater::requirePlausible(std::uint64_t declared, std::uint64_t compressedBytes,
                                    const std::string& file, const std::string& what) {
  if (declared > maxInflatedSize(compressedBytes)) {
    throw LoadError(Diagnostic::of<DiagnosticCode::Truncated>(
        file, {"what", what}, {"expected", ByteSize::text(declared)},
        {"actual",
         "at most " + ByteSize::text(maxInflatedSize(compressedBytes)) + " after decompression"}));
  }
}

std::vector<unsigned char> GzipInflater::inflate(const unsigned char* data, std::size_t size,
                                                 std::uint64_t count, const std::string& file,
                                                 const std::string& what) {
  requirePlausible(count, size, file, what);
  GzipInflater inflater(data, size, file);
  return inflater.readVector(count, what);
}

bool GzipInflater::isGzip(const unsigned char* data, std::size_t size) {
  return size >= 2 && data[0] == 0x1F && data[1] == 0x8B;
}

}  // namespace diaphane
