#pragma once
// Registers DCMTK's decompression codecs once per process and checks that DCMTK's data
// dictionary is loaded: without it every tag is unknown and files parse as garbage.
namespace diaphane {

class DicomCodecRegistry {
 public:
  // Thread-safe; throws LoadError(FileUnreadable) when the dictionary is missing.
  static void ensureReady();
};

}  // namespace diaphane
