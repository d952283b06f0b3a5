#include "io/dicom/DicomHeaderReader.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcdeftag.h>
#include <dcmtk/dcmdata/dcfilefo.h>
#include <dcmtk/dcmdata/dcmetinf.h>
#include <dcmtk/dcmdata/dcxfer.h>

#include <cmath>
#include <filesystem>

#include "io/dicom/DicomCharacterSet.h"
#include "io/dicom/DicomCodecRegistry.h"
#include "io/dicom/DicomDeflatePrecheck.h"
#include "io/dicom/DicomFileProbe.h"
#include "io/dicom/DicomTransferSyntax.h"
#include "model/LoadError.h"
#include "util/ByteSize.h"
#include "util/MemoryBudget.h"

namespace diaphane {
namespace {

constexpr const char* kDicomdirSopClass = "1.2.840.10008.1.3.10";

std::string stringOf(DcmItem& item, const DcmTagKey& tag) {
  OFString value;
  if (item.findAndGetOFString(tag, value).bad()) return {};
  return value.c_str();
}

long integerOf(DcmItem& item, const DcmTagKey& tag, long fallback) {
  Uint16 unsigned16 = 0;
  if (item.findAndGetUint16(tag, unsigned16).good()) return unsigned16;
  Sint32 signed32 = 0;
  if (item.findAndGetSint32(tag, signed32).good()) return signed32;
  return fallback;
}

// Reads `count` numbers of a (multi-valued) attribute; false when any is missing.
bool numbersOf(DcmItem* item, const DcmTagKey& tag, int count, double* out) {
  if (item == nullptr) return false;
  for (int index = 0; index < count; ++index) {
    Float64 value = 0.0;
    if (item->findAndGetFloat64(tag, value, static_cast<unsigned long>(index)).bad()) return false;
    out[index] = value;
  }
  return true;
}

DcmItem* sequenceItem(DcmItem* item, const DcmTagKey& sequence, long index = 0) {
  if (item == nullptr) return nullptr;
  DcmItem* found = nullptr;
  if (item->findAndGetSequenceItem(sequence, found, index).bad()) return nullptr;
  return found;
}

// Enhanced multi-frame objects keep each attribute in a functional group macro: first the
// frame's own group, then the shared one, and classic objects at the top level.
struct GroupLookup {
  DcmItem* perFrame = nullptr;
  DcmItem* shared = nullptr;
  DcmItem* top = nullptr;

  bool numbers(const DcmTagKey& macro, const DcmTagKey& tag, int count, double* out) const {
    return numbersOf(sequenceItem(perFrame, macro), tag, count, out) ||
           numbersOf(sequenceItem(shared, macro), tag, count, out) ||
           numbersOf(top, tag, count, out);
  }
};

Diagnostic loadFailure(const std::string& path, const OFCondition& condition) {
  const std::string reason = condition.text();
  // DCMTK reports a file that ends inside an element as a stream or length problem.
  const bool truncated = condition == EC_StreamNotifyClient || condition == EC_EndOfStream ||
                         condition == EC_PrematureSequDelimitationItem ||
                         reason.find("remaining") != std::string::npos ||
                         reason.find("ength") != std::string::npos;
  if (!truncated) return Diagnostic::of<DiagnosticCode::Malformed>(path, {"reason", reason});
  std::error_code error;
  const auto size = std::filesystem::file_size(path, error);
  return Diagnostic::of<DiagnosticCode::Truncated>(
      path, {"what", "DICOM dataset"}, {"expected", "more data"},
      {"actual", error ? std::string("less") : ByteSize::text(size)});
}

DicomModalityLut modalityLut(DcmItem& dataset) {
  DicomModalityLut lut;
  DcmItem* item = sequenceItem(&dataset, DCM_ModalityLUTSequence);
  if (item == nullptr) return lut;
  Uint16 descriptor[3] = {0, 0, 0};
  for (unsigned long index = 0; index < 3; ++index) {
    if (item->findAndGetUint16(DCM_LUTDescriptor, descriptor[index], index).bad()) return lut;
  }
  const Uint16* data = nullptr;
  unsigned long count = 0;
  if (item->findAndGetUint16Array(DCM_LUTData, data, &count).bad() || data == nullptr) return lut;
  const unsigned long declared = descriptor[0] == 0 ? 65536UL : descriptor[0];
  if (count < declared) return lut;  // inconsistent LUT: fall back to the stored values
  // The first mapped value is US or SS depending on the pixel representation; as 16 bits, a
  // value above 32767 in a signed image is negative.
  lut.firstStoredValue = descriptor[1];
  lut.values.assign(data, data + declared);
  return lut;
}

bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Hostile or broken headers must not produce NaN matrices or zero spacing downstream.
void checkGeometry(DicomFrameHeader& frame) {
  const std::string& path = frame.file->path;
  const bool spacingValid = std::isfinite(frame.pixelSpacing.x) &&
                            std::isfinite(frame.pixelSpacing.y) && frame.pixelSpacing.x > 0.0 &&
                            frame.pixelSpacing.y > 0.0;
  if (!spacingValid) {
    throw LoadError(
        Diagnostic::of<DiagnosticCode::Malformed>(path, {"reason", "PixelSpacing not positive"}));
  }
  if (!finite(frame.rowCosine) || !finite(frame.columnCosine) || !finite(frame.position) ||
      glm::length(frame.normal()) < 1e-3) {
    throw LoadError(Diagnostic::of<DiagnosticCode::Malformed>(
        path, {"reason", "ImageOrientationPatient or ImagePositionPatient invalid"}));
  }
  frame.rowCosine = glm::normalize(frame.rowCosine);
  frame.columnCosine = glm::normalize(frame.columnCosine);
  if (!std::isfinite(frame.sliceSpacingHint)) frame.sliceSpacingHint = 0.0;
  if (!std::isfinite(frame.rescaleSlope) || !std::isfinite(frame.rescaleIntercept)) {
    throw LoadError(
        Diagnostic::of<DiagnosticCode::Malformed>(path, {"reason", "rescale not finite"}));
  }
}

}  // namespace

void DicomHeaderReader::load(DcmFileFormat& fileFormat, const std::string& path) {
  DicomCodecRegistry::ensureReady();
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    throw LoadError(Diagnostic::of<DiagnosticCode::FileNotFound>(path));
  }
  if (!DicomFileProbe::mayBeDicom(path))
    throw LoadError(Diagnostic::of<DiagnosticCode::UnknownFormat>(path));
  DicomDeflatePrecheck::check(path);
  const OFCondition condition = fileFormat.loadFile(path.c_str(), EXS_Unknown, EGL_noChange,
                                                    DCM_MaxReadLength, ERM_autoDetect);
  if (condition.bad()) throw LoadError(loadFailure(path, condition));
}

