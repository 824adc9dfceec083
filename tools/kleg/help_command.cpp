/// `kleg help [COMMAND]`, and the names of the commands for messages.
#include <algorithm>
#include <iostream>
#include <iterator>
#include <string>
#include <utility>

#include "command_options.h"
#include "commands.h"
#include "kleg/tools/session/nearest_name.h"

namespace kleg::cli {
namespace {

std::vector<CLI::App*> commands(CLI::App& kleg) {
  return kleg.get_subcommands([](const CLI::App*) { return true; });
}

}  // namespace

std::string commandList(CLI::App& kleg) {
  std::string known;
  for (const CLI::App* command : commands(kleg)) known += (known.empty() ? "" : ", ") + command->get_name();
  return known;
}

std::string unknownCommand(CLI::App& kleg, const std::string& name) {
  std::vector<std::string> names;
  for (const CLI::App* command : commands(kleg)) names.push_back(command->get_name());
  const std::string nearest = nearestName(name, names);
  return "unknown command '" + name + "'" + (nearest.empty() ? "" : " (did you mean " + nearest + "?)") +
         "; the commands are " + commandList(kleg);
}

Command addHelpCommand(CLI::App& kleg) {
  auto topic = std::make_shared<std::string>();
  CLI::App* command = kleg.add_subcommand("help", "show this help, or a command's");
  command->add_option("command", *topic, "the command whose options to show")->type_name("COMMAND");
  return {command, [&kleg, topic] {
            if (topic->empty()) {
              // kleg.help() would show the selected command's, that is help's own.
              std::cout << kleg.get_formatter()->make_help(&kleg, kleg.get_name(), CLI::AppFormatMode::Normal);
              return static_cast<int>(kConverged);
            }
            for (CLI::App* known : commands(kleg))
              if (known->get_name() == *topic) {
                std::cout << known->help(kleg.get_name());
                return static_cast<int>(kConverged);
              }
            std::cerr << "kleg: help: " << unknownCommand(kleg, *topic) << "\n";
            return static_cast<int>(kBadInput);
          }};
}

std::vector<Command> addCommands(CLI::App& kleg, int argc, const char* const* argv) {
  using Add = Command (*)(CLI::App&);
  static constexpr std::pair<const char*, Add> kCommands[] = {
      {"plan", addPlanCommand},         {"compare", addCompareCommand}, {"mpc", addMpcCommand},
      {"check", addCheckCommand},       {"inspect", addInspectCommand}, {"list", addListCommand},
      {"plot", addPlotCommand},         {"view", addViewCommand},       {"simulate", addSimulateCommand},
      {"sweep", addSweepCommand},       {"help", addHelpCommand}};
  // Building a command's options is most of what the program's start does:
  // a command named first is the only one parsed, so only it is built, and
  // `kleg --version` alone needs none. Help and the messages about commands
  // list them all.
  const std::string first = argc > 1 ? argv[1] : "";
  const bool named = first != "help" && std::any_of(std::begin(kCommands), std::end(kCommands),
                                                     [&](const auto& command) { return first == command.first; });
  std::vector<Command> commands;
  if (argc == 2 && first == "--version") return commands;
  for (const auto& [name, add] : kCommands)
    if (!named || first == name) commands.push_back(add(kleg));
  return commands;
}

}  // namespace kleg::cli
