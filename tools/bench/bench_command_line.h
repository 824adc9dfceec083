#pragma once
/// The command line of a benchmark program, read with CLI11. Every program
/// declares the options it takes; an option means and checks the same in
/// all of them. CLI11 is compiled once, in bench_command_line.cpp.

#include <memory>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace kleg::bench {

class CommandLine {
 public:
  /// `program` and what it measures, for --help.
  CommandLine(const std::string& program, const std::string& description);
  ~CommandLine();

  /// The scenario file, as the one positional argument (default: as given).
  CommandLine& scenario(std::string& path);
  /// --repeats R: how many timed runs a median is taken over (R ≥ 1).
  CommandLine& repeats(int& count);
  /// --set key=value, repeatable: an override as `kleg plan --set` takes it.
  CommandLine& overrides(std::vector<std::string>& sets);
  /// --solver A,B,…: the solvers to run, by name.
  CommandLine& solvers(std::vector<std::string>& names);
  /// --solver NAME: the one solver to run.
  CommandLine& solver(std::string& name);
  /// --dt a,b,c: the grids, as gait.dt values.
  CommandLine& steps(std::vector<std::string>& values);
  /// Any other option: `name` with its dashes, or without them for the
  /// positional arguments; a vector takes every value given.
  CommandLine& option(const std::string& name, std::string& value, const std::string& help);
  CommandLine& option(const std::string& name, std::vector<std::string>& values, const std::string& help);
  CommandLine& option(const std::string& name, double& value, const std::string& help);
  /// A switch: `name` with its dashes, true when given.
  CommandLine& flag(const std::string& name, bool& value, const std::string& help);
  /// A count, at least 0.
  CommandLine& option(const std::string& name, int& value, const std::string& help);

  /// Reads argv: −1 to go on, or the status to exit with, 0 after --help
  /// (printed on stdout) and 2 after a bad argument (one line on stderr).
  int parse(int argc, char** argv);

 private:
  std::unique_ptr<CLI::App> app_;
};

}  // namespace kleg::bench
