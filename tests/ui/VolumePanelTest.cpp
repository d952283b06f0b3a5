// The Volume dock on its own: every control reports the right change of the visual state, with
// the edit ids and serials that make one drag (of a slider or a transfer function point) or the
// typing into one field a single history entry. The panel is driven through its real widgets
// (mouse on the transfer function editor, keys into the spin boxes, slider drags) and fed back
// through an undo stack, as the main window does.
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QPushButton>
#include <QSlider>
#include <QSpinBox>
#include <QUndoStack>
#include <QtTest>
#include <cmath>
#include <memory>

#include "model/Case.h"
#include "model/Volume.h"
#include "ui/EditId.h"
#include "ui/TransferFunctionEditor.h"
#include "ui/VisualStateCommand.h"
#include "ui/VolumePanel.h"

using diaphane::ColorAdjustment;
using diaphane::TransferFunction;
using diaphane::TransferFunctionPoint;
using diaphane::VisualState;
using diaphane::ui::TransferFunctionEditor;
using diaphane::ui::VolumePanel;
namespace EditId = diaphane::ui::EditId;

namespace {

struct Emission {
  VisualState state;
  QString description;
  int editId;
  int serial;
};

// Values -1000..1000 HU, so the editor's axis spans exactly that range.
diaphane::Volume syntheticVolume() {
  std::vector<std::int16_t> voxels;
  for (int value = -1000; value <= 1000; value += 125)
    voxels.push_back(static_cast<std::int16_t>(value));
  const int count = static_cast<int>(voxels.size());
  return diaphane::Volume({count, 1, 1}, glm::dmat4(1.0), std::move(voxels));
}

// The panel with what the main window puts around it: the current state and an undo stack whose
// commands show the state back.
struct Harness {
  VolumePanel panel;
  QUndoStack history;
  VisualState current;
  std::vector<Emission> emissions;
  diaphane::Volume volume = syntheticVolume();

  Harness() {
    QObject::connect(
        &panel, &VolumePanel::edited, &panel,
        [this](const VisualState& after, const QString& description, int editId, int serial) {
          emissions.push_back({after, description, editId, serial});
          history.push(new diaphane::ui::VisualStateCommand(
              description, current, after, [this](const VisualState& state) { apply(state); },
              editId, serial));
        });
    panel.setVolume(&volume);
    panel.showState(current);
    panel.resize(340, 1600);
    panel.show();
  }
  void apply(const VisualState& state) {
    current = state;
    panel.showState(state);
  }
  template <typename T>
  T* find(const char* name) {
    auto* widget = panel.findChild<T*>(QString::fromLatin1(name));
    if (widget == nullptr) qWarning("no widget %s", name);
    return widget;
  }
  [[nodiscard]] const std::vector<TransferFunctionPoint>& points() const {
    return current.transferFunction.points;
  }
};

void drag(QSlider* slider, const std::vector<int>& values) {
  slider->setSliderDown(true);
  for (const int value : values) slider->setValue(value);
  slider->setSliderDown(false);
}

void type(QAbstractSpinBox* box, const QString& text) {
  box->selectAll();
  QTest::keyClicks(box, text);
}

// HU and opacity covered by one pixel of the editor, the resolution of a mouse drag.
double huPerPixel(const TransferFunctionEditor& editor) {
  const int span = editor.positionOf(editor.highestHu(), 0.0).x() -
                   editor.positionOf(editor.lowestHu(), 0.0).x();
  return (editor.highestHu() - editor.lowestHu()) / span;
}

double alphaPerPixel(const TransferFunctionEditor& editor) {
  return 1.0 / (editor.positionOf(0.0, 0.0).y() - editor.positionOf(0.0, 1.0).y());
}

std::shared_ptr<diaphane::Mesh> boxMesh(const glm::vec3& low, const glm::vec3& high) {
  auto mesh = std::make_shared<diaphane::Mesh>();
  for (int corner = 0; corner < 8; ++corner) {
    mesh->positions.emplace_back((corner & 1) != 0 ? high.x : low.x,
                                 (corner & 2) != 0 ? high.y : low.y,
                                 (corner & 4) != 0 ? high.z : low.z);
  }
  mesh->indices = {0, 1, 3, 0, 3, 2};  // the bounds are what matters here, not closure
  mesh->computeNormals();
  return mesh;
}

}  // namespace

