#include "ui/ExportAnnotation.h"

#include <QCoreApplication>
#include <QPainter>
#include <QStringList>
#include <algorithm>

#include "model/Case.h"

namespace diaphane::ui {
namespace {

QStringList patientLines(const Case& shownCase) {
  QStringList lines;
  if (!shownCase.volume) return lines;
  const VolumeInfo& info = shownCase.volume->info;
  for (const std::string& value : {info.patientName, info.patientId, info.studyDescription,
                                   info.studyDate, info.seriesDescription}) {
    if (!value.empty()) lines << QString::fromStdString(value);
  }
  return lines;
}

void drawCaption(QPainter& painter, const QString& text, Qt::Alignment corner, int margin) {
  const QRect bounds =
      painter.fontMetrics().boundingRect(QRect(0, 0, 4000, 4000), Qt::AlignLeft, text);
  const QSize band = bounds.size() + QSize(2 * margin, 2 * margin);
  const QRect area = painter.viewport();
  const int x = (corner & Qt::AlignRight) ? area.width() - band.width() - margin : margin;
  const int y = (corner & Qt::AlignBottom) ? area.height() - band.height() - margin : margin;
  const QRect box(QPoint(x, y), band);
  painter.fillRect(box, QColor(0, 0, 0, 160));
  painter.setPen(Qt::white);
  painter.drawText(box.adjusted(margin, margin, -margin, -margin), Qt::AlignLeft, text);
}

}  // namespace

QImage annotateForExport(QImage image, const Case& shownCase, const ExportOptions& options) {
  if (image.isNull()) return image;
  image = image.convertToFormat(QImage::Format_RGB32);
  QPainter painter(&image);
  painter.setRenderHint(QPainter::TextAntialiasing);
  QFont font = painter.font();
  font.setPixelSize(std::max(11, image.height() / 40));
  painter.setFont(font);
  const int margin = std::max(4, image.height() / 120);
  const QStringList lines = patientLines(shownCase);
  if (options.patientText && !lines.isEmpty()) {
    drawCaption(painter, lines.join(QLatin1Char('\n')), Qt::AlignTop | Qt::AlignLeft, margin);
  }
  if (options.notForDiagnosticUseMark) {
    drawCaption(
        painter,
        QCoreApplication::translate("diaphane::ui::ExportAnnotation", "Not for diagnostic use"),
        Qt::AlignBottom | Qt::AlignRight, margin);
  }
  return image;
}

}  // namespace diaphane::ui