DicomHeaderResult DicomHeaderReader::read(const std::string& path, Diagnostics& diagnostics) {
  DcmFileFormat fileFormat;
  load(fileFormat, path);
  DcmDataset& dataset = *fileFormat.getDataset();
  DicomHeaderResult result;
  result.sopClassUid = stringOf(*fileFormat.getMetaInfo(), DCM_MediaStorageSOPClassUID);
  if (result.sopClassUid.empty()) result.sopClassUid = stringOf(dataset, DCM_SOPClassUID);
  if (result.sopClassUid == kDicomdirSopClass || dataset.tagExists(DCM_DirectoryRecordSequence)) {
    result.kind = DicomFileKind::Dicomdir;
    return result;
  }
  if (!dataset.tagExists(DCM_PixelData)) {
    result.kind = DicomFileKind::NotImage;  // RTSTRUCT, SR, RTPLAN, presentation states...
    return result;
  }
  const auto header = fileHeader(fileFormat, path, diagnostics);
  result.frames = frameHeaders(dataset, header);
  return result;
}

std::shared_ptr<DicomFileHeader> DicomHeaderReader::fileHeader(DcmFileFormat& fileFormat,
                                                               const std::string& path,
                                                               Diagnostics& diagnostics) {
  DcmDataset& dataset = *fileFormat.getDataset();
  auto header = std::make_shared<DicomFileHeader>();
  header->path = path;
  header->transferSyntaxUid = stringOf(*fileFormat.getMetaInfo(), DCM_TransferSyntaxUID);
  if (header->transferSyntaxUid.empty()) {
    header->transferSyntaxUid = DcmXfer(dataset.getOriginalXfer()).getXferID();
  }
  const DicomDecoderKind decoder = DicomTransferSyntax::decoderFor(header->transferSyntaxUid);
  if (decoder == DicomDecoderKind::Unsupported) {
    throw LoadError(Diagnostic::of<DiagnosticCode::UnsupportedTransferSyntax>(
        path, {"uid", header->transferSyntaxUid},
        {"name", DicomTransferSyntax::nameOf(header->transferSyntaxUid)}));
  }
  checkPixelFormat(dataset, *header);
  checkPixelSizes(dataset, *header, decoder != DicomDecoderKind::Native);

  DicomCharacterSet text(dataset);
  VolumeInfo& info = header->info;
  info.patientName = text.text(dataset, DCM_PatientName);
  info.patientId = text.text(dataset, DCM_PatientID);
  info.patientBirthDate = stringOf(dataset, DCM_PatientBirthDate);
  info.patientSex = stringOf(dataset, DCM_PatientSex);
  info.studyDescription = text.text(dataset, DCM_StudyDescription);
  info.studyDate = stringOf(dataset, DCM_StudyDate);
  info.studyInstanceUid = stringOf(dataset, DCM_StudyInstanceUID);
  info.seriesDescription = text.text(dataset, DCM_SeriesDescription);
  info.seriesNumber = stringOf(dataset, DCM_SeriesNumber);
  info.seriesInstanceUid = stringOf(dataset, DCM_SeriesInstanceUID);
  info.modality = stringOf(dataset, DCM_Modality);
  info.manufacturer = text.text(dataset, DCM_Manufacturer);
  info.transferSyntax = header->transferSyntaxUid;
  info.sourceFormat = "DICOM";
  if (text.lossy()) {
    diagnostics.warn(Diagnostic::of<DiagnosticCode::CharacterSetConverted>(
        path, {"reason", "text in '" + text.declared() + "' is not convertible to UTF-8"}));
  }
  header->sopClassUid = stringOf(dataset, DCM_SOPClassUID);
  header->modalityLut = modalityLut(dataset);
  return header;
}