class VolumePanelTest : public QObject {
  Q_OBJECT
 private slots:
  void showingAStateReportsNothing() {
    Harness harness;
    QVERIFY(QTest::qWaitForWindowExposed(&harness.panel));
    VisualState other;
    other.windowing = {100.0, 900.0};
    other.colorAdjustment.hueDegrees = 30.0;
    other.roi.center = {5.0, 6.0, 7.0};
    other.transferFunction = TransferFunction::ctBone();
    harness.panel.showState(other);
    QVERIFY(harness.emissions.empty());
    QCOMPARE(harness.find<QSlider>("windowLevel")->value(), 100);
    QCOMPARE(harness.find<QSlider>("hue")->value(), 30);
    QCOMPARE(harness.find<QDoubleSpinBox>("roiCenterZ")->value(), 7.0);
    QCOMPARE(harness.find<QComboBox>("transferFunctionPresets")->currentText(),
             QStringLiteral("CT bone"));
  }

  void windowSliderDragIsOneEntryAndPresetsApply() {
    Harness harness;
    drag(harness.find<QSlider>("windowLevel"), {60, 90, 120});
    QCOMPARE(harness.current.windowing.level, 120.0);
    QCOMPARE(harness.find<QSpinBox>("windowLevelValue")->value(), 120);
    QCOMPARE(harness.history.count(), 1);
    QCOMPARE(harness.emissions.back().editId, int{EditId::kWindowLevel});
    QTest::keyClick(harness.find<QComboBox>("windowPresets"), Qt::Key_End);  // the last: Liver
    QCOMPARE(harness.current.windowing.level, 60.0);
    QCOMPARE(harness.current.windowing.width, 160.0);
    QCOMPARE(harness.emissions.back().description, QStringLiteral("Window preset Liver"));
    QCOMPARE(harness.find<QSlider>("windowWidth")->value(), 160);
  }

  void draggingATransferPointMovesItInOneEntry() {
    Harness harness;
    QVERIFY(QTest::qWaitForWindowExposed(&harness.panel));
    auto* editor = harness.find<TransferFunctionEditor>("transferFunctionEditor");
    QVERIFY(editor != nullptr);
    QCOMPARE(editor->lowestHu(), -1000.0);
    QCOMPARE(editor->highestHu(), 1000.0);
    const std::vector<TransferFunctionPoint> before = harness.points();
    QCOMPARE(before[2].hu, 40.0);  // ctSoftTissue: neighbours at -20 and 150

    QTest::mousePress(editor, Qt::LeftButton, {}, editor->pointPosition(2));
    QTest::mouseMove(editor, editor->positionOf(60.0, 0.2));
    QTest::mouseMove(editor, editor->positionOf(80.0, 0.35));
    QTest::mouseMove(editor, editor->positionOf(100.0, 0.5));
    QTest::mouseRelease(editor, Qt::LeftButton, {}, editor->positionOf(100.0, 0.5));

    QCOMPARE(harness.emissions.size(), std::size_t{3});
    for (const Emission& emission : harness.emissions) {
      QCOMPARE(emission.editId, int{EditId::kTransferPointDrag});
      QCOMPARE(emission.serial, harness.emissions.front().serial);
      QCOMPARE(emission.description, QStringLiteral("Transfer function point"));
    }
    QCOMPARE(harness.history.count(), 1);
    const TransferFunctionPoint& moved = harness.points()[2];
    QVERIFY2(std::abs(moved.hu - 100.0) <= huPerPixel(*editor),
             qPrintable(QString::number(moved.hu)));
    QCOMPARE(moved.hu, std::round(moved.hu));  // whole HU
    QVERIFY2(std::abs(static_cast<double>(moved.rgba.a) - 0.5) <= alphaPerPixel(*editor),
             qPrintable(QString::number(moved.rgba.a)));
    QCOMPARE(glm::vec3(moved.rgba), glm::vec3(before[2].rgba));  // the colour stays
    for (const std::size_t other : {0U, 1U, 3U, 4U, 5U})
      QVERIFY(harness.points()[other] == before[other]);
    QCOMPARE(editor->pointPosition(2), editor->positionOf(moved.hu, moved.rgba.a));

    // A second drag is a second entry; it cannot pass the next point nor leave 0..1.
    const int firstSerial = harness.emissions.back().serial;
    QTest::mousePress(editor, Qt::LeftButton, {}, editor->pointPosition(2));
    QTest::mouseMove(editor, editor->positionOf(900.0, 1.5));
    QTest::mouseRelease(editor, Qt::LeftButton, {}, editor->positionOf(900.0, 1.5));
    QCOMPARE(harness.points()[2].hu, 150.0);
    QCOMPARE(harness.points()[2].rgba.a, 1.0F);
    QVERIFY(harness.emissions.back().serial != firstSerial);
    QCOMPARE(harness.history.count(), 2);
    QTest::mousePress(editor, Qt::LeftButton, {}, editor->pointPosition(0));
    QTest::mouseMove(editor, editor->positionOf(-5000.0, -1.0));
    QTest::mouseRelease(editor, Qt::LeftButton, {}, editor->positionOf(-5000.0, -1.0));
    QCOMPARE(harness.points()[0].hu, -1000.0);
    QCOMPARE(harness.points()[0].rgba.a, 0.0F);
    QCOMPARE(harness.find<QComboBox>("transferFunctionPresets")->currentIndex(), 0);  // Custom

    harness.history.undo();
    harness.history.undo();
    harness.history.undo();
    QVERIFY(harness.points() == before);
    QCOMPARE(editor->transferFunction().points.size(), before.size());
    QVERIFY(editor->transferFunction().points == before);
  }

