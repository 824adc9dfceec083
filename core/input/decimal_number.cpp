#include "kleg/core/input/decimal_number.h"

#include <charconv>
#include <cmath>
#include <cstddef>
#include <limits>
#include <system_error>

namespace kleg {
namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }

/// The end of the digits that start at `at`.
std::size_t digitsEnd(std::string_view text, std::size_t at) {
  while (at < text.size() && isDigit(text[at])) ++at;
  return at;
}

/// Whether all of `text` is [+-]digits[.digits] or [+-].digits with an
/// optional e[+-]digits.
bool isPlainDecimal(std::string_view text) {
  std::size_t at = 0;
  if (at < text.size() && (text[at] == '+' || text[at] == '-')) ++at;
  const std::size_t integer_end = digitsEnd(text, at);
  bool digits = integer_end > at;
  at = integer_end;
  if (at < text.size() && text[at] == '.') {
    const std::size_t fraction_end = digitsEnd(text, at + 1);
    digits = digits || fraction_end > at + 1;
    at = fraction_end;
  }
  if (!digits) return false;
  if (at < text.size() && (text[at] == 'e' || text[at] == 'E')) {
    ++at;
    if (at < text.size() && (text[at] == '+' || text[at] == '-')) ++at;
    const std::size_t exponent_end = digitsEnd(text, at);
    if (exponent_end == at) return false;
    at = exponent_end;
  }
  return at == text.size();
}

}  // namespace

std::optional<double> decimalNumber(std::string_view text) {
  if (!isPlainDecimal(text)) return std::nullopt;
  const std::string_view number = text.front() == '+' ? text.substr(1) : text;
  double value = 0.0;
  const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), value);
  if (error != std::errc() || end != number.data() + number.size()) return std::nullopt;
  // Subnormal values: left to the stream, whose reading of them is its own.
  if (value != 0.0 && std::abs(value) < std::numeric_limits<double>::min()) return std::nullopt;
  return value;
}

}  // namespace kleg
