# diaphane_render: the OpenGL 4.5 core renderer (through QOpenGLFunctions_4_5_Core). No widgets.
file(GLOB DIAPHANE_RENDER_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
add_library(diaphane_render STATIC ${DIAPHANE_RENDER_SOURCES})
target_include_directories(diaphane_render PUBLIC "${PROJECT_SOURCE_DIR}")
diaphane_set_warnings(diaphane_render)
target_link_libraries(diaphane_render PUBLIC diaphane_core Qt6::Gui Qt6::OpenGL)
list(TRANSFORM DIAPHANE_SHADER_FILES PREPEND "${PROJECT_SOURCE_DIR}/shaders/")
qt_add_resources(diaphane_render diaphane_shaders PREFIX /shaders
  BASE "${PROJECT_SOURCE_DIR}/shaders" FILES ${DIAPHANE_SHADER_FILES})
