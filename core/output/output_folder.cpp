#include "kleg/core/output/output_folder.h"

#include <dirent.h>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string_view>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

namespace kleg {
namespace {

namespace fs = std::filesystem;

/// Every name a kleg command writes into its output folder.
const char* const kOutputNames[] = {
    "solution.json", "trajectory.csv",  "summary.txt", "layout.json",  "joints.csv",       "compare.csv",
    "compare.json",  "com.png",         "momentum.png", "forces.png",  "feet.png",         "top_view.png",
    "side_view.png", "orientation.png", "joints.png",  "plan.gif",     "layout.png",       "models.png",
    "plan.html",     "mpc.csv",         "mpc.json",    "mpc_top_view.png", "mpc_tracking.png", "simulate.csv",
    "simulate.json", "simulate.png"};

bool allDigits(std::string_view text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

bool startsWith(const std::string& text, const std::string& prefix) { return text.rfind(prefix, 0) == 0; }

/// Names of this folder's staging and set-aside siblings, `.NAME.kleg-new-PID`
/// and `.NAME.kleg-old-PID`, and of its lock.
std::string sibling(const fs::path& target, const std::string& what) {
  return (target.parent_path() / ("." + target.filename().string() + ".kleg-" + what)).string();
}

/// Removes every staging or set-aside sibling of `target` (a killed
/// writer's). Its parent may hold many entries: they are read as names,
/// each compared with the two prefixes made once.
void removeLeftovers(const fs::path& target) {
  const fs::path parent = target.parent_path();
  const std::string prefixes[] = {fs::path(sibling(target, "new-")).filename().string(),
                                  fs::path(sibling(target, "old-")).filename().string()};
  std::vector<std::string> leftovers;
  DIR* folder = ::opendir(parent.c_str());
  if (folder == nullptr) return;
  while (const dirent* entry = ::readdir(folder))
    for (const std::string& prefix : prefixes)
      if (std::strncmp(entry->d_name, prefix.c_str(), prefix.size()) == 0 &&
          allDigits(entry->d_name + prefix.size()))
        leftovers.emplace_back(entry->d_name);
  ::closedir(folder);
  std::error_code error;
  for (const std::string& name : leftovers) fs::remove_all(parent / name, error);
}

/// KLEG_TEST_OUTPUT_FAULT=K:SIGNAL raises SIGNAL at the K-th step of a write
/// (K:-MS pauses MS milliseconds there): the tests stop a writer between any
/// two of its steps.
void step() {
  static const std::pair<int, int> fault = [] {
    const char* text = std::getenv("KLEG_TEST_OUTPUT_FAULT");
    int at = 0, action = 0;
    if (text == nullptr || std::sscanf(text, "%d:%d", &at, &action) != 2) return std::pair<int, int>{0, 0};
    return std::pair<int, int>{at, action};
  }();
  static int count = 0;
  if (fault.first <= 0 || ++count != fault.first) return;
  if (fault.second > 0) std::raise(fault.second);
  std::this_thread::sleep_for(std::chrono::milliseconds(-fault.second));
}

[[noreturn]] void cannotWrite(const std::string& folder, const std::string& why) {
  throw OutputError("cannot write outputs to " + folder + ": " + why);
}

fs::path resolve(const std::string& folder) {
  if (folder.empty()) throw OutputError("cannot write outputs to an empty folder name");
  fs::path path = fs::absolute(folder).lexically_normal();
  if (!path.has_filename()) path = path.parent_path();  // "out/"
  std::error_code error;
  const fs::path real = fs::weakly_canonical(path, error);  // a link to a folder: that folder
  return error ? path : real;
}

bool holds(const fs::path& outer, const fs::path& inner) {
  const auto [end, _] = std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end());
  return end == outer.end();
}

/// "" when kleg writes an entry like this one into an output folder: a file of
/// a known name, or a subfolder (one solution of `kleg compare`) holding only
/// such files; otherwise the name to blame, "notes" or "notes/mine.txt".
std::string foreignEntry(const fs::directory_entry& entry) {
  const std::string name = entry.path().filename().string();
  std::error_code error;
  if (entry.is_regular_file(error)) return isOutputFileName(name) ? "" : name;
  if (entry.is_symlink(error) || !entry.is_directory(error) || fs::is_empty(entry.path(), error)) return name;
  for (const auto& inner : fs::directory_iterator(entry.path(), error)) {
    const std::string inner_name = inner.path().filename().string();
    if (!inner.is_regular_file(error) || !isOutputFileName(inner_name)) return name + "/" + inner_name;
  }
  return error ? name : "";
}

void check(const std::string& given, const fs::path& target) {
  const auto fail = [&](const std::string& why) { cannotWrite(given, why); };
  const auto writable = [&](const fs::path& folder) {
    if (::access(folder.c_str(), W_OK | X_OK) != 0)
      fail((folder == target ? std::string("it") : folder.string()) + " is not writable (" + std::strerror(errno) + ")");
  };
  if (target == target.root_path()) fail("the root folder cannot be replaced");
  std::error_code error;
  const fs::path here = fs::current_path(error);
  if (!error && holds(target, here)) fail("it is the current folder or holds it");
  const fs::file_status status = fs::symlink_status(target, error);
  if (fs::exists(status)) {
    if (!fs::is_directory(status)) fail("it is not a folder");
    for (const auto& entry : fs::directory_iterator(target, error)) {
      const std::string foreign = foreignEntry(entry);
      if (!foreign.empty()) fail("it holds " + foreign + ", which kleg did not write (outputs replace the whole folder)");
    }
    if (error) fail(error.message());
    writable(target);
  }
  fs::path above = target.parent_path();
  while (!fs::exists(fs::symlink_status(above, error)) && above != above.root_path()) above = above.parent_path();
  if (!fs::is_directory(above)) fail(above.string() + " is not a folder");
  writable(above);
}

/// A file's identity, device and inode; none for a path that names no file.
std::optional<std::pair<dev_t, ino_t>> fileId(const fs::path& path) {
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0) return std::nullopt;
  return std::make_pair(status.st_dev, status.st_ino);
}

/// Which of `inputs` the file `path` is, by inode; "" when none.
std::string inputNamed(const fs::path& path, const std::vector<std::string>& inputs) {
  const auto id = fileId(path);
  if (id)
    for (const std::string& input : inputs)
      if (fileId(input) == id) return input;
  return "";
}

/// Flushes a file, or a folder's entries, to disk, so that a rename in it
/// survives a crash.
bool syncPath(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | flags);
  if (fd < 0) return false;
  const bool synced = ::fsync(fd) == 0;
  return ::close(fd) == 0 && synced;
}

