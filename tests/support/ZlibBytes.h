#pragma once
// zlib compression for tests that build compressed inputs: gzip members (.nii.gz, NRRD gzip),
// zlib streams (MetaImage CompressedData) and raw deflate (deflated DICOM datasets).
#include <vector>

namespace diaphane::test {

enum class ZlibFraming { Gzip, Zlib, Raw };

std::vector<unsigned char> deflateBytes(const std::vector<unsigned char>& raw, ZlibFraming framing);
// Inflates a whole raw deflate stream (the test's own data, so no limits).
std::vector<unsigned char> inflateRawBytes(const std::vector<unsigned char>& compressed);

}  // namespace diaphane::test
