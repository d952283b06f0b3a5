# The diaphane executable: command line (gui, info, make-case) and wiring.
add_executable(diaphane main.cpp CommandLine.cpp CommandLine.h InfoCommand.cpp InfoCommand.h
  MakeCaseCommand.cpp MakeCaseCommand.h RenderCommand.cpp RenderCommand.h DemoCaseLocation.cpp DemoCaseLocation.h)
set_target_properties(diaphane PROPERTIES AUTOMOC ON)
target_compile_definitions(diaphane PRIVATE DIAPHANE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
diaphane_set_warnings(diaphane)
target_link_libraries(diaphane PRIVATE diaphane_ui diaphane_core nlohmann_json::nlohmann_json)
install(TARGETS diaphane RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