bool syncFolder(const std::string& folder) { return syncPath(folder, O_DIRECTORY); }

/// Runs `task(0)` … `task(count − 1)` at once, on up to kTogether threads
/// (this one among them; on this one alone when no thread can be made),
/// and returns when all have. File system calls that wait (for the disk's
/// cache to be flushed, for the journal) then wait together: the block
/// layer merges flushes issued together, where one after another each
/// waits for its own.
template <typename Task>
void runTogether(std::size_t count, const Task& task) {
  constexpr std::size_t kTogether = 8;
  const std::size_t lanes = std::min(count, kTogether);
  const auto lane = [&](std::size_t first) {
    for (std::size_t k = first; k < count; k += lanes) task(k);
  };
  std::vector<std::thread> threads;
  for (std::size_t first = 1; first < lanes; ++first) {
    try {
      threads.emplace_back(lane, first);
    } catch (const std::system_error&) {
      lane(first);
    }
  }
  if (lanes > 0) lane(0);
  for (std::thread& thread : threads) thread.join();
}

/// Flushes the files `names` of `folder`, and the folder, all at once.
/// Returns "" or the name that failed, with errno set.
std::string syncTogether(const std::string& folder, const std::vector<std::string>& names) {
  std::vector<int> errors(names.size() + 1, 0);
  runTogether(errors.size(), [&](std::size_t k) {
    const bool synced = k < names.size() ? syncPath(folder + "/" + names[k], 0) : syncFolder(folder);
    errors[k] = synced ? 0 : errno != 0 ? errno : EIO;
  });
  for (std::size_t k = 0; k < errors.size(); ++k) {
    if (errors[k] == 0) continue;
    errno = errors[k];
    return k < names.size() ? names[k] : std::string("the new outputs");
  }
  return "";
}

/// Removes `folder` and what it holds, its files all at once (each unlink
/// may wait for the journal); what cannot be removed stays.
void removeTogether(const fs::path& folder) {
  std::vector<fs::path> files;
  std::error_code error;
  for (const auto& entry : fs::recursive_directory_iterator(folder, error))
    if (!entry.is_directory(error)) files.push_back(entry.path());
  runTogether(files.size(), [&](std::size_t k) { ::unlink(files[k].c_str()); });
  fs::remove_all(folder, error);
}

}  // namespace

