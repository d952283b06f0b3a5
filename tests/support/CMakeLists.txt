# Helpers shared by all tests: where the shared data is, temporary folders, small phantoms.
add_library(diaphane_testsupport STATIC TestData.cpp TestData.h Mismatches.h VolumeTestHelpers.cpp
  VolumeTestHelpers.h SyntheticScenes.cpp SyntheticScenes.h BruteForceCrossings.cpp
  BruteForceCrossings.h ZlibBytes.cpp ZlibBytes.h DemoCase.cpp DemoCase.h)
target_include_directories(diaphane_testsupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_include_directories(diaphane_testsupport SYSTEM PUBLIC ${DCMTK_INCLUDE_DIRS})
target_compile_definitions(diaphane_testsupport PUBLIC
  DIAPHANE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" DIAPHANE_BUILD_DIR="${PROJECT_BINARY_DIR}")
diaphane_set_warnings(diaphane_testsupport)
target_link_libraries(diaphane_testsupport PUBLIC diaphane_core Qt6::Core Qt6::Test PRIVATE ZLIB::ZLIB)

# The render tests' harness: GL renderer + offscreen target + CPU reference, image comparison.
add_library(diaphane_rendertestsupport STATIC GlRenderHarness.cpp GlRenderHarness.h
  TestGlContext.h)
diaphane_set_warnings(diaphane_rendertestsupport)
target_link_libraries(diaphane_rendertestsupport PUBLIC diaphane_testsupport diaphane_render Qt6::Gui)
