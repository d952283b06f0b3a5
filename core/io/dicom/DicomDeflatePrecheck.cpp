#include "io/dicom/DicomDeflatePrecheck.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcxfer.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "io/volume/FileBytes.h"
#include "io/volume/GzipInflater.h"
#include "model/LoadError.h"
#include "util/ByteSize.h"
#include "util/MemoryBudget.h"

namespace diaphane {
namespace {

constexpr std::uint64_t kUndefined = std::numeric_limits<std::uint64_t>::max();
constexpr std::uint32_t kUndefinedLength = 0xFFFFFFFFU;
// The file meta information is a few hundred bytes: it is looked for in the first 16 KiB, and
// in the first MiB only when it goes on past them; a longer one is not a DICOM file we read.
constexpr std::uint64_t kMetaFirstRead = std::uint64_t{16} << 10;
constexpr std::uint64_t kMetaLimit = std::uint64_t{1} << 20;

std::uint16_t little16(const unsigned char* bytes) {
  return static_cast<std::uint16_t>(bytes[0] | (bytes[1] << 8U));
}

std::uint32_t little32(const unsigned char* bytes) {
  return static_cast<std::uint32_t>(bytes[0]) | (static_cast<std::uint32_t>(bytes[1]) << 8U) |
         (static_cast<std::uint32_t>(bytes[2]) << 16U) |
         (static_cast<std::uint32_t>(bytes[3]) << 24U);
}

// Explicit VRs with a 2-byte length field (PS3.5 7.1.2). DCMTK reads any other VR of two
// capital letters as a future VR with a 4-byte length after 2 reserved bytes.
bool hasShortLength(const char* vr) {
  static constexpr std::array<const char*, 21> kShort{"AE", "AS", "AT", "CS", "DA", "DS", "DT",
                                                      "FD", "FL", "IS", "LO", "LT", "PN", "SH",
                                                      "SL", "SS", "ST", "TM", "UI", "UL", "US"};
  return std::any_of(kShort.begin(), kShort.end(),
                     [vr](const char* name) { return vr[0] == name[0] && vr[1] == name[1]; });
}

bool isVrText(const unsigned char* vr) {
  return vr[0] >= 'A' && vr[0] <= 'Z' && vr[1] >= 'A' && vr[1] <= 'Z';
}

struct MetaInformation {
  std::string transferSyntaxUid;
  std::uint64_t datasetOffset = 0;
  bool cutShort = false;  // the bytes ended inside the meta information
};

// Reads the group 0002 elements (explicit VR little endian) after the preamble. The group
// length, when present, says where the dataset starts, as DCMTK takes it: the bytes after it
// are compressed and could look like anything.
MetaInformation readMetaInformation(const std::vector<unsigned char>& bytes) {
  MetaInformation meta;
  std::size_t position = 0;
  if (bytes.size() >= 132 && std::memcmp(bytes.data() + 128, "DICM", 4) == 0) position = 132;
  std::uint64_t groupEnd = kUndefined;
  while (position < groupEnd) {
    if (position + 8 > bytes.size()) {
      meta.cutShort = true;
      break;
    }
    const unsigned char* element = bytes.data() + position;
    // Without a group length the meta information ends at the first element of another group;
    // with one, DCMTK reads every element inside it (warning of any other group) and so finds a
    // transfer syntax that follows such an element.
    if (little16(element) != 0x0002 && groupEnd == kUndefined) break;
    const bool explicitVr = isVrText(element + 4);
    const bool longLength =
        !explicitVr || !hasShortLength(reinterpret_cast<const char*>(element + 4));
    std::size_t header = 8;
    std::uint64_t length = little16(element + 6);
    if (longLength) {
      if (position + 12 > bytes.size()) {
        meta.cutShort = true;
        break;
      }
      header = explicitVr ? 12 : 8;
      length = little32(element + header - 4);
    }
    const std::size_t valueAt = position + header;
    if (length > bytes.size() - valueAt) {
      meta.cutShort = true;
      break;
    }
    const std::uint16_t tag = little16(element + 2);
    if (tag == 0x0000 && length == 4) groupEnd = valueAt + 4 + little32(bytes.data() + valueAt);
    if (tag == 0x0010) {
      meta.transferSyntaxUid.assign(reinterpret_cast<const char*>(bytes.data() + valueAt), length);
      while (!meta.transferSyntaxUid.empty() &&
             (meta.transferSyntaxUid.back() == '\0' || meta.transferSyntaxUid.back() == ' ')) {
        meta.transferSyntaxUid.pop_back();
      }
    }
    position = valueAt + static_cast<std::size_t>(length);
  }
  meta.datasetOffset = groupEnd != kUndefined ? groupEnd : position;
  return meta;
}

// One open sequence, item or run of encapsulated fragments, and where it ends (kUndefined when
// a delimitation item ends it).
struct OpenContainer {
  enum class Kind { Sequence, Item, Fragments } kind;
  bool implicitVr = false;
  std::uint64_t end = kUndefined;
};

// Walks the inflated dataset's element headers, skipping every value and entering every
// container, so that each declared length is checked against the bytes that follow it.
class DeflatedDatasetWalker {
 public:
  DeflatedDatasetWalker(GzipInflater& inflater, const std::string& path)
      : inflater_(inflater), path_(path) {}

