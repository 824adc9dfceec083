#pragma once
/// Errors in what a user hands kleg: a scenario, a terrain file, a command line.
/// They carry where they happened so the message can name file, line and key.

#include <stdexcept>
#include <string>

namespace kleg {

/// A place in an input file. line is 1-based; 0 when unknown (a whole file).
struct SourceLocation {
  std::string file;
  int line = 0;
};

/// A number as messages write it, %g with its unit: "0.05 s", "10000 m", "10".
std::string quantityText(double value, const std::string& unit = "");
/// `value` rounded to `significant` digits, for a sentence: written out in
/// full between 10⁻⁴ and 10⁹ ("126100", "30000", "0.0005"), where printf's
/// %g would give "1.261e+05"; in e-notation only beyond.
std::string roundedText(double value, int significant = 4);

/// Bad input: printed as one line "file:line: key: message", exit status 2.
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, std::string key, const std::string& message);

  const SourceLocation& where() const { return where_; }
  const std::string& key() const { return key_; }

 private:
  SourceLocation where_;
  std::string key_;
};

}  // namespace kleg
