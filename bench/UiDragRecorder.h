#pragma once
// What one scripted drag in the workstation cost the user: the frames the 3D view showed while
// it lasted, the delay from each input to the first frame that showed it, the longest time the
// GUI thread did not turn its event loop, and the time from the end of the drag to the
// full-quality frame.
#include <QObject>
#include <QTimer>
#include <string>
#include <vector>

namespace diaphane::ui {
class RenderView;
}

namespace diaphane::bench {

struct UiDragResult {
  std::string caseName;
  std::string drag;  // "orbit" or "window"
  double dragMs = 0.0;
  int inputs = 0;
  int framesDuringDrag = 0;
  double fpsDuringDrag = 0.0;
  double p50InputDelayMs = 0.0;
  double p95InputDelayMs = 0.0;
  double longestStallMs = 0.0;
  double convergedMs = 0.0;  // from the last input to the full-quality frame
  double fullFrameMs = 0.0;  // one uninterrupted full-quality render of the view, for scale
};

class UiDragRecorder : public QObject {
  Q_OBJECT
 public:
  explicit UiDragRecorder(ui::RenderView& view);

  void start();
  void input();  // call as each input event is sent, before it is handled
  void endDrag();
  // Waits (turning the event loop) for the full-quality frame; false on a timeout.
  bool waitForConvergence(int timeoutMs);
  [[nodiscard]] UiDragResult result() const;

 private:
  void tick();
  void frameShown(double inputsAtMs);

  ui::RenderView& view_;
  QTimer ticker_;  // a precise 1 ms timer: the gaps between its ticks are the GUI's stalls
  double lastTickMs_ = 0.0;
  double longestStallMs_ = 0.0;
  double startMs_ = 0.0;
  double dragEndMs_ = 0.0;
  double convergedAtMs_ = 0.0;
  std::vector<double> inputsAtMs_;
  struct Shown {
    double inputsAtMs;
    double shownAtMs;
  };
  std::vector<Shown> frames_;
};

}  // namespace diaphane::bench
