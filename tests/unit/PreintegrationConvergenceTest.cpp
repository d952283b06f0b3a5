// Pre-integration against the midpoint rule on a closed form: parallel rays along a volume whose
// HU rises linearly (10 HU per mm) through a narrow transfer-function tent (alpha 0.6 at 0 HU,
// 0 at +-6 HU, white). Along such a ray the optical depth is
//   D = 2 (w / a) (a + (1 - a) ln(1 - a)) / (g unit),
// the integral of -ln(1 - alpha(HU)) over the tent divided by the HU slope g, and the pixel is
// 1 - exp(-D) on a black background. The CPU reference renders both rules with jitter at steps
// from 2 mm (20 HU per piece, more than the tent is wide) down to 0.125 mm.
//
// Stated: pre-integration within 1 LSB RMSE of the closed form at every step (measured 0.3 to
// 0.5: the table's 1.6 HU cells on a tent 12 HU wide), and at 2 and 1 mm at least as close as
// the midpoint rule at a quarter of the step (measured: 0.3 against 6.1, 0.5 against 2.4).
#include <QtTest>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "SyntheticScenes.h"
#include "reference/ReferenceRenderer.h"

using namespace diaphane;

namespace {

constexpr float kPeakAlpha = 0.6F;
constexpr double kHalfWidthHu = 6.0;
constexpr double kHuPerMm = 10.0;
constexpr glm::ivec2 kSize{24, 24};

double closedFormAlpha() {
  const double a = kPeakAlpha;
  const double depth = 2.0 * (kHalfWidthHu / a) * (a + (1.0 - a) * std::log(1.0 - a)) / kHuPerMm;
  return 1.0 - std::exp(-depth);
}

// RMSE in 8-bit steps of the image against the closed form; parallel rays along +y.
double rmseLsb(const Case& scene, double stepMm, bool preintegrated) {
  const reference::ReferenceRenderer renderer(scene);
  const glm::dmat4 view =
      glm::lookAt(glm::dvec3(0.0, -100.0, 0.0), glm::dvec3(0.0), glm::dvec3(0.0, 0.0, 1.0));
  const glm::dmat4 projection = glm::ortho(-25.0, 25.0, -25.0, 25.0, 1.0, 300.0);
  reference::ReferenceSettings settings;
  settings.stepMm = stepMm;
  settings.jitter = true;
  settings.preintegrated = preintegrated;
  const reference::ReferenceImage image =
      renderer.render(scene.visualState, view, projection, kSize, settings);
  const double expected = closedFormAlpha();
  double sum = 0.0;
  for (const glm::dvec3& color : image.color) {
    for (int c = 0; c < 3; ++c) sum += (color[c] - expected) * (color[c] - expected);
  }
  return 255.0 * std::sqrt(sum / (3.0 * static_cast<double>(image.color.size())));
}

}  // namespace

class PreintegrationConvergenceTest : public QObject {
  Q_OBJECT
 private slots:
  void preintegrationConvergesFasterThanTheMidpointRule() {
    const Case scene = test::linearRamp(kPeakAlpha, kHalfWidthHu);
    qInfo("closed form: alpha %.6f", closedFormAlpha());
    for (const double step : {2.0, 1.0, 0.5}) {
      const double preintegrated = rmseLsb(scene, step, true);
      const double midpoint = rmseLsb(scene, step, false);
      const double midpointQuarter = rmseLsb(scene, step / 4.0, false);
      qInfo(
          "step %.3f mm: pre-integrated %.4f LSB, midpoint %.4f LSB, midpoint at a quarter "
          "step %.4f LSB",
          step, preintegrated, midpoint, midpointQuarter);
      QVERIFY2(preintegrated <= 1.0,
               qPrintable(QString("step %1: %2 LSB").arg(step).arg(preintegrated)));
      QVERIFY2(step < 1.0 || preintegrated <= midpointQuarter,
               qPrintable(QString("step %1: pre-integrated %2 LSB, midpoint at a quarter step %3")
                              .arg(step)
                              .arg(preintegrated)
                              .arg(midpointQuarter)));
    }
  }
};

QTEST_MAIN(PreintegrationConvergenceTest)
#include "PreintegrationConvergenceTest.moc"
