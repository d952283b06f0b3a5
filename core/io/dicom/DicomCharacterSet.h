#pragma once
// Converts the text attributes of one dataset from its SpecificCharacterSet to UTF-8, through
// DCMTK's iconv-based converter. When conversion is impossible (unknown set, invalid bytes) it
// keeps the ASCII characters and replaces the rest, and says so once.
#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdatset.h>
#include <dcmtk/dcmdata/dcspchrs.h>

#include <string>

namespace diaphane {

class DicomCharacterSet {
 public:
  explicit DicomCharacterSet(DcmItem& dataset);

  // The attribute's value as UTF-8, "" when absent.
  std::string text(DcmItem& item, const DcmTagKey& tag);
  // True when some value could not be converted exactly.
  [[nodiscard]] bool lossy() const { return lossy_; }
  [[nodiscard]] const std::string& declared() const { return declared_; }

 private:
  std::string convert(const OFString& raw);
  static std::string asciiOnly(const OFString& raw);
  static std::string latin1ToUtf8(const OFString& raw);

  DcmSpecificCharacterSet converter_;
  std::string declared_;
  bool ready_ = false;
  bool lossy_ = false;
};

}  // namespace diaphane
