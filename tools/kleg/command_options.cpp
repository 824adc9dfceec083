#include "command_options.h"

#include <cmath>
#include <cstdio>

#include "kleg/solvers/solver_registry.h"

namespace kleg::cli {

void addScenarioOptions(CLI::App* command, ScenarioArguments& arguments) {
  command->add_option("scenario", arguments.path, "scenario file (YAML)")->required()->type_name("FILE");
  command->add_option("--set", arguments.overrides, "override a scenario key, e.g. --set gait.dt=0.01")
      ->type_name("KEY=VALUE");
  command->add_option("--plugin", arguments.plugins, "load a phase-type plugin library")->type_name("PATH");
}

std::string solverChoice(const char* last_separator) {
  const std::vector<std::string> names = solverNames();
  std::string text;
  for (std::size_t k = 0; k < names.size(); ++k)
    text += (k == 0 ? "" : k + 1 == names.size() ? last_separator : ", ") + names[k];
  return text;
}

CLI::Validator numberWithin(double low, double high) {
  return CLI::Validator(
      [low, high](std::string& text) {
        double value = 0.0;
        if (CLI::detail::lexical_cast(text, value) && value >= low && value <= high) return std::string();
        const auto bound = [](double b) {
          char number[32];
          std::snprintf(number, sizeof number, "%.6g", b);
          return std::string(number);
        };
        return "must lie in [" + bound(low) + ", " + (std::isinf(high) ? "inf" : bound(high)) + "], not " + text;
      },
      "");
}

std::vector<std::string> splitList(const std::string& list) {
  std::vector<std::string> items;
  std::size_t start = 0;
  for (std::size_t comma; (comma = list.find(',', start)) != std::string::npos; start = comma + 1)
    items.push_back(list.substr(start, comma - start));
  items.push_back(list.substr(start));
  return items;
}

}  // namespace kleg::cli
