#include "io/dicom/DicomFileScanner.h"

#include <algorithm>
#include <filesystem>

#include "io/dicom/DicomFileProbe.h"
#include "io/dicom/DicomHeaderReader.h"
#include "io/dicom/DicomParallelFor.h"

namespace diaphane {
namespace {

namespace fs = std::filesystem;

// The header scan is the first part of a load; decoding reports the rest.
constexpr double kScanShare = 0.2;

bool isDicomdir(const std::string& path) {
  if (DicomFileProbe::isDicomdirName(path)) return true;
  try {
    Diagnostics ignored;
    return DicomHeaderReader::read(path, ignored).kind == DicomFileKind::Dicomdir;
  } catch (const LoadError&) {
    return false;
  }
}

}  // namespace

std::vector<std::string> DicomFileScanner::filesUnder(const std::string& folder) {
  std::vector<std::string> files;
  std::error_code error;
  fs::recursive_directory_iterator it(folder, fs::directory_options::skip_permission_denied, error);
  for (; !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
    std::error_code typeError;
    if (it->is_regular_file(typeError)) files.push_back(it->path().string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

DicomScanResult DicomFileScanner::scan(const std::string& path, Diagnostics& diagnostics) const {
  DicomScanResult result;
  std::error_code error;
  if (!fs::exists(path, error)) {
    result.singleFileError = LoadError(Diagnostic::of<DiagnosticCode::FileNotFound>(path));
    return result;
  }
  std::vector<std::string> files;
  const bool single = !fs::is_directory(path, error);
  if (single && isDicomdir(path)) {
    // We do not trust DICOMDIR records (often stale or partial): scan the folder it indexes.
    diagnostics.warn(Diagnostic::of<DiagnosticCode::DicomdirFallback>(
        path, {"reason", "its records are often stale or partial"}));
    files = filesUnder(fs::path(path).parent_path().string());
  } else {
    files = single ? std::vector<std::string>{path} : filesUnder(path);
  }
  std::vector<std::vector<DicomFrameHeader>> perFile(files.size());
  std::vector<std::optional<LoadError>> errors(files.size());
  DicomParallelFor::run(
      files.size(), options_.threadCount(),
      [&](std::size_t index) {
        try {
          DicomHeaderResult header = DicomHeaderReader::read(files[index], diagnostics);
          if (header.kind == DicomFileKind::NotImage) {
            diagnostics.warn(Diagnostic::of<DiagnosticCode::FileSkipped>(
                files[index],
                {"reason", header.sopClassUid.empty()
                               ? std::string("not an image")
                               : "not an image (SOP class " + header.sopClassUid + ")"}));
          }
          perFile[index] = std::move(header.frames);
        } catch (const LoadError& loadError) {
          errors[index] = loadError;
        }
      },
      [&](std::size_t done) {
        options_.report(kScanShare * static_cast<double>(done) / static_cast<double>(files.size()),
                        path);
      });
  for (std::size_t index = 0; index < files.size(); ++index) {
    if (errors[index]) {
      ++result.skipped;
      if (single && files.size() == 1) {
        result.singleFileError = errors[index];  // the caller's error: no warning besides it
      } else {
        // Unknown formats in a folder are README files and the like: skipped, still said.
        diagnostics.warn(Diagnostic::of<DiagnosticCode::FileSkipped>(
            files[index], {"reason", problemText(errors[index]->diagnostic())}));
      }
    }
    for (auto& frame : perFile[index]) result.frames.push_back(std::move(frame));
  }
  return result;
}

}  // namespace diaphane