  void clickingAddsAPointAndRemovingKeepsTwo() {
    Harness harness;
    QVERIFY(QTest::qWaitForWindowExposed(&harness.panel));
    auto* editor = harness.find<TransferFunctionEditor>("transferFunctionEditor");
    const std::vector<TransferFunctionPoint> before = harness.points();

    QTest::mouseClick(editor, Qt::LeftButton, {}, editor->positionOf(600.0, 0.6));
    QCOMPARE(harness.points().size(), before.size() + 1);
    const TransferFunctionPoint& added = harness.points()[5];  // between 300 and 1000 HU
    QVERIFY(std::abs(added.hu - 600.0) <= huPerPixel(*editor));
    QVERIFY(std::abs(static_cast<double>(added.rgba.a) - 0.6) <= alphaPerPixel(*editor));
    const auto t = static_cast<float>((added.hu - 300.0) / 700.0);
    QCOMPARE(added.rgba.g, 0.95F + (1.0F - 0.95F) * t);  // interpolated from its neighbours
    QCOMPARE(added.rgba.b, 0.85F + (1.0F - 0.85F) * t);
    QCOMPARE(harness.emissions.back().editId, int{EditId::kNone});
    QCOMPARE(editor->selectedPoint(), 5);

    QTest::mouseClick(editor, Qt::RightButton, {}, editor->pointPosition(5));
    QVERIFY(harness.points() == before);

    QTest::mouseClick(editor, Qt::LeftButton, {},
                      editor->pointPosition(1));  // selects, moves nothing
    QVERIFY(harness.points() == before);
    QTest::keyClick(editor, Qt::Key_Delete);
    QCOMPARE(harness.points().size(), before.size() - 1);
    QCOMPARE(harness.points()[1].hu, 40.0);
    QCOMPARE(harness.history.count(), 3);

    VisualState two = harness.current;
    two.transferFunction.points = {before.front(), before.back()};
    harness.apply(two);
    const std::size_t emitted = harness.emissions.size();
    QTest::mouseClick(editor, Qt::RightButton, {}, editor->pointPosition(0));
    QCOMPARE(harness.points().size(), std::size_t{2});
    QCOMPARE(harness.emissions.size(), emitted);
  }

  void recolouringAPointKeepsItsOpacity() {
    Harness harness;
    auto* editor = harness.find<TransferFunctionEditor>("transferFunctionEditor");
    const float alpha = harness.points()[3].rgba.a;
    editor->setPointColor(3, QColor(0, 255, 0));
    QCOMPARE(harness.points()[3].rgba, glm::vec4(0.0F, 1.0F, 0.0F, alpha));
    QCOMPARE(harness.emissions.back().editId, int{EditId::kTransferPointColor});
    QCOMPARE(harness.emissions.back().description,
             QStringLiteral("Transfer function point colour"));
  }

