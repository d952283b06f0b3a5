cmake_minimum_required(VERSION 3.25)
# C is enabled because Debian's VTK 9.1 config needs it (its MPI target).
project(diaphane VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Clinical workstation: exact hybrid OIT mesh + volume rendering")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(DIAPHANE_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" ON)
option(DIAPHANE_BUILD_TESTS "Build the test suite" ON)
option(DIAPHANE_BUILD_BENCH "Build the benchmarks" ON)
option(DIAPHANE_FUZZ "Build only core and the libFuzzer targets of fuzz/ (clang-14, ASan, UBSan)" OFF)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(DiaphaneWarnings)
include(DiaphaneSanitizers)
include(DiaphaneDependencies)

# The optional OpenXR headset session (xr/): on wherever Debian's libopenxr-dev is installed.
find_package(OpenXR QUIET)
find_package(OpenGL QUIET COMPONENTS GLX)
find_package(X11 QUIET)
if(OpenXR_FOUND AND TARGET OpenGL::GLX AND TARGET X11::X11)
  set(_openxr_default ON)
else()
  set(_openxr_default OFF)
endif()
option(DIAPHANE_WITH_OPENXR "Build the OpenXR headset session (needs libopenxr-dev)" ${_openxr_default})
if(DIAPHANE_WITH_OPENXR AND NOT (OpenXR_FOUND AND TARGET OpenGL::GLX AND TARGET X11::X11))
  message(FATAL_ERROR "DIAPHANE_WITH_OPENXR needs libopenxr-dev, GLX and Xlib (scripts/install-deps.sh)")
endif()

# Where the shared real data lives for tests and benchmarks (beside the repository).
set(DIAPHANE_SHARED_DATA "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder holding the shared real data sets")

add_subdirectory(core)
if(DIAPHANE_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()
add_subdirectory(shaders)
add_subdirectory(render)
if(DIAPHANE_WITH_OPENXR)
  add_subdirectory(xr)
endif()
add_subdirectory(ui)
add_subdirectory(app)
add_subdirectory(packaging)

if(DIAPHANE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DIAPHANE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
