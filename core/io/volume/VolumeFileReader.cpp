#include "io/volume/VolumeFileReader.h"

#include <cstring>

#include "io/volume/FileBytes.h"
#include "io/volume/GzipInflater.h"
#include "io/volume/MetaImageReader.h"
#include "io/volume/NiftiReader.h"
#include "io/volume/NrrdReader.h"
#include "io/volume/VtiReader.h"
#include "model/LoadError.h"

namespace diaphane {
namespace {

enum class Format { Unknown, Nifti, Nrrd, MetaImage, Vti };

Format byExtension(const std::string& path) {
  if (FileBytes::hasSuffix(path, ".nii") || FileBytes::hasSuffix(path, ".nii.gz")) {
    return Format::Nifti;
  }
  if (FileBytes::hasSuffix(path, ".nrrd") || FileBytes::hasSuffix(path, ".nhdr")) {
    return Format::Nrrd;
  }
  if (FileBytes::hasSuffix(path, ".mha") || FileBytes::hasSuffix(path, ".mhd")) {
    return Format::MetaImage;
  }
  if (FileBytes::hasSuffix(path, ".vti")) return Format::Vti;
  return Format::Unknown;
}

bool startsWith(const std::vector<unsigned char>& bytes, const char* text) {
  const std::size_t n = std::strlen(text);
  return bytes.size() >= n && std::memcmp(bytes.data(), text, n) == 0;
}

bool contains(const std::vector<unsigned char>& bytes, const char* text) {
  const std::string s(bytes.begin(), bytes.end());
  return s.find(text) != std::string::npos;
}

Format bySniffing(const std::string& path) {
  const std::vector<unsigned char> head = FileBytes::readPrefix(path, 4096);
  if (GzipInflater::isGzip(head.data(), head.size())) {
    // Inflate a prefix only: a .nii.gz under another name.
    std::vector<unsigned char> compressed = FileBytes::readPrefix(path, 1 << 16);
    GzipInflater inflater(compressed.data(), compressed.size(), path);
    std::vector<unsigned char> header(540);
    try {
      header.resize(inflater.read(header.data(), header.size()));
    } catch (const LoadError&) {
      return Format::Unknown;
    }
    return NiftiReader::looksLikeNifti(header.data(), header.size()) ? Format::Nifti
                                                                     : Format::Unknown;
  }
  if (NiftiReader::looksLikeNifti(head.data(), head.size())) return Format::Nifti;
  if (startsWith(head, "NRRD000")) return Format::Nrrd;
  if (contains(head, "<VTKFile") && contains(head, "ImageData")) return Format::Vti;
  if (contains(head, "NDims") && (contains(head, "ElementDataFile") || contains(head, "DimSize"))) {
    return Format::MetaImage;
  }
  return Format::Unknown;
}

Format detect(const std::string& path) {
  (void)FileBytes::size(path);  // FileNotFound before UnknownFormat
  const Format format = byExtension(path);
  return format != Format::Unknown ? format : bySniffing(path);
}

}  // namespace

Volume VolumeFileReader::read(const std::string& path, Diagnostics& diagnostics,
                              const LoadOptions& options) {
  switch (detect(path)) {
    case Format::Nifti: return NiftiReader::read(path, diagnostics, options);
    case Format::Nrrd: return NrrdReader::read(path, diagnostics, options);
    case Format::MetaImage: return MetaImageReader::read(path, diagnostics, options);
    case Format::Vti: return VtiReader::read(path, diagnostics, options);
    case Format::Unknown: break;
  }
  throw LoadError(Diagnostic::of<DiagnosticCode::UnknownFormat>(path));
}

bool VolumeFileReader::canRead(const std::string& path) {
  try {
    return detect(path) != Format::Unknown;
  } catch (const LoadError&) {
    return false;
  }
}

std::vector<LabelDescription> VolumeFileReader::readLabelDescriptions(const std::string& path,
                                                                      Diagnostics& diagnostics) {
  if (detect(path) != Format::Nrrd) return {};
  return NrrdReader::readLabelDescriptions(path, diagnostics);
}

}  // namespace diaphane
