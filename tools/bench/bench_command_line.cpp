#include "bench_command_line.h"

#include <CLI/CLI.hpp>

#include <cstdio>

namespace kleg::bench {

CommandLine::CommandLine(const std::string& program, const std::string& description)
    : app_(std::make_unique<CLI::App>(description, program)) {}

CommandLine::~CommandLine() = default;

CommandLine& CommandLine::scenario(std::string& path) {
  app_->add_option("scenario", path, "the scenario file")->capture_default_str();
  return *this;
}

CommandLine& CommandLine::repeats(int& count) {
  app_->add_option("--repeats", count, "timed runs per median")->check(CLI::Range(1, 100000))->capture_default_str();
  return *this;
}

CommandLine& CommandLine::overrides(std::vector<std::string>& sets) {
  app_->add_option("--set", sets, "a scenario override key=value, as kleg plan --set")
      ->allow_extra_args(false)  // one value each time, so a scenario after it stays the scenario
      ->take_all();
  return *this;
}

namespace {

/// A comma-separated list, one value after the option, so that a scenario
/// after it stays the scenario.
void addList(CLI::App& app, const std::string& name, std::vector<std::string>& values, const std::string& help) {
  app.add_option(name, values, help)->allow_extra_args(false)->delimiter(',')->capture_default_str();
}

}  // namespace

CommandLine& CommandLine::solvers(std::vector<std::string>& names) {
  addList(*app_, "--solver", names, "the solvers, comma-separated");
  return *this;
}

CommandLine& CommandLine::solver(std::string& name) {
  app_->add_option("--solver", name, "the solver")->capture_default_str();
  return *this;
}

CommandLine& CommandLine::steps(std::vector<std::string>& values) {
  addList(*app_, "--dt", values, "the grids' gait.dt, comma-separated");
  return *this;
}

CommandLine& CommandLine::option(const std::string& name, std::string& value, const std::string& help) {
  app_->add_option(name, value, help)->capture_default_str();
  return *this;
}

CommandLine& CommandLine::option(const std::string& name, std::vector<std::string>& values,
                                 const std::string& help) {
  app_->add_option(name, values, help);
  return *this;
}

CommandLine& CommandLine::option(const std::string& name, double& value, const std::string& help) {
  app_->add_option(name, value, help)->capture_default_str();
  return *this;
}

CommandLine& CommandLine::flag(const std::string& name, bool& value, const std::string& help) {
  app_->add_flag(name, value, help);
  return *this;
}

CommandLine& CommandLine::option(const std::string& name, int& value, const std::string& help) {
  app_->add_option(name, value, help)->capture_default_str()->check(CLI::NonNegativeNumber);
  return *this;
}

int CommandLine::parse(int argc, char** argv) {
  try {
    app_->parse(argc, argv);
    return -1;
  } catch (const CLI::CallForHelp&) {
    std::printf("%s", app_->help().c_str());
    return 0;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s: %s (--help lists the options)\n", app_->get_name().c_str(), e.what());
    return 2;
  }
}

}  // namespace kleg::bench
