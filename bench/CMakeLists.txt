# Benchmarks: timing programs run by hand, never by ctest. They may use Qt (timers, processes)
# and are the only place where VTK rendering may be linked, as a baseline to beat.

# diaphane-bench-dicom: DicomSeriesReader against the dcm2niix command on the same series.
add_executable(diaphane_bench_dicom DicomLoadBenchmark.cpp)
set_target_properties(diaphane_bench_dicom PROPERTIES OUTPUT_NAME diaphane-bench-dicom)
diaphane_set_warnings(diaphane_bench_dicom)
target_link_libraries(diaphane_bench_dicom PRIVATE diaphane_core Qt6::Core)
target_compile_definitions(diaphane_bench_dicom PRIVATE
  DIAPHANE_SHARED_DATA_DEFAULT="${DIAPHANE_SHARED_DATA}")

# diaphane-bench-render: frame times per mode on the demo case, and run time against error of
# the corrected and the paper's resolve against the CPU reference. Needs a GL 4.5 context (X).
# Shared by the render benchmarks: interleaved GL frame timing.
add_library(diaphane_benchsupport STATIC GlFrameTimer.cpp GlFrameTimer.h InterleavedPeer.h
  TimingSummary.cpp TimingSummary.h BenchCommandLine.cpp BenchCommandLine.h UsageError.h)
diaphane_set_warnings(diaphane_benchsupport)
target_include_directories(diaphane_benchsupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(diaphane_benchsupport PUBLIC diaphane_render Qt6::Gui)

add_executable(diaphane_bench_render RenderBenchmark.cpp OccupancyScaling.cpp OccupancyScaling.h
               MeshDetailTable.cpp MeshDetailTable.h FetchRate.cpp FetchRate.h
               RaySampleCount.cpp RaySampleCount.h)
set_target_properties(diaphane_bench_render PROPERTIES OUTPUT_NAME diaphane-bench-render)
diaphane_set_warnings(diaphane_bench_render)
target_link_libraries(diaphane_bench_render PRIVATE diaphane_benchsupport)
target_compile_definitions(diaphane_bench_render PRIVATE
  DIAPHANE_DEMO_CASE_DEFAULT="${PROJECT_SOURCE_DIR}/data/demo/demo.diaphane.json")

# diaphane_vtk_peer: VtkPeerRenderer, the benchmarks' VTK peer (GPU ray caster with dual depth
# peeling), behind a pimpl so that its callers need no VTK headers. The autoinit registers the
# OpenGL2 implementations of VTK's rendering classes (the factory overrides) in this library.
add_library(diaphane_vtk_peer STATIC VtkPeerRenderer.cpp VtkPeerRenderer.h PeerFrame.h)
target_include_directories(diaphane_vtk_peer PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
diaphane_set_warnings(diaphane_vtk_peer)
target_link_libraries(diaphane_vtk_peer
  PUBLIC diaphane_core
  PRIVATE VTK::RenderingVolumeOpenGL2 VTK::RenderingOpenGL2 VTK::RenderingVolume
          VTK::RenderingCore VTK::CommonDataModel VTK::CommonCore VTK::CommonSystem)
vtk_module_autoinit(TARGETS diaphane_vtk_peer
  MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)

# diaphane-bench-vtk-check: the VTK peer against the CPU fine reference on the demo case (hybrid,
# meshes only, volume only), with its frame times. Needs X (GLX).
add_executable(diaphane_bench_vtk_check VtkPeerCheck.cpp)
set_target_properties(diaphane_bench_vtk_check PROPERTIES OUTPUT_NAME diaphane-bench-vtk-check)
diaphane_set_warnings(diaphane_bench_vtk_check)
target_link_libraries(diaphane_bench_vtk_check PRIVATE diaphane_vtk_peer diaphane_benchsupport Qt6::Gui)
target_compile_definitions(diaphane_bench_vtk_check PRIVATE
  DIAPHANE_DEMO_CASE_DEFAULT="${PROJECT_SOURCE_DIR}/data/demo/demo.diaphane.json")

# diaphane-bench: run time against error on every scene (demo, Philips with nested meshes, the
# paper's sizes, the analytic scenes), ours and the paper's variant against VTK's depth peeling,
# interleaved frame by frame and repeated, with results.json / CSV / Markdown and a plot per scene. The analytic scenes come from the
# tests' SyntheticScenes, so that the benchmark measures exactly what the tests check.
add_executable(diaphane_bench Benchmark.cpp BenchScene.h BenchRecord.h SceneLibrary.cpp SceneLibrary.h
  ReferenceSample.cpp ReferenceSample.h ResultWriter.cpp ResultWriter.h ErrorTimePlot.cpp ErrorTimePlot.h
  GoalSummary.cpp GoalSummary.h PeerRatio.cpp PeerRatio.h VtkInterleavedPeer.cpp
  VtkInterleavedPeer.h)
set_target_properties(diaphane_bench PROPERTIES OUTPUT_NAME diaphane-bench)
diaphane_set_warnings(diaphane_bench)
target_link_libraries(diaphane_bench PRIVATE diaphane_benchsupport diaphane_vtk_peer diaphane_testsupport
  nlohmann_json::nlohmann_json Qt6::Gui)
target_compile_definitions(diaphane_bench PRIVATE
  DIAPHANE_DEMO_CASE_DEFAULT="${PROJECT_SOURCE_DIR}/data/demo/demo.diaphane.json"
  DIAPHANE_SHARED_DATA_DEFAULT="${DIAPHANE_SHARED_DATA}")

# diaphane-bench-ui: scripted orbit and window-slider drags through the real widgets of the
# workstation: frames per second, input delay, the longest GUI stall, the time to the
# full-quality frame. Needs X.
add_executable(diaphane_bench_ui UiBenchmark.cpp UiDragRecorder.cpp UiDragRecorder.h SkullCase.cpp
  SkullCase.h)
set_target_properties(diaphane_bench_ui PROPERTIES OUTPUT_NAME diaphane-bench-ui AUTOMOC ON)
diaphane_set_warnings(diaphane_bench_ui)
target_link_libraries(diaphane_bench_ui PRIVATE diaphane_ui diaphane_benchsupport
  nlohmann_json::nlohmann_json Qt6::Widgets Qt6::Test)
target_compile_definitions(diaphane_bench_ui PRIVATE
  DIAPHANE_DEMO_CASE_DEFAULT="${PROJECT_SOURCE_DIR}/data/demo/demo.diaphane.json"
  DIAPHANE_SHARED_DATA_DEFAULT="${DIAPHANE_SHARED_DATA}")
