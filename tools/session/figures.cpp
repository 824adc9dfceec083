#include "kleg/tools/session/figures.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <utility>

#ifndef KLEG_PLOT_SCRIPT_SOURCE
#define KLEG_PLOT_SCRIPT_SOURCE ""
#endif
#ifndef KLEG_PLOT_SCRIPT_INSTALLED
#define KLEG_PLOT_SCRIPT_INSTALLED ""
#endif

namespace kleg::session {
namespace {

std::string plotScript() {
  if (const char* env = std::getenv("KLEG_PLOT_SCRIPT")) return env;
  for (const char* candidate : {KLEG_PLOT_SCRIPT_INSTALLED, KLEG_PLOT_SCRIPT_SOURCE})
    if (*candidate && std::filesystem::exists(candidate)) return candidate;
  return "";
}

std::string python() {
  if (const char* env = std::getenv("KLEG_PYTHON")) return env;
  return "/usr/bin/python3";  // Debian's, where python3-matplotlib lands
}

/// The script as a child of its own process group, so that the deadline
/// stops its workers too; its stderr comes back through a pipe, so that a
/// failure it does not explain still gets a line. pid < 0: not started.
struct ScriptProcess {
  pid_t pid = -1;
  int stderr_pipe = -1;
};

ScriptProcess startScript(const std::string& interpreter, std::vector<std::string> argv_storage, bool echo) {
  std::vector<char*> argv;
  for (auto& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::cout << std::flush;
  int err[2];
  if (pipe(err) != 0) return {};
  const pid_t child = fork();
  if (child == 0) {
    ::setpgid(0, 0);
    close(err[0]);
    dup2(err[1], 2);
    if (!echo) {
      const int null = ::open("/dev/null", O_WRONLY);
      if (null >= 0) ::dup2(null, 1);
    }
    execv(interpreter.c_str(), argv.data());
    _exit(127);
  }
  close(err[1]);
  if (child < 0) {
    close(err[0]);
    return {};
  }
  ::setpgid(child, child);
  return {child, err[0]};
}

/// Reads what the script says until it closes stderr, watching the
/// deadline; true when the deadline stopped it.
bool readUntilDone(const ScriptProcess& script, const Deadline& deadline, std::string& said) {
  const bool limited = deadline.remaining() < std::numeric_limits<double>::infinity();
  char buffer[4096];
  for (;;) {
    pollfd ready{script.stderr_pipe, POLLIN, 0};
    const int polled = ::poll(&ready, 1, limited ? 10 : -1);
    if (polled < 0 && errno != EINTR) return false;
    if (polled > 0) {
      const ssize_t got = read(script.stderr_pipe, buffer, sizeof buffer);
      if (got == 0) return false;
      if (got < 0 && errno != EINTR) return false;
      if (got > 0) said.append(buffer, static_cast<std::size_t>(got));
    }
    if (limited && !(deadline.remaining() > 0.0)) {
      ::kill(-script.pid, SIGKILL);
      return true;
    }
  }
}

/// The line for a script that ended without drawing, unless its own
/// message on stderr says why.
void reportFailedExit(int status, const std::string& said, const std::string& interpreter,
                      const std::string& script) {
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
    std::cerr << "kleg: plots skipped: cannot run " << interpreter << "\n";
  } else if (said.empty()) {
    std::cerr << "kleg: plots not drawn: " << interpreter << " " << script
              << (WIFEXITED(status) ? " exited with status " + std::to_string(WEXITSTATUS(status))
                                    : " was ended by signal " + std::to_string(WTERMSIG(status)))
              << " and said nothing\n";
  }
}

}  // namespace

bool runPlotScript(const std::vector<std::string>& arguments, const Deadline& deadline, bool echo) {
  const std::string script = plotScript();
  const std::string interpreter = python();
  if (script.empty()) {
    std::cerr << "kleg: plots skipped: the plotting script kleg_plot.py was not found\n";
    return false;
  }
  if (!std::filesystem::exists(interpreter)) {
    std::cerr << "kleg: plots skipped: " << interpreter << " not found (apt-get install python3-matplotlib)\n";
    return false;
  }
  if (!(deadline.remaining() > 0.0)) {
    std::cerr << "kleg: plots skipped: the time limit of " << secondsText(deadline.limit()) << " was reached\n";
    return false;
  }
  std::vector<std::string> argv{interpreter, script};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  const ScriptProcess process = startScript(interpreter, std::move(argv), echo);
  if (process.pid < 0) {
    std::cerr << "kleg: plots skipped: cannot start " << interpreter << "\n";
    return false;
  }
  std::string said;
  const bool stopped = readUntilDone(process, deadline, said);
  close(process.stderr_pipe);
  std::cerr << said << std::flush;
  int status = 0;
  while (::waitpid(process.pid, &status, 0) < 0) {
    if (errno != EINTR) {
      std::cerr << "kleg: plots skipped: lost " << interpreter << "\n";
      return false;
    }
  }
  if (stopped) {
    std::cerr << "kleg: plots stopped: the time limit of " << secondsText(deadline.limit()) << " was reached\n";
    return false;
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  reportFailedExit(status, said, interpreter, script);
  return false;
}

void drawFigures(OutputFolder& folder, std::vector<std::string> arguments, const Deadline& deadline, bool echo) {
  arguments.insert(arguments.end(), {"--out", folder.staging()});
  if (!runPlotScript(arguments, deadline, echo)) folder.keepOnlyWritten();
}

const std::vector<std::string>& figureNames() {
  static const std::vector<std::string> names{"com",       "momentum",    "forces", "feet", "top_view",
                                              "side_view", "orientation", "joints", "plan", "layout",
                                              kViewerFigure};
  return names;
}

std::string figureFile(const std::string& name) {
  if (name == kViewerFigure) return "plan.html";
  return name + (name == "plan" ? ".gif" : ".png");
}

}  // namespace kleg::session
