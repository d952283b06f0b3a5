# diaphane_render: the OpenGL 4.5 core renderer (through QOpenGLFunctions_4_5_Core). No widgets.
add_library(diaphane_render STATIC OffscreenGlContext.cpp OffscreenGlContext.h GlLimits.h)
target_include_directories(diaphane_render PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
diaphane_set_warnings(diaphane_render)
target_link_libraries(diaphane_render PUBLIC diaphane_core Qt6::Gui Qt6::OpenGL)
