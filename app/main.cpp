// Entry point: `diaphane [PATH...]` opens the GUI (the demo case when no path is given);
// `diaphane info PATH...` and `diaphane --version` run without a window.
#include "CommandLine.h"

int main(int argc, char** argv) { return diaphane::app::run(argc, argv); }
