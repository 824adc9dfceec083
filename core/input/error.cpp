#include "kleg/core/input/error.h"

#include <cstdio>

namespace kleg {

std::string quantityText(double value, const std::string& unit) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return unit.empty() ? text : std::string(text) + " " + unit;
}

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