bool isOutputFileName(const std::string& name) {
  for (const char* known : kOutputNames) {
    const std::string file = known;
    if (name == file) return true;
    // What an earlier kleg's per-file writes and the plotting script's leave.
    if (startsWith(name, file + ".tmp.") && allDigits(name.substr(file.size() + 5))) return true;
    const auto dot = file.rfind('.');
    if (startsWith(name, "." + file.substr(0, dot + 1)) && name.size() > file.size() + 1 &&
        name.compare(name.size() - (file.size() - dot), std::string::npos, file, dot) == 0)
      return true;
  }
  return false;
}

void checkOutputFolder(const std::string& folder) { check(folder, resolve(folder)); }

void checkNotAnInput(const std::string& output, const std::vector<std::string>& inputs) {
  const std::string input = inputNamed(output, inputs);
  if (!input.empty()) throw OutputError("cannot write " + output + ": it is the input " + input);
}

void checkHoldsNoInput(const std::string& folder, const std::vector<std::string>& inputs) {
  const fs::path target = resolve(folder);
  const auto fail = [&](const std::string& what) {
    cannotWrite(folder, "it holds " + what + ", which they would replace");
  };
  const auto resolved = [](const fs::path& path) {
    std::error_code error;
    const fs::path real = fs::weakly_canonical(path, error);
    return error ? path : real;
  };
  for (const std::string& input : inputs) {
    std::error_code error;
    const fs::path named = fs::absolute(input, error).lexically_normal();
    // The folders on the way resolved and the last name as it is (a link in
    // the folder would go), or all of it resolved (a link to a file in it).
    if (holds(target, resolved(named.parent_path()) / named.filename()) || holds(target, resolved(named)))
      fail("the input " + input);
  }
  // Hard links, as deep as kleg writes (a file, or a subfolder's file):
  // anything deeper is refused by checkOutputFolder.
  std::error_code error;
  if (!fs::is_directory(fs::symlink_status(target, error))) return;
  for (const auto& entry : fs::directory_iterator(target, error)) {
    std::vector<fs::path> files{entry.path()};
    if (entry.is_directory(error) && !entry.is_symlink(error))
      for (const auto& inner : fs::directory_iterator(entry.path(), error)) files.push_back(inner.path());
    for (const fs::path& file : files) {
      if (!fs::is_regular_file(fs::symlink_status(file, error))) continue;
      const std::string input = inputNamed(file, inputs);
      if (!input.empty())
        fail(folder + "/" + file.lexically_relative(target).string() + ", a hard link to the input " + input);
    }
  }
}

OutputFolder::OutputFolder(std::string folder, double lock_wait) : folder_(std::move(folder)) {
  while (folder_.size() > 1 && folder_.back() == '/') folder_.pop_back();
  try {
    open(lock_wait);
  } catch (...) {
    release();
    throw;
  }
}

