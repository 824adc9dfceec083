#include "kleg/core/input/error.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace kleg {

std::string quantityText(double value, const std::string& unit) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return unit.empty() ? text : std::string(text) + " " + unit;
}

std::string roundedText(double value, int significant) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", significant, value);
  const double magnitude = std::abs(value);
  if (std::strchr(text, 'e') == nullptr || !(magnitude >= 1e-4 && magnitude < 1e9)) return text;
  // The digits %g kept, written without the exponent.
  const double rounded = std::strtod(text, nullptr);
  const int exponent = static_cast<int>(std::floor(std::log10(std::abs(rounded))));
  std::snprintf(text, sizeof text, "%.*f", std::max(0, significant - 1 - exponent), rounded);
  return text;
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
