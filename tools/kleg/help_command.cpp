/// `kleg help [COMMAND]`, and the names of the commands for messages.
#include <algorithm>
#include <iostream>

#include "command_options.h"
#include "commands.h"

namespace kleg::cli {
namespace {

/// Edits (insertions, deletions, substitutions) that turn `a` into `b`.
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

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
  std::string nearest;
  std::size_t best = 3;  // suggest only what is at most two edits away
  for (const CLI::App* command : commands(kleg)) {
    const std::size_t distance = editDistance(name, command->get_name());
    if (distance < best) best = distance, nearest = command->get_name();
  }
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

std::vector<Command> addCommands(CLI::App& kleg) {
  return {addPlanCommand(kleg),    addCompareCommand(kleg), addMpcCommand(kleg),  addCheckCommand(kleg),
          addInspectCommand(kleg), addListCommand(kleg),    addPlotCommand(kleg), addViewCommand(kleg),
          addSweepCommand(kleg),   addHelpCommand(kleg)};
}

}  // namespace kleg::cli
