#include "kleg/core/input/input_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>

namespace kleg {
namespace {

/// strerror's text, starting lower case to read after the file's name.
std::string reason(int error) {
  if (error == ENOENT) return "does not exist";
  std::string text = std::strerror(error);
  if (!text.empty()) text[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
  return "cannot be read: " + text;
}

std::string tooLarge(const std::string& size, std::size_t max_bytes) {
  return size + ", more than the " + std::to_string(max_bytes) + " bytes kleg reads";
}

}  // namespace

InputFile readInputFile(const std::string& path, std::size_t max_bytes) {
  InputFile file;
  struct stat status {};
  if (::stat(path.c_str(), &status) != 0) {
    file.problem = reason(errno);
    return file;
  }
  if (S_ISDIR(status.st_mode)) {
    file.problem = "is a directory, not a file";
    return file;
  }
  if (!S_ISREG(status.st_mode)) {
    file.problem = "is not a regular file (a device, a pipe or a socket)";
    return file;
  }
  if (static_cast<unsigned long long>(status.st_size) > max_bytes) {
    file.problem = tooLarge("is " + std::to_string(status.st_size) + " bytes", max_bytes);
    return file;
  }
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    file.problem = reason(errno);
    return file;
  }
  // Read one byte past the limit: a file that grew since stat is caught too.
  file.text.resize(static_cast<std::size_t>(status.st_size) + 1);
  std::size_t used = 0;
  while (true) {
    if (used == file.text.size()) {
      if (used > max_bytes) break;
      file.text.resize(std::min(max_bytes + 1, 2 * used + 4096));
    }
    const ssize_t got = ::read(fd, file.text.data() + used, file.text.size() - used);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) {
      file.problem = reason(errno);
      break;
    }
    if (got == 0) break;
    used += static_cast<std::size_t>(got);
  }
  ::close(fd);
  if (file.problem.empty() && used > max_bytes) file.problem = tooLarge("has grown", max_bytes);
  file.text.resize(file.problem.empty() ? used : 0);
  return file;
}

}  // namespace kleg
