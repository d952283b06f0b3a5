# diaphane_xr: the optional OpenXR headset session (DIAPHANE_WITH_OPENXR). Links the Khronos
# loader (Debian's libopenxr-loader1) and GLX, for the XR_KHR_opengl_enable Xlib binding.
file(GLOB DIAPHANE_XR_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
add_library(diaphane_xr STATIC ${DIAPHANE_XR_SOURCES})
target_include_directories(diaphane_xr PUBLIC "${PROJECT_SOURCE_DIR}")
diaphane_set_warnings(diaphane_xr)
target_link_libraries(diaphane_xr PUBLIC diaphane_render diaphane_core Qt6::Gui Qt6::OpenGL
  PRIVATE OpenXR::openxr_loader OpenGL::GLX X11::X11)
