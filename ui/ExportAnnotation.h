#pragma once
// Captions of an exported image: the patient and study text (only when asked for) at the top
// left and the "Not for diagnostic use" mark at the bottom right, both on a dark band so that
// they stay legible on any image.
#include <QImage>

#include "ui/ExportOptions.h"

namespace diaphane {
class Case;
}

namespace diaphane::ui {

[[nodiscard]] QImage annotateForExport(QImage image, const Case& shownCase,
                                       const ExportOptions& options);

}  // namespace diaphane::ui
