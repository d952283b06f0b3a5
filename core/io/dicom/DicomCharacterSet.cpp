#include "io/dicom/DicomCharacterSet.h"

#include <dcmtk/dcmdata/dcdeftag.h>

#include <algorithm>

namespace diaphane {

DicomCharacterSet::DicomCharacterSet(DcmItem& dataset) {
  OFString value;
  if (dataset.findAndGetOFStringArray(DCM_SpecificCharacterSet, value).good()) {
    declared_ = value.c_str();
  }
  ready_ = DcmSpecificCharacterSet::isConversionAvailable() &&
           converter_.selectCharacterSet(dataset).good();
}

std::string DicomCharacterSet::text(DcmItem& item, const DcmTagKey& tag) {
  OFString raw;
  if (item.findAndGetOFStringArray(tag, raw).bad()) return {};
  const bool ascii = std::all_of(raw.begin(), raw.end(),
                                 [](char c) { return static_cast<unsigned char>(c) < 0x80; });
  // Pure ASCII needs no conversion, except for ISO 2022 escape sequences (ESC is ASCII).
  if (ascii && raw.find('\x1b') == OFString_npos) return raw.c_str();
  return convert(raw);
}

std::string DicomCharacterSet::convert(const OFString& raw) {
  if (ready_) {
    OFString converted;
    if (converter_.convertString(raw, converted).good()) return converted.c_str();
  }
  // Latin-1 maps one to one onto the first 256 code points, so it never needs iconv.
  if (declared_ == "ISO_IR 100" || declared_ == "ISO 2022 IR 100") return latin1ToUtf8(raw);
  lossy_ = true;
  return asciiOnly(raw);
}

std::string DicomCharacterSet::asciiOnly(const OFString& raw) {
  std::string out;
  for (const char c : raw) out.push_back(static_cast<unsigned char>(c) < 0x80 ? c : '?');
  return out;
}

std::string DicomCharacterSet::latin1ToUtf8(const OFString& raw) {
  std::string out;
  for (const char c : raw) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x80) {
      out.push_back(c);
    } else {
      out.push_back(static_cast<char>(0xC0U | (byte >> 6U)));
      out.push_back(static_cast<char>(0x80U | (byte & 0x3FU)));
    }
  }
  return out;
}

}  // namespace diaphane
