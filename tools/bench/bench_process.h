#pragma once
/// Runs a program as the benchmarks of whole processes time it: its output
/// to /dev/null (or to a file), its wall time and the CPU time it used (user
/// and system, from wait4), which a loaded machine stretches less than the
/// wall time.

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

extern char** environ;

namespace kleg::bench {

struct ProcessRun {
  int status = -1;     ///< exit status; −1 when it could not be started or did not exit
  double wall = 0.0;   ///< [s]
  double cpu = 0.0;    ///< [s] user + system
};

/// `output`: where its standard output goes.
inline ProcessRun runProcess(const std::vector<std::string>& argv, const std::string& output = "/dev/null") {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  ProcessRun result;
  const auto start = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int started = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (started != 0) return result;
  int status = 0;
  rusage usage{};
  const pid_t ended = wait4(pid, &status, 0, &usage);
  result.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  result.cpu = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  if (ended == pid && WIFEXITED(status)) result.status = WEXITSTATUS(status);
  return result;
}

}  // namespace kleg::bench
