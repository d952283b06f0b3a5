#include "ZlibBytes.h"

#include <zlib.h>

#include <stdexcept>

namespace diaphane::test {
namespace {

int windowBits(ZlibFraming framing) {
  switch (framing) {
    case ZlibFraming::Gzip: return 15 + 16;
    case ZlibFraming::Zlib: return 15;
    case ZlibFraming::Raw: return -15;
  }
  return 15;
}

}  // namespace

std::vector<unsigned char> deflateBytes(const std::vector<unsigned char>& raw,
                                        ZlibFraming framing) {
  z_stream stream{};
  if (deflateInit2(&stream, 6, Z_DEFLATED, windowBits(framing), 8, Z_DEFAULT_STRATEGY) != Z_OK) {
    throw std::runtime_error("deflateInit2 failed");
  }
  std::vector<unsigned char> out(deflateBound(&stream, static_cast<uLong>(raw.size())) + 64);
  stream.next_in = const_cast<unsigned char*>(raw.data());  // zlib API: z_const
  stream.avail_in = static_cast<uInt>(raw.size());
  stream.next_out = out.data();
  stream.avail_out = static_cast<uInt>(out.size());
  const int rc = deflate(&stream, Z_FINISH);
  out.resize(stream.total_out);
  deflateEnd(&stream);
  if (rc != Z_STREAM_END) throw std::runtime_error("deflate did not finish");
  return out;
}

std::vector<unsigned char> inflateRawBytes(const std::vector<unsigned char>& compressed) {
  z_stream stream{};
  if (inflateInit2(&stream, -15) != Z_OK) throw std::runtime_error("inflateInit2 failed");
  stream.next_in = const_cast<unsigned char*>(compressed.data());  // zlib API: z_const
  stream.avail_in = static_cast<uInt>(compressed.size());
  std::vector<unsigned char> out;
  int rc = Z_OK;
  while (rc == Z_OK) {
    const std::size_t done = out.size();
    out.resize(done + 65536);
    stream.next_out = out.data() + done;
    stream.avail_out = 65536;
    rc = inflate(&stream, Z_NO_FLUSH);
    out.resize(done + (65536 - stream.avail_out));
  }
  inflateEnd(&stream);
  if (rc != Z_STREAM_END) throw std::runtime_error("corrupt raw deflate stream");
  return out;
}

}  // namespace diaphane::test
