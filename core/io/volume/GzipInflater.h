#pragma once
// Bounded zlib inflation of gzip (.nii.gz, NRRD "encoding: gzip") and zlib (MetaImage
// CompressedData) streams, detected from the stream header, and of raw deflate streams (deflated
// DICOM datasets). It never produces more output than asked for, and it gives up with
// LoadError(DecompressionLimit) after a time limit, so a hostile stream cannot exhaust memory or
// time. Concatenated gzip members are read as one stream.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace diaphane {

class GzipInflater {
 public:
  // GzipOrZlib detects the stream header; RawDeflate reads a bare RFC 1951 stream, as in the
  // DICOM Deflated Explicit VR Little Endian transfer syntax.
  enum class Framing { GzipOrZlib, RawDeflate };

  GzipInflater(const unsigned char* data, std::size_t size, std::string file,
               std::chrono::milliseconds timeLimit = std::chrono::seconds(60),
               Framing framing = Framing::GzipOrZlib);
  ~GzipInflater();
  GzipInflater(const GzipInflater&) = delete;
  GzipInflater& operator=(const GzipInflater&) = delete;

  // Inflates up to `count` bytes into `out`; returns how many were produced, fewer than `count`
  // only at the end of the stream. Throws LoadError(DecodeFailed) for corrupt data and
  // LoadError(DecompressionLimit) past the time limit.
  std::size_t read(unsigned char* out, std::size_t count);
  // Inflates exactly `count` bytes, or throws LoadError(Truncated) naming `what`.
  void readExactly(unsigned char* out, std::size_t count, const std::string& what);
  // Discards `count` inflated bytes, or throws LoadError(Truncated).
  void skip(std::uint64_t count, const std::string& what);
  // Inflates exactly `count` bytes into a new buffer. The buffer grows as data arrives, so a
  // stream that ends early is refused without having allocated the declared size.
  std::vector<unsigned char> readVector(std::uint64_t count, const std::string& what);
  // Bytes consumed from the input so far.
  [[nodiscard]] std::uint64_t consumed() const;

  // Deflate cannot expand data by more than about 1032:1; a declared size above this bound for
  // the compressed bytes present is certainly truncated, and is refused before inflating.
  [[nodiscard]] static std::uint64_t maxInflatedSize(std::uint64_t compressedBytes);
  // Throws LoadError(Truncated) when `declared` bytes cannot come out of `compressedBytes`.
  static void requirePlausible(std::uint64_t declared, std::uint64_t compressedBytes,
                               const std::string& file, const std::string& what);
  // Inflates exactly `count` bytes from a complete buffer.
  static std::vector<unsigned char> inflate(const unsigned char* data, std::size_t size,
                                            std::uint64_t count, const std::string& file,
                                            const std::string& what);
  // True when the bytes start like a gzip member.
  [[nodiscard]] static bool isGzip(const unsigned char* data, std::size_t size);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace diaphane
