# diaphane_ui: Qt Widgets: the main window, views, panels and the undo commands.
file(GLOB DIAPHANE_UI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp"
     "${CMAKE_CURRENT_SOURCE_DIR}/*.h")
if(NOT DIAPHANE_WITH_OPENXR)
  list(FILTER DIAPHANE_UI_SOURCES EXCLUDE REGEX "/HeadsetMirror\\.(cpp|h)$")
endif()
add_library(diaphane_ui STATIC ${DIAPHANE_UI_SOURCES})
set_target_properties(diaphane_ui PROPERTIES AUTOMOC ON)
target_include_directories(diaphane_ui PUBLIC "${PROJECT_SOURCE_DIR}")
diaphane_set_warnings(diaphane_ui)
target_link_libraries(diaphane_ui PUBLIC diaphane_render diaphane_core Qt6::Widgets
  Qt6::OpenGLWidgets)
# The autosave adds its record to the case file's JSON with the library core writes it with.
target_link_libraries(diaphane_ui PRIVATE nlohmann_json::nlohmann_json)
# German, French and Spanish (English is the source language), compiled into the binary under :/i18n.
# lupdate also reads core's diagnostic templates, marked with DIAPHANE_TRANSLATE_NOOP.
qt_add_translations(diaphane_ui
  SOURCES ${DIAPHANE_UI_SOURCES} "${PROJECT_SOURCE_DIR}/core/model/Diagnostic.cpp"
  LUPDATE_OPTIONS -no-obsolete -tr-function-alias QT_TRANSLATE_NOOP+=DIAPHANE_TRANSLATE_NOOP
  TS_FILES "${PROJECT_SOURCE_DIR}/translations/diaphane_de.ts"
           "${PROJECT_SOURCE_DIR}/translations/diaphane_fr.ts"
           "${PROJECT_SOURCE_DIR}/translations/diaphane_es.ts"
  RESOURCE_PREFIX /i18n)
# The headset session, where the build has it (DIAPHANE_WITH_OPENXR); without it the View menu's
# headset entry says that this build has none.
if(DIAPHANE_WITH_OPENXR)
  target_link_libraries(diaphane_ui PUBLIC diaphane_xr)
  target_compile_definitions(diaphane_ui PRIVATE DIAPHANE_WITH_OPENXR=1)
endif()