  void presetsAndTheSwitch() {
    Harness harness;
    auto* presets = harness.find<QComboBox>("transferFunctionPresets");
    QCOMPARE(presets->count(), 6);
    presets->setCurrentIndex(presets->findText(QStringLiteral("CT bone")));
    QVERIFY(harness.points() == TransferFunction::ctBone().points);
    presets->setCurrentIndex(presets->findText(QStringLiteral("CT vessels (contrast)")));
    QVERIFY(harness.points() == TransferFunction::ctVessels().points);
    presets->setCurrentIndex(presets->findText(QStringLiteral("CT lung")));
    QVERIFY(harness.points() == TransferFunction::ctLung().points);
    presets->setCurrentIndex(presets->findText(QStringLiteral("MR default")));
    QVERIFY(harness.points() == TransferFunction::mrDefault().points);
    QCOMPARE(harness.emissions.back().description,
             QStringLiteral("Transfer function preset MR default"));
    QCOMPARE(harness.history.count(), 4);

    auto* enabled = harness.find<QCheckBox>("transferFunctionEnabled");
    auto* editor = harness.find<TransferFunctionEditor>("transferFunctionEditor");
    auto* grey = harness.find<QSlider>("greyscaleOpacity");
    QVERIFY(enabled->isChecked() && editor->isEnabled() && !grey->isEnabled());
    enabled->click();
    QVERIFY(!harness.current.transferFunction.enabled);
    QVERIFY(!editor->isEnabled() && grey->isEnabled());
    drag(grey, {10, 20, 30});
    QCOMPARE(harness.current.transferFunction.greyscaleOpacity, 0.3F);
    QCOMPARE(harness.find<QDoubleSpinBox>("greyscaleOpacityValue")->value(), 0.3);
    QCOMPARE(harness.emissions.back().editId, int{EditId::kGreyscaleOpacity});
    QCOMPARE(harness.history.count(), 6);  // the switch, then one entry for the drag
    // Picking a preset while off switches the function back on.
    presets->setCurrentIndex(presets->findText(QStringLiteral("CT soft tissue")));
    QVERIFY(harness.current.transferFunction.enabled);
    QVERIFY(harness.points() == TransferFunction::ctSoftTissue().points);
    QCOMPARE(harness.current.transferFunction.greyscaleOpacity, 0.3F);
  }

