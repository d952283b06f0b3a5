#pragma once
// The test double of an OpenXR runtime (TestXrRuntime.cpp, a test library selected through
// XR_RUNTIME_JSON, never shipped): what a test sets before a session, and what the runtime saw.
// The test reaches the same instance of this state that the loader's copy of the runtime uses
// through diaphaneTestXrRuntimeControl(), found with dlopen/dlsym on the runtime's library.
#include <openxr/openxr.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

struct TestXrSubmittedView {
  XrPosef pose{};
  XrFovf fov{};
  std::int32_t width = 0;
  std::int32_t height = 0;
  std::vector<std::uint8_t> rgbaTopDown;  // the swapchain image the view named, as submitted
};

// One controller of the test headset: its pose (grip and aim alike) in LOCAL space and its
// three inputs as the runtime's bindings name them (squeeze, trigger or select, and a face or
// menu button).
struct TestXrHand {
  bool tracked = false;
  XrPosef pose{{0.0F, 0.0F, 0.0F, 1.0F}, {0.0F, 1.4F, -0.4F}};
  bool squeeze = false;
  bool trigger = false;
  bool button = false;
};

struct TestXrRuntimeControl {
  // --- set by the test ---
  bool noHeadset = false;  // xrGetSystem answers XR_ERROR_FORM_FACTOR_UNAVAILABLE
  XrPosef head{{0.0F, 0.0F, 0.0F, 1.0F}, {0.0F, 1.6F, 0.0F}};  // in LOCAL space
  float eyeSeparationMetres = 0.064F;
  std::array<XrFovf, 2> fov{{{-0.70F, 0.60F, 0.65F, -0.72F}, {-0.60F, 0.70F, 0.65F, -0.72F}}};
  std::uint32_t eyeWidth = 96;
  std::uint32_t eyeHeight = 80;
  std::int64_t displayPeriodNanoseconds = 11'111'111;  // 90 Hz
  // The controllers connected, and the interaction profile they are (bindings suggested for
  // other profiles do not reach them).
  std::array<TestXrHand, 2> hands{};
  std::string controllerProfile = "/interaction_profiles/oculus/touch_controller";
  // --- seen by the runtime ---
  int framesSubmitted = 0;
  std::vector<TestXrSubmittedView> lastViews;
  std::vector<std::string> violations;  // calls the OpenXR specification does not allow
  std::string applicationName;
  std::vector<std::string> suggestedProfiles;

  void reset() { *this = TestXrRuntimeControl{}; }
};

extern "C" TestXrRuntimeControl* diaphaneTestXrRuntimeControl();
