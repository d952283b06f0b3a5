#include "ErrorTimePlot.h"

#include <QImage>
#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <map>

namespace diaphane::bench {
namespace {

constexpr int kWidth = 900;
constexpr int kHeight = 560;
const QRectF kPlot(80.0, 40.0, 600.0, 440.0);

struct Axis {
  double low = 0.0;  // log10
  double high = 1.0;
  [[nodiscard]] double at(double value, double from, double to) const {
    return from + (std::log10(value) - low) / (high - low) * (to - from);
  }
};

Axis axisOver(double smallest, double largest) {
  Axis axis{std::floor(std::log10(smallest)), std::ceil(std::log10(largest))};
  if (axis.high <= axis.low) axis.high = axis.low + 1.0;
  return axis;
}

QColor methodColor(const std::string& method) {
  if (method == "diaphane") return {30, 110, 200};
  if (method == "paper") return {200, 80, 40};
  if (method == "preintegrated") return {210, 150, 0};
  if (method == "diaphane-lod") return {0, 170, 190};
  if (method == "vtk-ddp-4") return {60, 160, 60};
  return {130, 60, 170};
}

void drawAxes(QPainter& painter, const Axis& time, const Axis& error) {
  for (double e = time.low; e <= time.high; e += 1.0) {
    const double x = time.at(std::pow(10.0, e), kPlot.left(), kPlot.right());
    painter.setPen(QColor(210, 210, 210));
    painter.drawLine(QPointF(x, kPlot.top()), QPointF(x, kPlot.bottom()));
    painter.setPen(QColor(60, 60, 60));
    painter.drawText(QPointF(x - 14.0, kPlot.bottom() + 18.0), QString::number(std::pow(10.0, e)));
  }
  for (double e = error.low; e <= error.high; e += 1.0) {
    const double y = error.at(std::pow(10.0, e), kPlot.bottom(), kPlot.top());
    painter.setPen(QColor(210, 210, 210));
    painter.drawLine(QPointF(kPlot.left(), y), QPointF(kPlot.right(), y));
    painter.setPen(QColor(60, 60, 60));
    painter.drawText(QPointF(kPlot.left() - 50.0, y + 4.0), QString::number(std::pow(10.0, e)));
  }
  painter.setPen(Qt::black);
  painter.drawRect(kPlot);
  painter.drawText(QPointF(kPlot.center().x() - 60.0, kPlot.bottom() + 40.0),
                   QStringLiteral("frame time (ms, log)"));
  painter.save();
  painter.translate(22.0, kPlot.center().y() + 60.0);
  painter.rotate(-90.0);
  painter.drawText(QPointF(0.0, 0.0), QStringLiteral("RMSE vs fine reference (LSB, log)"));
  painter.restore();
}

}  // namespace

bool ErrorTimePlot::write(const std::string& path, const std::string& scene,
                          const std::vector<BenchRecord>& records) {
  std::map<std::string, std::vector<const BenchRecord*>> curves;  // method @ size
  double fastest = 1e300, slowest = 0.0, best = 1e300, worst = 0.0;
  for (const BenchRecord& r : records) {
    if (r.scene != scene || r.medianMs <= 0.0) continue;
    const double error = std::max(r.rmseLsb, 0.01);  // identical images sit on the floor
    fastest = std::min(fastest, r.medianMs);
    slowest = std::max(slowest, r.medianMs);
    best = std::min(best, error);
    worst = std::max(worst, error);
    curves[r.method + " " + std::to_string(r.width) + "×" + std::to_string(r.height)].push_back(&r);
  }
  if (curves.empty()) return false;
  QImage image(kWidth, kHeight, QImage::Format_RGB32);
  image.fill(Qt::white);
  QPainter painter(&image);
  painter.setRenderHint(QPainter::Antialiasing);
  const Axis time = axisOver(fastest, slowest);
  const Axis error = axisOver(best, worst);
  drawAxes(painter, time, error);
  painter.drawText(QPointF(kPlot.left(), 24.0),
                   QString::fromStdString("Error against time: " + scene));
  double legendY = kPlot.top() + 10.0;
  for (auto& [label, points] : curves) {
    std::sort(points.begin(), points.end(),
              [](const BenchRecord* a, const BenchRecord* b) { return a->stepMm > b->stepMm; });
    const QColor color = methodColor(points.front()->method);
    QPainterPath line;
    for (const BenchRecord* r : points) {
      const QPointF at(time.at(r->medianMs, kPlot.left(), kPlot.right()),
                       error.at(std::max(r->rmseLsb, 0.01), kPlot.bottom(), kPlot.top()));
      if (line.elementCount() == 0)
        line.moveTo(at);
      else
        line.lineTo(at);
      painter.setBrush(color);
      painter.setPen(Qt::NoPen);
      painter.drawEllipse(at, 3.5, 3.5);
    }
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(color, points.front()->width >= 1280  ? 2.5
                               : points.front()->width >= 640 ? 1.8
                                                              : 1.2));
    painter.drawPath(line);
    painter.drawLine(QPointF(kPlot.right() + 16.0, legendY),
                     QPointF(kPlot.right() + 40.0, legendY));
    painter.setPen(Qt::black);
    painter.drawText(QPointF(kPlot.right() + 46.0, legendY + 4.0), QString::fromStdString(label));
    legendY += 18.0;
  }
  painter.end();
  return image.save(QString::fromStdString(path), "PNG");
}

}  // namespace diaphane::bench