  void walk() {
    std::array<unsigned char, 4> tag{};
    while (true) {
      closeEndedContainers();
      if (!readTag(tag.data())) return;
      const std::uint16_t group = little16(tag.data());
      const std::uint16_t element = little16(tag.data() + 2);
      if (group == 0xFFFE) {
        itemTag(element, read32("item length"));
      } else {
        dataElement(group, element);
      }
    }
  }

 private:
  [[nodiscard]] bool implicitVr() const { return !open_.empty() && open_.back().implicitVr; }

  void closeEndedContainers() {
    while (!open_.empty() && open_.back().end != kUndefined && position_ >= open_.back().end) {
      open_.pop_back();
    }
  }

  void dataElement(std::uint16_t group, std::uint16_t element) {
    const bool implicit = implicitVr();
    std::array<char, 2> vr{'U', 'N'};
    std::uint32_t length = 0;
    if (implicit) {
      length = read32("element length");
    } else {
      std::array<unsigned char, 2> vrBytes{};
      readExactly(vrBytes.data(), vrBytes.size(), "element VR");
      // DCMTK's reading of other VR bytes depends on its internal tables; no real file has them.
      if (!isVrText(vrBytes.data())) malformed("element VR is not two capital letters");
      vr = {static_cast<char>(vrBytes[0]), static_cast<char>(vrBytes[1])};
      if (!hasShortLength(vr.data())) {
        std::array<unsigned char, 2> reserved{};
        readExactly(reserved.data(), reserved.size(), "element length");
        length = read32("element length");
      } else {
        std::array<unsigned char, 2> shortLength{};
        readExactly(shortLength.data(), shortLength.size(), "element length");
        length = little16(shortLength.data());
      }
    }
    const bool sequence = !implicit && vr[0] == 'S' && vr[1] == 'Q';
    if (length == kUndefinedLength) {
      undefinedLengthElement(group, element, implicit, sequence, vr);
    } else if (sequence) {
      open_.push_back({OpenContainer::Kind::Sequence, false, position_ + length});
    } else if (implicit && length >= 8) {
      implicitValue(length);
    } else {
      skipValue(length);
    }
  }

  // An undefined length opens a sequence, or the fragments of encapsulated pixel data. DCMTK
  // reads an explicit UN of undefined length as a sequence in implicit VR.
  void undefinedLengthElement(std::uint16_t group, std::uint16_t element, bool implicit,
                              bool sequence, const std::array<char, 2>& vr) {
    const bool pixelData = group == 0x7FE0 && element == 0x0010;
    const bool unknown = !implicit && vr[0] == 'U' && vr[1] == 'N';
    if (sequence || unknown || (implicit && !pixelData)) {
      open_.push_back({OpenContainer::Kind::Sequence, implicit || unknown, kUndefined});
    } else {
      open_.push_back({OpenContainer::Kind::Fragments, implicit, kUndefined});
    }
  }

  // In implicit VR only the data dictionary tells a sequence; a value that starts with an item
  // tag is walked as one, so that nothing DCMTK might parse inside it goes unchecked.
  void implicitValue(std::uint32_t length) {
    const std::uint64_t end = position_ + length;
    std::array<unsigned char, 4> first{};
    readExactly(first.data(), first.size(), valueName(length));
    if (little16(first.data()) == 0xFFFE && little16(first.data() + 2) == 0xE000) {
      open_.push_back({OpenContainer::Kind::Sequence, true, end});
      itemTag(0xE000, read32("item length"));
    } else {
      skipValue(length - 4);
    }
  }

