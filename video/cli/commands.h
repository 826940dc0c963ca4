#pragma once
#include <string>
#include <vector>

namespace bidacl::cli {

// A subcommand of the bidacl tool: `run` gets the arguments after the command name
// and returns the process exit code; `--help` is handled by the dispatcher.
struct Command {
  std::string name;
  std::string summary;
  std::string help;  // full help text, from helpText()
  int (*run)(const std::vector<std::string>& args);
};

const std::vector<Command>& commands();

// Each command file defines one of these.
Command devicesCommand();
Command selftestCommand();
Command inspectCommand();
Command synthCommand();
Command runCommand();
Command demoCommand();
Command evalCommand();
Command stabilizeCommand();
Command flowCommand();

}  // namespace bidacl::cli
