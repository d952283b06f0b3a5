# diaphane_core: model, file I/O and algorithms. Plain C++20 + GLM; no Qt, no GL.
file(GLOB_RECURSE DIAPHANE_CORE_SOURCES CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
add_library(diaphane_core STATIC ${DIAPHANE_CORE_SOURCES})
target_include_directories(diaphane_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(diaphane_core PUBLIC GLM_FORCE_CXX17 GLM_ENABLE_EXPERIMENTAL
  DIAPHANE_VERSION="${PROJECT_VERSION}")
diaphane_set_warnings(diaphane_core)
target_link_libraries(diaphane_core
  PUBLIC glm::glm Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json ZLIB::ZLIB PkgConfig::OPENJPEG assimp::assimp
          ${DCMTK_LIBRARIES}
          VTK::CommonCore VTK::CommonDataModel VTK::CommonSystem VTK::CommonExecutionModel
          VTK::IOGeometry VTK::IOPLY VTK::IOLegacy VTK::IOXML VTK::FiltersCore)
target_include_directories(diaphane_core SYSTEM PRIVATE ${DCMTK_INCLUDE_DIRS})
# Guard the layer rule: core must never see Qt or GL headers.
get_target_property(_core_links diaphane_core LINK_LIBRARIES)
foreach(_lib IN LISTS _core_links)
  if(_lib MATCHES "Qt|OpenGL")
    message(FATAL_ERROR "diaphane_core must not link ${_lib}")
  endif()
endforeach()