  void itemTag(std::uint16_t element, std::uint32_t length) {
    const bool inFragments = !open_.empty() && open_.back().kind == OpenContainer::Kind::Fragments;
    if (element == 0xE000 && inFragments) {
      if (length == kUndefinedLength) malformed("encapsulated fragment of undefined length");
      skipValue(length);
    } else if (element == 0xE000) {
      const std::uint64_t end = length == kUndefinedLength ? kUndefined : position_ + length;
      open_.push_back({OpenContainer::Kind::Item, implicitVr(), end});
    } else if (element == 0xE00D) {
      closeThrough({OpenContainer::Kind::Item});
    } else if (element == 0xE0DD) {
      closeThrough({OpenContainer::Kind::Sequence, OpenContainer::Kind::Fragments});
    } else if (length != kUndefinedLength) {
      skipValue(length);
    }
  }

  // A delimitation item closes the innermost container of its kind with an undefined length,
  // and whatever is still open inside it.
  void closeThrough(std::initializer_list<OpenContainer::Kind> kinds) {
    for (std::size_t index = open_.size(); index-- > 0;) {
      const OpenContainer& container = open_[index];
      if (container.end == kUndefined &&
          std::find(kinds.begin(), kinds.end(), container.kind) != kinds.end()) {
        open_.resize(index);
        return;
      }
    }
  }

  void skipValue(std::uint64_t length) {
    requireWithinBudget(position_ + length);
    inflater_.skip(length, valueName(length));
    position_ += length;
  }

  static std::string valueName(std::uint64_t length) {
    return "element value of " + std::to_string(length) + " bytes";
  }

  bool readTag(unsigned char* tag) {
    const std::size_t got = inflater_.read(tag, 4);
    position_ += got;
    if (got == 0) return false;
    if (got != 4) truncated("element tag", 4, got);
    return true;
  }

  void readExactly(unsigned char* out, std::size_t count, const std::string& what) {
    requireWithinBudget(position_ + count);
    inflater_.readExactly(out, count, what);
    position_ += count;
  }

  std::uint32_t read32(const std::string& what) {
    std::array<unsigned char, 4> bytes{};
    readExactly(bytes.data(), bytes.size(), what);
    return little32(bytes.data());
  }

  // DCMTK keeps the whole inflated dataset in memory.
  void requireWithinBudget(std::uint64_t bytes) const {
    MemoryBudget::require(bytes, path_, "inflated DICOM dataset");
  }

  [[noreturn]] void truncated(const std::string& what, std::uint64_t expected,
                              std::uint64_t actual) const {
    throw LoadError(Diagnostic::of<DiagnosticCode::Truncated>(
        path_, {"what", what}, {"expected", ByteSize::text(expected)},
        {"actual", ByteSize::text(actual)}));
  }
  [[noreturn]] void malformed(const std::string& reason) const {
    throw LoadError(Diagnostic::of<DiagnosticCode::Malformed>(path_, {"reason", reason}));
  }

  GzipInflater& inflater_;
  const std::string& path_;
  std::uint64_t position_ = 0;
  std::vector<OpenContainer> open_;
};

}  // namespace

// DCMTK's own table says which transfer syntaxes it reads through zlib.
bool DicomDeflatePrecheck::isDeflated(const std::string& transferSyntaxUid) {
  return !transferSyntaxUid.empty() &&
         DcmXfer(transferSyntaxUid.c_str()).getStreamCompression() == ESC_zlib;
}

void DicomDeflatePrecheck::check(const std::string& path) {
  const std::uint64_t fileSize = FileBytes::size(path);
  MetaInformation meta = readMetaInformation(FileBytes::readPrefix(path, kMetaFirstRead));
  if (meta.cutShort && fileSize > kMetaFirstRead) {
    meta = readMetaInformation(FileBytes::readPrefix(path, kMetaLimit));
  }
  if (!isDeflated(meta.transferSyntaxUid)) return;
  if (meta.datasetOffset > fileSize) {
    throw LoadError(Diagnostic::of<DiagnosticCode::Truncated>(
        path, {"what", "file meta information"}, {"expected", ByteSize::text(meta.datasetOffset)},
        {"actual", ByteSize::text(fileSize)}));
  }
  const std::vector<unsigned char> compressed =
      FileBytes::read(path, meta.datasetOffset, fileSize - meta.datasetOffset, "deflated dataset");
  GzipInflater inflater(compressed.data(), compressed.size(), path, std::chrono::seconds(30),
                        GzipInflater::Framing::RawDeflate);
  DeflatedDatasetWalker(inflater, path).walk();
}

}  // namespace diaphane
