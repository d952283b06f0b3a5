# Qt Test suites under ctest. Every tests/<group>/<Name>Test.cpp becomes one executable and one
# ctest test, labelled with its group (unit, io, geometry, render, ui, stress). Tests needing a GL
# context or a window are in the render and ui groups and run under xvfb-run.
add_subdirectory(support)

set(_test_environment "QT_QPA_PLATFORM=xcb;DIAPHANE_SHARED_DATA=${DIAPHANE_SHARED_DATA}")
# The sanitized build preloads the ASan runtime and KeepLibrariesMapped into every test and the
# programs it starts, so that a leak inside a library Mesa or Qt has dlclose'd can still be named
# (and suppressed when it is not ours; sanitizers/README.md).
if(DIAPHANE_SANITIZE)
  add_library(diaphane_keep_mapped SHARED sanitizers/KeepLibrariesMapped.c)
  target_compile_options(diaphane_keep_mapped PRIVATE -fno-sanitize=all)
  target_link_options(diaphane_keep_mapped PRIVATE -fno-sanitize=all)
  set_target_properties(diaphane_keep_mapped PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/sanitizers")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
    OUTPUT_VARIABLE _asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  list(APPEND _test_environment
    "LD_PRELOAD=${_asan_runtime}:${CMAKE_CURRENT_BINARY_DIR}/sanitizers/libdiaphane_keep_mapped.so")
endif()

function(diaphane_add_test_group group)
  file(GLOB _tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${group}/*Test.cpp")
  foreach(_source IN LISTS _tests)
    get_filename_component(_name "${_source}" NAME_WE)
    set(_target "${group}_${_name}")
    add_executable(${_target} "${_source}")
    set_target_properties(${_target} PROPERTIES AUTOMOC ON)
    diaphane_set_warnings(${_target})
    target_link_libraries(${_target} PRIVATE diaphane_testsupport ${ARGN})
    add_test(NAME ${group}.${_name} COMMAND ${_target})
    set_tests_properties(${group}.${_name} PROPERTIES LABELS ${group} TIMEOUT 600
      ENVIRONMENT "${_test_environment}")
    if(TARGET diaphane_keep_mapped)
      add_dependencies(${_target} diaphane_keep_mapped)
    endif()
  endforeach()
endfunction()

diaphane_add_test_group(unit diaphane_core)
# Diagnostic::of checks parameter names against the code's template when the call site compiles
# (core/model/Diagnostic.h). The check file must compile as it stands, and must not with each
# mistake switched on, for the reason the regular expression names.
set(_diagnostic_check_command ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only
  -I${PROJECT_SOURCE_DIR}/core ${CMAKE_CURRENT_SOURCE_DIR}/unit/DiagnosticCompileCheck.cpp)
add_test(NAME unit.DiagnosticParameterCheckCompiles COMMAND ${_diagnostic_check_command})
foreach(_mistake IN ITEMS WRONG_NAME MISSING_VALUE EXTRA_VALUE WRONG_ORDER REASON_CODE)
  set(_name unit.DiagnosticParameterCheckRefuses_${_mistake})
  add_test(NAME ${_name} COMMAND ${_diagnostic_check_command} -DDIAPHANE_${_mistake})
  if(_mistake STREQUAL MISSING_VALUE OR _mistake STREQUAL EXTRA_VALUE)
    set(_why "no matching (member )?function for call")
  else()
    set(_why "diagnosticParameterNameIsNotTheOneThisCodeTakesHere")
  endif()
  set_tests_properties(${_name} PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "${_why}")
endforeach()
set_tests_properties(unit.DiagnosticParameterCheckCompiles PROPERTIES LABELS unit)
diaphane_add_test_group(io diaphane_core ${DCMTK_LIBRARIES} ZLIB::ZLIB VTK::IOImage VTK::IOXML)
# VTK's discrete flying edges is the oracle for our own mesh extraction; tests only.
diaphane_add_test_group(geometry diaphane_core VTK::FiltersGeneral VTK::FiltersCore
  VTK::CommonDataModel VTK::CommonSystem)
diaphane_add_test_group(render diaphane_rendertestsupport)
# Numerical stability under extreme inputs (issue 5), GL vs the CPU reference and closed forms.
diaphane_add_test_group(stress diaphane_rendertestsupport)
# The ui tests compare the view with an independent renderer (GlRenderHarness).
diaphane_add_test_group(ui diaphane_ui diaphane_rendertestsupport)
# Every string of the window's sources has its entry in each translation (run with the build's
# lupdate options on copies; TranslationGLTest checks that the entries are translated).
get_target_property(_ui_sources diaphane_ui SOURCES)
list(FILTER _ui_sources INCLUDE REGEX "^${PROJECT_SOURCE_DIR}/ui/.*\\.(cpp|h)$")
list(APPEND _ui_sources "${PROJECT_SOURCE_DIR}/core/model/Diagnostic.cpp")
# The include paths let lupdate follow the headers to the classes' namespaces (the contexts).
list(PREPEND _ui_sources "-I${PROJECT_SOURCE_DIR}" "-I${PROJECT_SOURCE_DIR}/core")
list(JOIN _ui_sources "\n" _ui_source_lines)
file(GENERATE OUTPUT "${CMAKE_CURRENT_BINARY_DIR}/ui/translated-sources.lst"
  CONTENT "${_ui_source_lines}\n")
add_test(NAME ui.TranslationsCoverEveryString COMMAND ${CMAKE_COMMAND}
  -DLUPDATE=$<TARGET_FILE:Qt6::lupdate>
  -DSOURCES=${CMAKE_CURRENT_BINARY_DIR}/ui/translated-sources.lst
  -DTS_DIR=${PROJECT_SOURCE_DIR}/translations -DWORK=${CMAKE_CURRENT_BINARY_DIR}/ui/ts-check
  -P ${CMAKE_CURRENT_SOURCE_DIR}/ui/CheckTranslationsCurrent.cmake)
set_tests_properties(ui.TranslationsCoverEveryString PROPERTIES LABELS ui)
# The session AutosaveRecoveryGLTest kills: a program, not a test (no "Test" suffix, so the glob
# above leaves it alone).
add_executable(ui_AutosaveChild ui/AutosaveChild.cpp)
diaphane_set_warnings(ui_AutosaveChild)
target_link_libraries(ui_AutosaveChild PRIVATE diaphane_testsupport diaphane_ui)
target_compile_definitions(ui_AutosaveRecoveryGLTest PRIVATE
  DIAPHANE_AUTOSAVE_CHILD="$<TARGET_FILE:ui_AutosaveChild>")
add_dependencies(ui_AutosaveRecoveryGLTest ui_AutosaveChild)
# Command-line tests run the real executable.
# (PrivacyLogTest reads the identity in real DICOM files with DCMTK, to look for it in the output.)
diaphane_add_test_group(app Qt6::Core Qt6::Gui diaphane_core ${DCMTK_LIBRARIES})
foreach(_target IN ITEMS app_CommandLineTest app_PrivacyLogTest)
  target_compile_definitions(${_target} PRIVATE DIAPHANE_EXECUTABLE="$<TARGET_FILE:diaphane>")
  add_dependencies(${_target} diaphane)
endforeach()
# The OpenXR session (DIAPHANE_WITH_OPENXR): the real Khronos loader, with no runtime or with the
# test double of a runtime (xr/TestXrRuntime.cpp), a test library selected through
# XR_RUNTIME_JSON and never installed.
if(DIAPHANE_WITH_OPENXR)
  add_library(diaphane_test_xr_runtime MODULE xr/TestXrRuntime.cpp)
  diaphane_set_warnings(diaphane_test_xr_runtime)
  set_target_properties(diaphane_test_xr_runtime PROPERTIES CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/xr")
  target_link_libraries(diaphane_test_xr_runtime PRIVATE OpenXR::headers OpenGL::GLX)
  set(_test_runtime_json "${CMAKE_CURRENT_BINARY_DIR}/xr/diaphane_test_xr_runtime.json")
  file(GENERATE OUTPUT "${_test_runtime_json}" CONTENT
"{\"file_format_version\": \"1.0.0\", \"runtime\": {\"name\": \"Diaphane test runtime (test double)\", \"library_path\": \"$<TARGET_FILE:diaphane_test_xr_runtime>\"}}\n")
  diaphane_add_test_group(xr diaphane_xr diaphane_ui diaphane_rendertestsupport OpenXR::headers ${CMAKE_DL_LIBS})
  file(GLOB _xr_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/xr/*Test.cpp")
  foreach(_source IN LISTS _xr_tests)
    get_filename_component(_name "${_source}" NAME_WE)
    target_sources(xr_${_name} PRIVATE xr/XrTestRuntime.cpp)
    target_include_directories(xr_${_name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/xr")
    target_compile_definitions(xr_${_name} PRIVATE
      DIAPHANE_TEST_XR_RUNTIME_JSON="${_test_runtime_json}"
      DIAPHANE_TEST_XR_RUNTIME_LIBRARY="$<TARGET_FILE:diaphane_test_xr_runtime>")
    add_dependencies(xr_${_name} diaphane_test_xr_runtime)
  endforeach()
endif()