void DicomHeaderReader::checkPixelFormat(DcmItem& dataset, DicomFileHeader& header) {
  const std::string& path = header.path;
  const long samples = integerOf(dataset, DCM_SamplesPerPixel, 1);
  const std::string photometric = stringOf(dataset, DCM_PhotometricInterpretation);
  if (samples != 1 || (!photometric.empty() && photometric.rfind("MONOCHROME", 0) != 0)) {
    throw LoadError(Diagnostic::of<DiagnosticCode::UnsupportedPixelData>(
        path,
        {"reason", photometric.empty() ? std::string("colour images are not volumes")
                                       : "colour images (" + photometric + ") are not volumes"}));
  }
  header.rows = static_cast<int>(integerOf(dataset, DCM_Rows, 0));
  header.columns = static_cast<int>(integerOf(dataset, DCM_Columns, 0));
  header.bitsAllocated = static_cast<int>(integerOf(dataset, DCM_BitsAllocated, 0));
  header.bitsStored = static_cast<int>(integerOf(dataset, DCM_BitsStored, header.bitsAllocated));
  header.highBit = static_cast<int>(integerOf(dataset, DCM_HighBit, header.bitsStored - 1));
  header.pixelRepresentation = static_cast<int>(integerOf(dataset, DCM_PixelRepresentation, 0));
  const long frames = integerOf(dataset, DCM_NumberOfFrames, 1);
  if (header.rows <= 0 || header.columns <= 0 || frames <= 0 || frames > 0x7fffffffL) {
    throw LoadError(Diagnostic::of<DiagnosticCode::Malformed>(
        path, {"reason", "rows, columns or number of frames missing or not positive"}));
  }
  header.numberOfFrames = static_cast<int>(frames);
  const int allocated = header.bitsAllocated;
  if (allocated != 8 && allocated != 16 && allocated != 32) {
    throw LoadError(Diagnostic::of<DiagnosticCode::UnsupportedPixelData>(
        path, {"reason", "BitsAllocated " + std::to_string(allocated)}));
  }
  if (header.bitsStored < 1 || header.bitsStored > allocated || header.highBit >= allocated ||
      header.highBit + 1 < header.bitsStored) {
    throw LoadError(Diagnostic::of<DiagnosticCode::Malformed>(
        path, {"reason", "inconsistent BitsStored/HighBit"}));
  }
}

void DicomHeaderReader::checkPixelSizes(DcmItem& dataset, const DicomFileHeader& header,
                                        bool encapsulated) {
  const auto rows = static_cast<std::uint64_t>(header.rows);
  const auto columns = static_cast<std::uint64_t>(header.columns);
  const auto frames = static_cast<std::uint64_t>(header.numberOfFrames);
  const auto bytes = static_cast<std::uint64_t>(header.bitsAllocated / 8);
  // Both the decoded pixels and the int16 volume must fit the budget.
  const std::uint64_t needed =
      MemoryBudget::checkedProduct({rows, columns, frames, bytes}, header.path, "pixel data");
  (void)MemoryBudget::checkedProduct({rows, columns, frames, 2}, header.path, "volume");
  DcmElement* element = nullptr;
  if (dataset.findAndGetElement(DCM_PixelData, element).bad() || element == nullptr) {
    throw LoadError(
        Diagnostic::of<DiagnosticCode::Malformed>(header.path, {"reason", "no pixel data"}));
  }
  std::error_code error;
  const std::uint64_t fileSize = std::filesystem::file_size(header.path, error);
  if (encapsulated) {
    // Compressed data has an undefined length; its fragments are checked by the decoder. Still,
    // a compressed frame cannot be smaller than its file share by more than any codec allows,
    // so the declared size is bounded by the budget above only.
    return;
  }
  const std::uint64_t declared = element->getLength();
  MemoryBudget::requireBytesPresent(needed, declared, header.path, "pixel data");
  // A deflated file is smaller than its inflated pixel data; DCMTK checks that stream itself.
  const bool deflated = header.transferSyntaxUid == "1.2.840.10008.1.2.1.99";
  if (!error && !deflated) {
    MemoryBudget::requireBytesPresent(declared, fileSize, header.path, "pixel data");
  }
}

