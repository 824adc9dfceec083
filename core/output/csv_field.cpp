#include "kleg/core/output/csv_field.h"

#include <charconv>
#include <cmath>

namespace kleg {

std::string csvField(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string_view("\"\"") : std::string_view(&c, 1);
  return quoted + "\"";
}

void appendCsvNumber(std::string& text, double value, int digits) {
  if (std::isnan(value)) {
    text += "nan";
    return;
  }
  char buffer[32];
  const std::to_chars_result end = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, digits);
  text.append(buffer, end.ptr);
}

}  // namespace kleg