  void eachColourSliderChangesItsField_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<int>("value");
    QTest::addColumn<int>("editId");
    QTest::addColumn<double>("hue");
    QTest::addColumn<double>("saturation");
    QTest::addColumn<double>("brightness");
    QTest::addColumn<double>("contrast");
    QTest::newRow("hue") << "hue" << 90 << int{EditId::kHue} << 90.0 << 1.0 << 0.0 << 1.0;
    QTest::newRow("saturation") << "saturation" << 150 << int{EditId::kSaturation} << 0.0 << 1.5
                                << 0.0 << 1.0;
    QTest::newRow("brightness") << "brightness" << -25 << int{EditId::kBrightness} << 0.0 << 1.0
                                << -0.25 << 1.0;
    QTest::newRow("contrast") << "contrast" << 200 << int{EditId::kContrast} << 0.0 << 1.0 << 0.0
                              << 2.0;
  }
  void eachColourSliderChangesItsField() {
    QFETCH(QString, name);
    QFETCH(int, value);
    QFETCH(int, editId);
    Harness harness;
    auto* slider = harness.panel.findChild<QSlider*>(name);
    QVERIFY(slider != nullptr);
    drag(slider, {value / 5, value / 2, value});
    const ColorAdjustment& color = harness.current.colorAdjustment;
    QTEST(color.hueDegrees, "hue");
    QTEST(color.saturation, "saturation");
    QTEST(color.brightness, "brightness");
    QTEST(color.contrast, "contrast");
    QCOMPARE(harness.history.count(), 1);
    QCOMPARE(harness.emissions.size(), std::size_t{3});
    QCOMPARE(harness.emissions.back().editId, editId);
    auto* box = harness.panel.findChild<QDoubleSpinBox*>(name + QStringLiteral("Value"));
    QVERIFY(box != nullptr);
    const double scale = name == QStringLiteral("hue") ? 1.0 : 100.0;  // slider steps per unit
    QCOMPARE(box->value(), value / scale);
  }

  void typingAColourValueAndReset() {
    Harness harness;
    auto* hueBox = harness.find<QDoubleSpinBox>("hueValue");
    type(hueBox, QStringLiteral("45"));
    QCOMPARE(harness.current.colorAdjustment.hueDegrees, 45.0);
    QCOMPARE(harness.find<QSlider>("hue")->value(), 45);
    QCOMPARE(harness.history.count(), 1);  // "4" then "45": one entry
    drag(harness.find<QSlider>("contrast"), {250});
    QCOMPARE(harness.current.colorAdjustment.contrast, 2.5);
    auto* reset = harness.find<QPushButton>("resetColor");
    QVERIFY(reset->isEnabled());
    reset->click();
    QVERIFY(harness.current.colorAdjustment.isIdentity());
    QCOMPARE(harness.find<QSlider>("hue")->value(), 0);
    QCOMPARE(harness.find<QSlider>("contrast")->value(), 100);
    QCOMPARE(harness.find<QDoubleSpinBox>("saturationValue")->value(), 1.0);
    QVERIFY(!reset->isEnabled());
    QCOMPARE(harness.history.count(), 3);
  }

  void roiFieldsChangeCentreSizeAndRotation() {
    Harness harness;
    harness.find<QCheckBox>("roiEnabled")->click();
    QVERIFY(harness.current.roi.enabled);
    harness.find<QComboBox>("roiShape")->setCurrentIndex(1);
    QCOMPARE(harness.current.roi.shape, diaphane::RoiShape::Sphere);
    harness.find<QCheckBox>("roiClipMeshes")->click();
    QVERIFY(harness.current.roi.clipMeshes);
    QCOMPARE(harness.history.count(), 3);

    type(harness.find<QDoubleSpinBox>("roiCenterX"), QStringLiteral("12"));
    QCOMPARE(harness.history.count(), 4);  // "1" and "12" are one entry
    type(harness.find<QDoubleSpinBox>("roiSizeY"), QStringLiteral("30"));
    type(harness.find<QDoubleSpinBox>("roiRotationZ"), QStringLiteral("-45"));
    const diaphane::RegionOfInterest& roi = harness.current.roi;
    QCOMPARE(roi.center, glm::dvec3(12.0, 0.0, 0.0));
    QCOMPARE(roi.halfSize, glm::dvec3(50.0, 15.0, 50.0));
    QCOMPARE(roi.rotationDegrees, glm::dvec3(0.0, 0.0, -45.0));
    QCOMPARE(harness.find<QDoubleSpinBox>("roiSizeY")->value(), 30.0);
    QCOMPARE(harness.find<QDoubleSpinBox>("roiSizeX")->value(), 100.0);  // full size of 2 * 50
    QCOMPARE(harness.history.count(), 6);
    for (const Emission& emission : harness.emissions) {
      if (emission.description.startsWith(QStringLiteral("ROI c")))
        QCOMPARE(emission.editId, int{EditId::kRoiField});
    }
    QCOMPARE(harness.emissions.back().description, QStringLiteral("ROI rotation"));
    // Back to the first field: a new entry, not merged into its earlier typing.
    type(harness.find<QDoubleSpinBox>("roiCenterX"), QStringLiteral("7"));
    QCOMPARE(harness.history.count(), 7);
    QCOMPARE(harness.current.roi.center.x, 7.0);
  }

  void fittingToASegmentTakesItsBounds() {
    Harness harness;
    diaphane::Case shown;
    diaphane::Segment segment;
    segment.name = "Liver";
    segment.mesh = boxMesh({10.0F, 20.0F, 30.0F}, {50.0F, 60.0F, 90.0F});
    shown.segments.push_back(segment);
    diaphane::Segment other;
    other.name = "Kidney";
    other.mesh = boxMesh({-5.0F, -5.0F, -5.0F}, {5.0F, 5.0F, 5.0F});
    shown.segments.push_back(other);
    harness.panel.setSegments(&shown);
    auto* segments = harness.find<QComboBox>("roiSegment");
    QCOMPARE(segments->count(), 2);
    QCOMPARE(segments->itemText(0), QStringLiteral("Liver"));
    VisualState rotated = harness.current;
    rotated.roi.rotationDegrees = {10.0, 20.0, 30.0};
    harness.apply(rotated);
    harness.panel.setSelectedSegment(1);
    harness.panel.setSelectedSegment(0);
    QVERIFY(harness.emissions.empty());

    harness.find<QPushButton>("roiFitToSegment")->click();
    const diaphane::RegionOfInterest& roi = harness.current.roi;
    QCOMPARE(roi.center, glm::dvec3(30.0, 40.0, 60.0));
    QCOMPARE(roi.halfSize, glm::dvec3(22.0, 22.0, 32.0));  // half the extent plus 2 mm
    QCOMPARE(roi.rotationDegrees, glm::dvec3(0.0));
    QVERIFY(roi.enabled);
    QCOMPARE(harness.history.count(), 1);
    QCOMPARE(harness.find<QDoubleSpinBox>("roiSizeZ")->value(), 64.0);
    QVERIFY(harness.find<QCheckBox>("roiEnabled")->isChecked());

    harness.panel.fitRoiToSegment(1);
    QCOMPARE(harness.current.roi.center, glm::dvec3(0.0));
    QCOMPARE(harness.current.roi.halfSize, glm::dvec3(7.0));
    harness.history.undo();
    QCOMPARE(harness.current.roi.center, glm::dvec3(30.0, 40.0, 60.0));

    harness.panel.setSegments(nullptr);
    QCOMPARE(segments->count(), 0);
    QVERIFY(!harness.find<QPushButton>("roiFitToSegment")->isEnabled());
  }
};

QTEST_MAIN(VolumePanelTest)
#include "VolumePanelTest.moc"
