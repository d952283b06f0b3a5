#include "io/dicom/DicomCodecRegistry.h"

#include <dcmtk/dcmdata/dcdict.h>
#include <dcmtk/dcmdata/dcrledrg.h>
#include <dcmtk/dcmjpeg/djdecode.h>
#include <dcmtk/dcmjpls/djdecode.h>
#include <dcmtk/oflog/oflog.h>

#include <mutex>

#include "model/LoadError.h"

namespace diaphane {

void DicomCodecRegistry::ensureReady() {
  static std::once_flag once;
  std::call_once(once, [] {
    // DCMTK logs parse problems to stderr; we report them as diagnostics instead, and its log
    // could otherwise carry patient data.
    OFLog::configure(OFLogger::FATAL_LOG_LEVEL);
    DJDecoderRegistration::registerCodecs();
    DJLSDecoderRegistration::registerCodecs();
    DcmRLEDecoderRegistration::registerCodecs();
  });
  if (!dcmDataDict.isDictionaryLoaded()) {
    throw LoadError(Diagnostic::of<DiagnosticCode::FileUnreadable>(
        "DCMTK data dictionary",
        {"reason", "the DICOM data dictionary is not loaded (check DCMDICTPATH)"}));
  }
}

}  // namespace diaphane
