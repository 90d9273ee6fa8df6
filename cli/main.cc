// advat: command-line front end (commands.h). Every user error ends as one line on stderr and
// exit code 2. A training stopped early and cleanly (resumable) exits 130 after Ctrl-C /
// SIGTERM and 4 after --time-limit.
#include "commands.h"

int main(int argc, char** argv) { return advat::cli::run_advat(argc, argv); }
