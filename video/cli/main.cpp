#include <cstdio>
#include <exception>
#include <iostream>

#include "video/cli/commands.h"
#include "video/io/interrupt.h"

namespace bidacl::cli {

const std::vector<Command>& commands() {
  static const std::vector<Command> all = {
#if BIDACL_VIDEO  // else the engine alone (BIDACL_VIDEO=OFF): no video layer, no OpenCV
      demoCommand(), runCommand(), stabilizeCommand(), flowCommand(), evalCommand(), synthCommand(),
#endif
      inspectCommand(), devicesCommand(), selftestCommand()};
  return all;
}

namespace {
void usage(std::ostream& os) {
  os << "bidacl: temporally consistent disparity videos from rectified stereo videos, on any OpenCL device\n\n"
        "usage: bidacl COMMAND [options]     (bidacl COMMAND --help for its options)\n\ncommands:\n";
  for (const auto& c : commands()) {
    std::string n = "  " + c.name;
    n.resize(14, ' ');
    os << n << c.summary << "\n";
  }
  os << "\nenvironment:\n  BIDACL_DEVICE  device selector when --device is not given: 'P:D' (platform:device index)\n"
        "                 or a case-insensitive part of the device name\n";
}
}  // namespace
}  // namespace bidacl::cli

int main(int argc, char** argv) {
  using namespace bidacl::cli;
  bidacl::io::handleInterrupts();
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    usage(args.empty() ? std::cerr : std::cout);
    return args.empty() ? 2 : 0;
  }
  for (const auto& c : commands()) {
    if (c.name != args[0]) continue;
    std::vector<std::string> rest(args.begin() + 1, args.end());
    for (const auto& a : rest)
      if (a == "--help" || a == "-h") {
        std::cout << c.help;
        return 0;
      }
    try {
      return c.run(rest);
    } catch (const std::exception& e) {
      std::cerr << "bidacl " << c.name << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "bidacl: unknown command '" << args[0] << "'\n\n";
  usage(std::cerr);
  return 2;
}
