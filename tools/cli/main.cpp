// texgen: the command-line program. Runs one command line (command_line.cpp) and turns a
// failure into one line `texgen: <what> (<why>)` on stderr with a non-zero exit.

#include <signal.h>

#include <iostream>
#include <string>
#include <vector>

#include "command_line.hpp"

int main(int argc, char** argv) {
  // Past a file size limit (ulimit -f) a write fails with EFBIG and is reported like any other
  // failed write, instead of the signal killing the program with its files half-written.
  ::signal(SIGXFSZ, SIG_IGN);
  std::vector<std::string> arguments;
  for (int i = 1; i < argc; ++i) arguments.emplace_back(argv[i] != nullptr ? argv[i] : "");
  texgen::cli::GlobalOptions defaults;
  defaults.command_line = {argc > 0 && argv[0] != nullptr ? argv[0] : "texgen"};
  const texgen::cli::CommandOutcome outcome = texgen::cli::run_command_line(arguments, defaults);
  if (outcome.exit_code != 0 && !outcome.error.empty()) {
    std::cerr << "texgen: " << outcome.error << "\n";
  }
  return outcome.exit_code;
}
