# libFuzzer targets for the readers of core/io (configure with -DDIAPHANE_FUZZ=ON and clang-14;
# see docs/fuzzing.md). Only core and these targets are built: no Qt, no render, ui, app or tests.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "DIAPHANE_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_C_COMPILER=clang-14")
endif()

# Core is instrumented for coverage and checked by ASan and UBSan; any UB report aborts.
set(DIAPHANE_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_compile_options(diaphane_core PRIVATE -fsanitize=fuzzer-no-link ${DIAPHANE_FUZZ_SANITIZERS})

# The generated half of the seed corpora; a plain tool, so not instrumented for the fuzzer.
add_executable(diaphane-fuzz-seeds FuzzSeedWriter.cpp FuzzSampleFiles.cpp)
diaphane_set_warnings(diaphane-fuzz-seeds)
target_link_libraries(diaphane-fuzz-seeds PRIVATE ZLIB::ZLIB)

add_library(diaphane_fuzzsupport STATIC FuzzTarget.cpp FuzzSampleFiles.cpp)
target_include_directories(diaphane_fuzzsupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
diaphane_set_warnings(diaphane_fuzzsupport)
target_compile_options(diaphane_fuzzsupport PRIVATE -fsanitize=fuzzer-no-link ${DIAPHANE_FUZZ_SANITIZERS})
target_link_libraries(diaphane_fuzzsupport PUBLIC diaphane_core PRIVATE ZLIB::ZLIB)

file(GLOB DIAPHANE_FUZZ_TARGETS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/targets/fuzz_*.cpp")
set(DIAPHANE_FUZZ_TARGET_NAMES "")
foreach(_source IN LISTS DIAPHANE_FUZZ_TARGETS)
  get_filename_component(_name "${_source}" NAME_WE)
  add_executable(${_name} "${_source}")
  diaphane_set_warnings(${_name})
  target_compile_options(${_name} PRIVATE -fsanitize=fuzzer ${DIAPHANE_FUZZ_SANITIZERS})
  target_link_options(${_name} PRIVATE -fsanitize=fuzzer ${DIAPHANE_FUZZ_SANITIZERS})
  target_link_libraries(${_name} PRIVATE diaphane_fuzzsupport)
  list(APPEND DIAPHANE_FUZZ_TARGET_NAMES ${_name})
endforeach()
# scripts/run-fuzz.sh reads the list of targets from here.
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/targets.txt" "")
foreach(_name IN LISTS DIAPHANE_FUZZ_TARGET_NAMES)
  file(APPEND "${CMAKE_CURRENT_BINARY_DIR}/targets.txt" "${_name}\n")
endforeach()