void OutputFolder::open(double lock_wait) {
  const fs::path target = resolve(folder_);
  target_ = target.string();
  check(folder_, target);
  const auto fail = [&](const std::string& why) { cannotWrite(folder_, why); };
  std::error_code error;
  fs::create_directories(target.parent_path(), error);
  if (error) fail(error.message());

  lock_path_ = sibling(target, "lock");
  const auto start = std::chrono::steady_clock::now();
  const bool wait = !(lock_wait < kWaitForever);
  for (;;) {
    lock_ = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    if (lock_ < 0) fail(lock_path_ + ": " + std::strerror(errno));
    while (::flock(lock_, wait ? LOCK_EX : LOCK_EX | LOCK_NB) != 0) {
      if (errno != EINTR && errno != EWOULDBLOCK) fail(lock_path_ + ": " + std::strerror(errno));
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > lock_wait)
        fail("another kleg is still writing into it");
      if (errno == EWOULDBLOCK) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    // The holder before us removes the lock file when it is done: ours counts
    // only while the path still names it.
    struct stat held {}, named {};
    if (::fstat(lock_, &held) == 0 && ::stat(lock_path_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev)
      break;
    ::close(lock_);
    lock_ = -1;
  }
  locked_ = true;
  step();
  // Holding the lock, every staging or set-aside sibling is a killed writer's.
  removeLeftovers(target);
  step();
  staging_ = sibling(target, "new-" + std::to_string(::getpid()));
  if (::mkdir(staging_.c_str(), 0777) != 0) {
    const int why = errno;
    staging_.clear();
    fail(std::strerror(why));
  }
  step();
}

OutputFolder::~OutputFolder() { release(); }

void OutputFolder::release() {
  if (!committed_ && !staging_.empty()) {
    std::error_code error;
    fs::remove_all(staging_, error);
  }
  if (locked_) ::unlink(lock_path_.c_str());  // while still holding it: see open()
  if (lock_ >= 0) ::close(lock_);
  locked_ = false;
  lock_ = -1;
}

void OutputFolder::write(const std::string& name, const std::string& contents) {
  const std::string path = staging_ + "/" + name;
  if (const auto slash = name.rfind('/'); slash != std::string::npos) {
    std::error_code error;
    fs::create_directories(staging_ + "/" + name.substr(0, slash), error);
    if (error) throw OutputError("cannot write " + folder_ + "/" + name + ": " + error.message());
  }
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  bool ok = fd >= 0;
  for (std::size_t done = 0; ok && done < contents.size();) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    ok = n > 0;
    if (ok) done += static_cast<std::size_t>(n);
  }
  // Its data starts on its way to disk now; commit() waits for it. Flushed
  // one by one here, each file would wait for a journal commit of its own.
  if (ok) ::sync_file_range(fd, 0, 0, SYNC_FILE_RANGE_WRITE);
  const int why = errno;
  if (fd >= 0 && ::close(fd) != 0) ok = false;
  if (!ok) throw OutputError("cannot write " + folder_ + "/" + name + ": " + std::strerror(why ? why : EIO));
  written_.push_back(name);
  step();
}

std::vector<std::string> OutputFolder::stagedFiles() const {
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& entry : fs::recursive_directory_iterator(staging_, error))
    if (!entry.is_directory(error)) names.push_back(fs::path(entry.path()).lexically_relative(staging_).string());
  return names;
}

void OutputFolder::keepOnlyWritten() {
  std::error_code error;
  for (const std::string& name : stagedFiles())
    if (std::find(written_.begin(), written_.end(), name) == written_.end()) fs::remove(staging_ + "/" + name, error);
  // Subfolders the figures made and nothing written holds.
  std::vector<fs::path> folders;
  for (const auto& entry : fs::recursive_directory_iterator(staging_, error))
    if (entry.is_directory(error)) folders.push_back(entry.path());
  for (auto it = folders.rbegin(); it != folders.rend(); ++it)
    if (fs::is_empty(*it, error)) fs::remove(*it, error);
}

std::vector<std::string> OutputFolder::commit() {
  const auto fail = [&](const std::string& why) { cannotWrite(folder_, why); };
  std::vector<std::string> names = written_, others;
  std::error_code error;
  for (const std::string& name : stagedFiles())
    if (std::find(names.begin(), names.end(), name) == names.end()) others.push_back(name);
  std::sort(others.begin(), others.end());
  names.insert(names.end(), others.begin(), others.end());
  if (const std::string failed = syncTogether(staging_, written_); !failed.empty())
    fail("cannot flush " + failed + ": " + std::strerror(errno));
  step();

  // The swap is not flushed after it: a crash that loses it leaves the
  // previous outputs, whole, and the removal of those below is lost with it
  // (the journal keeps the order), so a reader still sees one run's files.
  if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) == 0) {
    committed_ = true;
    step();
    removeTogether(staging_);  // now the previous outputs
  } else if (errno == ENOENT) {
    if (std::rename(staging_.c_str(), target_.c_str()) != 0) fail(std::strerror(errno));
    committed_ = true;
  } else if (errno == EINVAL || errno == ENOSYS || errno == ENOTSUP) {
    // A file system without an atomic exchange: the folder is missing, never
    // mixed, between the two renames.
    const std::string aside = sibling(fs::path(target_), "old-" + std::to_string(::getpid()));
    if (std::rename(target_.c_str(), aside.c_str()) != 0) fail(std::strerror(errno));
    step();
    if (std::rename(staging_.c_str(), target_.c_str()) != 0) {
      const int why = errno;
      std::rename(aside.c_str(), target_.c_str());
      fail(std::strerror(why));
    }
    committed_ = true;
    step();
    removeTogether(aside);
  } else {
    fail(std::strerror(errno));
  }
  step();
  std::vector<std::string> paths;
  for (const std::string& name : names) paths.push_back(folder_ + "/" + name);
  return paths;
}

}  // namespace kleg