std::vector<DicomFrameHeader> DicomHeaderReader::frameHeaders(
    DcmItem& dataset, const std::shared_ptr<const DicomFileHeader>& file) {
  GroupLookup lookup;
  lookup.top = &dataset;
  lookup.shared = sequenceItem(&dataset, DCM_SharedFunctionalGroupsSequence);
  std::vector<DicomFrameHeader> frames;
  frames.reserve(static_cast<std::size_t>(file->numberOfFrames));
  double basePosition[3] = {0.0, 0.0, 0.0};
  const bool hasBasePosition = numbersOf(&dataset, DCM_ImagePositionPatient, 3, basePosition);
  // RT Dose grids give their frame positions as offsets along the normal.
  std::vector<double> frameOffsets(static_cast<std::size_t>(file->numberOfFrames));
  const bool hasOffsets =
      file->numberOfFrames > 1 &&
      numbersOf(&dataset, DCM_GridFrameOffsetVector, file->numberOfFrames, frameOffsets.data());
  for (int index = 0; index < file->numberOfFrames; ++index) {
    lookup.perFrame = sequenceItem(&dataset, DCM_PerFrameFunctionalGroupsSequence, index);
    DicomFrameHeader frame;
    frame.file = file;
    frame.frame = index;
    double orientation[6] = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0};
    if (lookup.numbers(DCM_PlaneOrientationSequence, DCM_ImageOrientationPatient, 6, orientation)) {
      frame.rowCosine = glm::dvec3(orientation[0], orientation[1], orientation[2]);
      frame.columnCosine = glm::dvec3(orientation[3], orientation[4], orientation[5]);
    }
    double spacing[2] = {1.0, 1.0};
    if (lookup.numbers(DCM_PixelMeasuresSequence, DCM_PixelSpacing, 2, spacing) ||
        numbersOf(&dataset, DCM_ImagerPixelSpacing, 2, spacing)) {
      frame.pixelSpacing = glm::dvec2(spacing[0], spacing[1]);
    }
    double hint = 0.0;
    if (lookup.numbers(DCM_PixelMeasuresSequence, DCM_SpacingBetweenSlices, 1, &hint) ||
        lookup.numbers(DCM_PixelMeasuresSequence, DCM_SliceThickness, 1, &hint)) {
      frame.sliceSpacingHint = std::abs(hint);
    }
    double position[3] = {0.0, 0.0, 0.0};
    if (numbersOf(sequenceItem(lookup.perFrame, DCM_PlanePositionSequence),
                  DCM_ImagePositionPatient, 3, position)) {
      frame.position = glm::dvec3(position[0], position[1], position[2]);
    } else {
      // A classic multi-frame without per-frame positions: frames stacked along the normal.
      const glm::dvec3 base = hasBasePosition
                                  ? glm::dvec3(basePosition[0], basePosition[1], basePosition[2])
                                  : glm::dvec3(0.0);
      const double step = frame.sliceSpacingHint > 0.0 ? frame.sliceSpacingHint : 1.0;
      const double offset =
          hasOffsets ? frameOffsets[static_cast<std::size_t>(index)] - frameOffsets.front()
                     : static_cast<double>(index) * step;
      frame.position = base + offset * frame.normal();
    }
    double slope = 1.0;
    double intercept = 0.0;
    if (lookup.numbers(DCM_PixelValueTransformationSequence, DCM_RescaleSlope, 1, &slope) &&
        lookup.numbers(DCM_PixelValueTransformationSequence, DCM_RescaleIntercept, 1, &intercept)) {
      frame.hasRescale = true;
      frame.rescaleSlope = slope;
      frame.rescaleIntercept = intercept;
    }
    checkGeometry(frame);
    frames.push_back(frame);
  }
  return frames;
}

}  // namespace diaphane
