#pragma once
/// Scenario numbers read without a stream: a plain decimal text is read
/// with std::from_chars, which rounds as yaml-cpp's stream conversion does
/// (both give the double nearest the decimal value), in a tenth of its time.

#include <optional>
#include <string_view>

namespace kleg {

/// The value of `text` when it is a plain decimal number, [+-]digits[.digits]
/// or [+-].digits, with an optional exponent e[+-]digits, and lies within the
/// range of a double (no overflow, no underflow to zero or below the normal
/// numbers); otherwise none, and the caller reads it as before.
std::optional<double> decimalNumber(std::string_view text);

}  // namespace kleg
