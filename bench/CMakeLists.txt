# Benchmarks: timing programs run by hand, never by ctest. They may use Qt (timers, processes)
# and are the only place where VTK rendering may be linked, as a baseline to beat.

# diaphane-bench-dicom: DicomSeriesReader against the dcm2niix command on the same series.
add_executable(diaphane_bench_dicom DicomLoadBenchmark.cpp)
set_target_properties(diaphane_bench_dicom PROPERTIES OUTPUT_NAME diaphane-bench-dicom)
diaphane_set_warnings(diaphane_bench_dicom)
target_link_libraries(diaphane_bench_dicom PRIVATE diaphane_core Qt6::Core)
target_compile_definitions(diaphane_bench_dicom PRIVATE
  DIAPHANE_SHARED_DATA_DEFAULT="${DIAPHANE_SHARED_DATA}")
