/// kleg: plan the motion of a K-legged robot on its centroidal dynamics.
/// Each subcommand declares its options in its own file (commands.h).
#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>

#include "commands.h"
#include "kleg/core/input/error.h"
#include "kleg/core/modules/module_library.h"
#include "kleg/core/output/output_folder.h"

#ifndef KLEG_VERSION
#define KLEG_VERSION "unknown"
#endif

#ifdef KLEG_LINKED_IPM_LIBRARY
namespace kleg {
class Solver;
}
extern "C" kleg::Solver* kleg_make_solver_kleg_ipm();  // solvers/CMakeLists.txt generates it
#endif

int main(int argc, char** argv) {
  using namespace kleg::cli;
#ifdef KLEG_LINKED_IPM_LIBRARY
  // kleg-ipm is linked in (tools/kleg/CMakeLists.txt): its solves open no library.
  kleg::provideModuleSymbol(KLEG_LINKED_IPM_LIBRARY, "kleg_make_solver_kleg_ipm",
                            reinterpret_cast<void*>(&kleg_make_solver_kleg_ipm));
#endif
  // The name is set, so that help shows "kleg", not the path it was run by.
  CLI::App app{"kleg: trajectory optimization for robots with any number of legs", "kleg"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "kleg " KLEG_VERSION, "print the version and exit");
  app.footer("kleg help COMMAND (or kleg COMMAND --help) shows the options of a command.");
  const std::vector<Command> commands = addCommands(app, argc, argv);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --help-all, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string message = e.what();  // one line, like every other refusal
    std::replace(message.begin(), message.end(), '\n', ' ');
    if (argc > 1 && argv[1][0] != '-' && app.get_subcommands().empty()) message = unknownCommand(app, argv[1]);
    else if (app.get_subcommands().empty()) message = "a command is required: one of " + commandList(app);
    std::cerr << "kleg: " << message << " (kleg --help for usage)\n";
    return kBadInput;
  }
  try {
    for (const Command& command : commands)
      if (*command.app) return command.run();
  } catch (const std::exception& e) {
    // Bad input and unusable output folders name what is wrong themselves.
    const bool named = dynamic_cast<const kleg::InputError*>(&e) || dynamic_cast<const kleg::OutputError*>(&e);
    std::cerr << "kleg: " << (named ? "" : "error: ") << e.what() << "\n";
  }
  return kBadInput;
}
