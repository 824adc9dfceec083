#pragma once
/// Runs the real `kleg` binary (KLEG_BINARY) in a child process and captures
/// what it printed and how it ended, for the tests of the command line.

#include <fcntl.h>
#include <grp.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace kleg::test {

struct RunResult {
  bool exited = false;   ///< ended by exit(), not by a signal
  int exit_status = -1;  ///< when exited
  int signal = 0;        ///< when killed by a signal
  std::string out;       ///< stdout
  std::string err;       ///< stderr
  double seconds = 0.0;  ///< wall time

  /// Everything it printed, stdout then stderr.
  std::string output() const { return out + err; }

  /// "exit 2" or "signal 11", for failure messages.
  std::string how() const {
    return exited ? "exit " + std::to_string(exit_status) : "signal " + std::to_string(signal);
  }
};

struct RunOptions {
  /// RLIMIT_FSIZE of the child [bytes]; writes past it fail with EFBIG.
  /// Negative: unlimited. (Root ignores file permissions, not this limit.)
  long long file_size_limit = -1;
  /// "NAME=value" entries added to the child's environment.
  std::vector<std::string> environment;
  /// With a file-size limit, leave SIGXFSZ at its default: a write past the
  /// limit then kills the child instead of failing with EFBIG.
  bool default_sigxfsz = false;
  /// Run as nobody when the tests run as root, so file permissions bind.
  bool as_nobody = false;
};

/// A fresh, empty folder under the system's temporary folder.
inline std::filesystem::path freshFolder(const std::string& stem) {
  std::string pattern = (std::filesystem::temp_directory_path() / (stem + ".XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + pattern);
  return pattern;
}

inline std::string readText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A kleg started and not yet waited for.
struct Started {
  pid_t pid = -1;
  std::filesystem::path capture;  ///< its stdout and stderr
  std::chrono::steady_clock::time_point start;
};

/// Starts KLEG_BINARY with `arguments`; stdin is /dev/null.
inline Started startKleg(const std::vector<std::string>& arguments, const RunOptions& options = {}) {
  const std::filesystem::path capture = freshFolder("kleg_run");
  const std::string out_path = (capture / "stdout").string();
  const std::string err_path = (capture / "stderr").string();
  std::vector<std::string> storage{KLEG_BINARY};
  storage.insert(storage.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& a : storage) argv.push_back(a.data());
  argv.push_back(nullptr);

  const auto start = std::chrono::steady_clock::now();
  const pid_t child = ::fork();
  if (child == 0) {
    const int in = ::open("/dev/null", O_RDONLY);
    const int out = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || err < 0) ::_exit(126);
    ::dup2(in, 0);
    ::dup2(out, 1);
    ::dup2(err, 2);
    for (const std::string& entry : options.environment) {
      const std::size_t equals = entry.find('=');
      ::setenv(entry.substr(0, equals).c_str(), entry.substr(equals + 1).c_str(), 1);
    }
    if (options.file_size_limit >= 0) {
      // A write past the limit then fails with EFBIG instead of raising SIGXFSZ.
      ::signal(SIGXFSZ, options.default_sigxfsz ? SIG_DFL : SIG_IGN);
      const rlimit limit{static_cast<rlim_t>(options.file_size_limit), static_cast<rlim_t>(options.file_size_limit)};
      ::setrlimit(RLIMIT_FSIZE, &limit);
    }
    if (options.as_nobody && ::geteuid() == 0) {
      constexpr uid_t kNobody = 65534;
      if (::setgroups(0, nullptr) != 0 || ::setgid(kNobody) != 0 || ::setuid(kNobody) != 0) ::_exit(126);
    }
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  if (child < 0) throw std::runtime_error("cannot run " KLEG_BINARY);
  return {child, capture, start};
}

/// Waits for a started kleg and collects what it printed.
inline RunResult finishKleg(const Started& started) {
  const std::string out_path = (started.capture / "stdout").string();
  const std::string err_path = (started.capture / "stderr").string();
  RunResult result;
  int status = 0;
  if (::waitpid(started.pid, &status, 0) != started.pid) throw std::runtime_error("cannot wait for " KLEG_BINARY);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started.start).count();
  result.exited = WIFEXITED(status);
  result.exit_status = result.exited ? WEXITSTATUS(status) : -1;
  result.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  result.out = readText(out_path);
  result.err = readText(err_path);
  std::filesystem::remove_all(started.capture);
  return result;
}

/// Runs KLEG_BINARY with `arguments` to its end; stdin is /dev/null.
inline RunResult launchKleg(const std::vector<std::string>& arguments, const RunOptions& options = {}) {
  return finishKleg(startKleg(arguments, options));
}

/// A stand-in for the plotting interpreter, in `folder`: writes part of a
/// figure into the folder it is given (its last argument), then runs the
/// shell command `then`. KLEG_PYTHON=its path makes kleg run it.
inline std::filesystem::path fakePython(const std::filesystem::path& folder, const std::string& then) {
  const std::filesystem::path script = folder / "python3";
  std::ofstream(script) << "#!/bin/sh\nfor last; do :; done\necho half > \"$last/com.png\"\n" << then << "\n";
  std::filesystem::permissions(script, std::filesystem::perms::owner_all);
  return script;
}

/// The lines of `text` (a last line without '\n' counts).
inline std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> list;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) list.push_back(line);
  return list;
}

}  // namespace kleg::test
