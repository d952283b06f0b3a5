#pragma once
// DCMTK cannot hold an element's declared length against the bytes left in a deflated dataset
// (their number is unknown until the stream ends), so it allocates whatever a header declares:
// a 12 KB file can make it allocate 4 GB. Before DCMTK reads a file in a
// deflated transfer syntax, this inflates the dataset once, bounded by the memory budget and a
// time limit, and walks its element headers (into sequences, items and encapsulated fragments):
// a value longer than the bytes after it is refused as LoadError(Truncated), a dataset larger
// than the budget as SizeOverBudget, a corrupt stream as DecodeFailed, all naming the file.
// Files in any other transfer syntax are left to DCMTK, which checks lengths against the file.
#include <string>

namespace diaphane {

class DicomDeflatePrecheck {
 public:
  static void check(const std::string& path);
  // True for the transfer syntaxes DCMTK inflates (Deflated Explicit VR Little Endian, JPIP
  // Referenced Deflate).
  static bool isDeflated(const std::string& transferSyntaxUid);
};

}  // namespace diaphane
