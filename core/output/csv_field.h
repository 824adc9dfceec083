#pragma once
/// One field of a CSV file as RFC 4180 writes it: every CSV kleg writes
/// (trajectory.csv, mpc.csv, compare.csv) passes its text through here, so a
/// name or a solver's message holding a comma, a quote or a line break stays
/// one field for any CSV reader.

#include <string>
#include <string_view>

namespace kleg {

/// `text` as it is when it holds none of , " CR LF; otherwise in double
/// quotes, each " doubled.
std::string csvField(std::string_view text);

/// Appends `value` as printf's %.{digits}g writes it, and "nan" for any NaN:
/// the numbers of trajectory.csv, without a stream's per-number cost.
void appendCsvNumber(std::string& text, double value, int digits = 10);

}  // namespace kleg
