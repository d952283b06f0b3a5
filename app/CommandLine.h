#pragma once

namespace diaphane::app {

// Parses the command line and runs the chosen command. Returns the process exit code:
// 0 ok, 1 input error (a message has been printed), 2 usage error.
int run(int argc, char** argv);

}  // namespace diaphane::app
