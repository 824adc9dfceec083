#pragma once
/// Runs the kleg program the build made (KLEG_BINARY) and captures its output.

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace kleg::test {

struct CommandRun {
  int status = -1;     ///< exit status; −1 when killed by a signal
  std::string output;  ///< stdout and stderr
};

/// `kleg ARGUMENTS` through the shell; arguments are passed as written,
/// `environment` ("NAME=value …") is set for this run alone.
inline CommandRun runKleg(const std::string& arguments, bool with_stderr = true, const std::string& environment = "") {
  CommandRun run;
  const std::string command = (environment.empty() ? "" : "env " + environment + " ") + "'" +
                              std::string(KLEG_BINARY) + "' " + arguments + (with_stderr ? " 2>&1" : "");
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return run;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) run.output += buffer;
  const int status = pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

inline std::string shellQuoted(const std::string& path) { return "'" + path + "'"; }

}  // namespace kleg::test
