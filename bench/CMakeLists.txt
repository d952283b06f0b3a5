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
add_executable(diaphane_bench_render RenderBenchmark.cpp)
set_target_properties(diaphane_bench_render PROPERTIES OUTPUT_NAME diaphane-bench-render)
diaphane_set_warnings(diaphane_bench_render)
target_link_libraries(diaphane_bench_render PRIVATE diaphane_render Qt6::Gui)
target_compile_definitions(diaphane_bench_render PRIVATE
  DIAPHANE_DEMO_CASE_DEFAULT="${PROJECT_SOURCE_DIR}/data/demo/demo.diaphane.json")
