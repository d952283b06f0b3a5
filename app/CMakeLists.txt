# The diaphane executable: command line (info, gui) and wiring.
add_executable(diaphane main.cpp CommandLine.cpp CommandLine.h InfoCommand.cpp InfoCommand.h)
set_target_properties(diaphane PROPERTIES AUTOMOC ON)
diaphane_set_warnings(diaphane)
target_link_libraries(diaphane PRIVATE diaphane_ui diaphane_core nlohmann_json::nlohmann_json)
install(TARGETS diaphane RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
