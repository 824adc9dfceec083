#include "kleg/core/input/error.h"

namespace kleg {
namespace {

std::string formatInputError(const SourceLocation& where, const std::string& key,
                             const std::string& message) {
  std::string text = where.file.empty() ? "<input>" : where.file;
  if (where.line > 0) text += ":" + std::to_string(where.line);
  text += ": ";
  if (!key.empty()) text += key + ": ";
  return text + message;
}

}  // namespace

InputError::InputError(SourceLocation where, std::string key, const std::string& message)
    : std::runtime_error(formatInputError(where, key, message)),
      where_(std::move(where)),
      key_(std::move(key)) {}

}  // namespace kleg
