#pragma once
/// An output folder is replaced whole: a run writes every file (figures
/// included) into a fresh sibling folder `.NAME.kleg-new-PID` and swaps it in
/// with one rename, so a reader of NAME sees the previous outputs or the new
/// ones, complete, never a mix. A failed write, a full disk or a signal leaves
/// the previous outputs as they were. Writers into one folder take turns on a
/// lock (flock) of the sibling file `.NAME.kleg-lock`, which each removes
/// when done; the next writer removes what a killed one left.

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace kleg {

/// Outputs cannot go where they were asked to; the message names the path.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Whether kleg writes a file of this name into an output folder (any command).
bool isOutputFileName(const std::string& name);

/// Throws OutputError unless outputs can replace `folder`: absent, or a folder
/// holding only files kleg writes (or subfolders holding only those); not the current folder or one holding it;
/// it and the nearest existing folder above it writable. Creates nothing, so
/// a command can ask before it solves.
void checkOutputFolder(const std::string& folder);

/// An output is never one of its command's inputs. Throws OutputError naming
/// both paths when the file `output` is one of `inputs`: the same file by
/// device and inode, so also through a symlink or a hard link.
void checkNotAnInput(const std::string& output, const std::vector<std::string>& inputs);

/// The same for a folder that outputs replace whole: throws when one of
/// `inputs` lies inside `folder` (by the path it is named by or the file a
/// symlink leads to), or a file in it is one of them by inode (a hard link).
void checkHoldsNoInput(const std::string& folder, const std::vector<std::string>& inputs);

class OutputFolder {
 public:
  static constexpr double kWaitForever = std::numeric_limits<double>::infinity();

  /// Checks `folder`, creates its parents, takes the lock (waiting at most
  /// `lock_wait` seconds for another writer), removes what killed writers
  /// left and creates the staging folder.
  explicit OutputFolder(std::string folder, double lock_wait = kWaitForever);
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  /// Uncommitted, the staging folder is removed: the previous outputs stay.
  ~OutputFolder();

  /// Where files go until commit(), for a child process that writes some.
  const std::string& staging() const { return staging_; }

  /// Writes one file into the staging folder, flushed to disk; a `name` with
  /// a slash, "ipopt/solution.json", goes into a subfolder made for it.
  void write(const std::string& name, const std::string& contents);
  /// Removes from the staging folder what write() did not put there: the
  /// partial figures of a plotting run that failed or was stopped.
  void keepOnlyWritten();
  /// Swaps the staging folder in; returns the paths of its files, those
  /// written by write() first, in order.
  std::vector<std::string> commit();

 private:
  void open(double lock_wait);
  /// Every file in the staging folder, by its path relative to it.
  std::vector<std::string> stagedFiles() const;
  void release();

  std::string folder_;    ///< as given, for messages
  std::string target_;    ///< resolved
  std::string staging_;
  std::string lock_path_;
  int lock_ = -1;
  bool locked_ = false;
  std::vector<std::string> written_;
  bool committed_ = false;
};

}  // namespace kleg
