#include "kleg/core/terrain/height_grid_file.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <string_view>

#include "kleg/core/input/input_file.h"
#include "kleg/core/input/limits.h"

namespace kleg {
namespace {

constexpr int kMinGridSide = 2;        ///< a cubic patch needs two samples per axis
constexpr long long kMaxPgmGrey = 65535;   ///< largest maxval the PGM format allows
constexpr long long kMaxPgmSide = 1 << 20;  ///< larger widths or heights are a corrupt header

std::string samplesText() { return std::to_string(limits::kGridSamples) + " samples"; }

/// Raises errors against the terrain file, with the scenario key.
class FileErrors {
 public:
  FileErrors(std::string path, std::string key) : path_(std::move(path)), key_(std::move(key)) {}
  [[noreturn]] void fail(int line, const std::string& message) const {
    throw InputError({path_, line}, key_, message);
  }

 private:
  std::string path_;
  std::string key_;
};

std::string_view trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

bool endsWithPgm(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".pgm";
}

void checkSize(const GridSamples& grid, const FileErrors& errors) {
  if (grid.rows < kMinGridSide || grid.cols < kMinGridSide)
    errors.fail(0, "a heightmap needs at least 2×2 samples, found " + std::to_string(grid.rows) + "×" +
                       std::to_string(grid.cols));
}

/// Heights are values × scale, within ±limits::kCoordinate.
GridSamples readCsv(std::string_view text, double scale, const FileErrors& errors) {
  GridSamples grid;
  grid.format = GridSamples::Format::csv;
  int line_number = 0;
  std::vector<double> row;
  for (std::size_t begin = 0; begin < text.size();) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    std::string_view line = text.substr(begin, end - begin);
    begin = end + 1;
    ++line_number;
    if (line_number == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);  // UTF-8 byte-order mark
    const std::string_view content = trim(line);
    if (content.empty() || content[0] == '#') continue;
    row.clear();
    for (std::size_t field_begin = 0; field_begin <= content.size();) {
      const std::size_t comma = std::min(content.find(',', field_begin), content.size());
      const std::string_view value = trim(content.substr(field_begin, comma - field_begin));
      field_begin = comma + 1;
      const int column = static_cast<int>(row.size()) + 1;
      if (value.empty())
        errors.fail(line_number, comma == content.size() && column > 1
                                     ? "empty value after the last comma"
                                     : "empty value in column " + std::to_string(column));
      double number = 0.0;
      const char* stop_at = value.data() + value.size();
      const auto [stop, status] = std::from_chars(value.data(), stop_at, number);
      const std::string shown = "'" + std::string(value.substr(0, 40)) + "' in column " + std::to_string(column);
      if (status != std::errc() || stop != stop_at) errors.fail(line_number, shown + " is not a number");
      if (!std::isfinite(number)) errors.fail(line_number, shown + " is not a finite number");
      if (!(std::abs(number * scale) <= limits::kCoordinate))
        errors.fail(line_number, shown + (scale == 1.0 ? "" : " × scale " + quantityText(scale)) +
                                     " is a height beyond the ±" + quantityText(limits::kCoordinate, "m") +
                                     " kleg accepts");
      row.push_back(number);
      if (static_cast<long long>(grid.values.size() + row.size()) > limits::kGridSamples)
        errors.fail(line_number, "the heightmap has more than the " + samplesText() + " kleg reads");
    }
    if (grid.rows == 0) {
      grid.cols = static_cast<int>(row.size());
    } else if (static_cast<int>(row.size()) != grid.cols) {
      errors.fail(line_number, "row has " + std::to_string(row.size()) + " values, the first row has " +
                                   std::to_string(grid.cols));
    }
    grid.values.insert(grid.values.end(), row.begin(), row.end());
    ++grid.rows;
  }
  if (grid.rows == 0) errors.fail(0, "no heights in the file");
  checkSize(grid, errors);
  return grid;
}

/// A cursor over a PGM file that skips whitespace and '#' comments and knows
/// its line.
class PgmReader {
 public:
  PgmReader(const std::string& data, const FileErrors& errors) : data_(data), errors_(errors) {}

  int line() const { return line_; }
  /// The line of the last token read (where a file that ends too early stops).
  int tokenLine() const { return token_line_; }
  std::size_t position() const { return pos_; }
  /// The next whitespace-separated token as a non-negative integer; `what`
  /// names it in errors. Returns false at the end of the data.
  bool nextInteger(long long& value, const std::string& what) {
    skipSpace();
    if (pos_ >= data_.size()) return false;
    token_line_ = line_;
    const std::size_t start = pos_;
    while (pos_ < data_.size() && !std::isspace(static_cast<unsigned char>(data_[pos_])) && data_[pos_] != '#')
      ++pos_;
    const std::string token = data_.substr(start, pos_ - start);
    const auto [stop, status] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (status != std::errc() || stop != token.data() + token.size() || value < 0)
      errors_.fail(line_, "expected " + what + ", found '" + token + "'");
    return true;
  }

  /// The header ends with exactly one whitespace byte before binary samples.
  void skipOneSeparator() {
    if (pos_ >= data_.size() || !std::isspace(static_cast<unsigned char>(data_[pos_])))
      errors_.fail(line_, "expected a single whitespace after maxval");
    if (data_[pos_] == '\n') ++line_;
    ++pos_;
  }

 private:
  void skipSpace() {
    while (pos_ < data_.size()) {
      const char c = data_[pos_];
      if (c == '#') {
        while (pos_ < data_.size() && data_[pos_] != '\n') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        if (c == '\n') ++line_;
        ++pos_;
      } else {
        return;
      }
    }
  }

  const std::string& data_;
  const FileErrors& errors_;
  std::size_t pos_ = 2;  // after the magic number
  int line_ = 1;
  int token_line_ = 1;
};

GridSamples readPgm(const std::string& data, const FileErrors& errors) {
  if (data.size() < 2 || data[0] != 'P' || (data[1] != '2' && data[1] != '5'))
    errors.fail(1, "not a PGM file: it must start with P2 (ASCII) or P5 (binary)");
  const bool binary = data[1] == '5';
  PgmReader reader(data, errors);
  long long width = 0;
  long long height = 0;
  long long maxval = 0;
  const auto header = [&](long long& value, const std::string& what) {
    if (!reader.nextInteger(value, what)) errors.fail(reader.tokenLine(), "bad PGM header: it ends before the " + what);
  };
  header(width, "the width");
  header(height, "the height");
  header(maxval, "maxval");
  if (width < 1 || height < 1 || width > kMaxPgmSide || height > kMaxPgmSide)
    errors.fail(reader.line(), "bad PGM header: size " + std::to_string(width) + "×" + std::to_string(height));
  if (width * height > limits::kGridSamples)
    errors.fail(reader.line(), "the PGM header asks for " + std::to_string(width) + "×" + std::to_string(height) +
                                   ", more than the " + samplesText() + " kleg reads");
  if (maxval < 1 || maxval > kMaxPgmGrey)
    errors.fail(reader.line(), "bad PGM header: maxval " + std::to_string(maxval) + " is not in 1..65535");

  GridSamples grid;
  grid.format = GridSamples::Format::pgm;
  grid.rows = static_cast<int>(height);
  grid.cols = static_cast<int>(width);
  const std::size_t count = static_cast<std::size_t>(width * height);
  grid.values.reserve(count);
  if (binary) {
    reader.skipOneSeparator();
    const std::size_t bytes_per_sample = maxval < 256 ? 1 : 2;
    const std::size_t available = (data.size() - reader.position()) / bytes_per_sample;
    if (available < count)
      errors.fail(reader.tokenLine(), "truncated: the header asks for " + std::to_string(count) +
                                          " samples, the file holds " + std::to_string(available));
    const auto* bytes = reinterpret_cast<const unsigned char*>(data.data() + reader.position());
    for (std::size_t i = 0; i < count; ++i) {
      const long long grey = bytes_per_sample == 1 ? bytes[i] : (bytes[2 * i] << 8) | bytes[2 * i + 1];
      if (grey > maxval) errors.fail(0, "sample " + std::to_string(i) + " exceeds maxval");
      grid.values.push_back(static_cast<double>(grey));
    }
  } else {
    for (std::size_t i = 0; i < count; ++i) {
      long long grey = 0;
      if (!reader.nextInteger(grey, "a grey level"))
        errors.fail(reader.tokenLine(), "truncated: expected " + std::to_string(count) + " samples, found " +
                                       std::to_string(i));
      if (grey > maxval)
        errors.fail(reader.line(), "grey level " + std::to_string(grey) + " exceeds maxval " + std::to_string(maxval));
      grid.values.push_back(static_cast<double>(grey));
    }
  }
  checkSize(grid, errors);
  return grid;
}

}  // namespace

GridSamples parseGridSamples(const std::string& data, const std::string& path, const std::string& key,
                             double csv_scale) {
  const FileErrors errors(path, key);
  const bool pgm_magic = data.size() >= 2 && data[0] == 'P' && (data[1] == '2' || data[1] == '5');
  return pgm_magic || endsWithPgm(path) ? readPgm(data, errors) : readCsv(data, csv_scale, errors);
}

GridSamples readGridSamples(const std::string& path, const ConfigNode& file_node, double csv_scale) {
  const InputFile file = readInputFile(path, limits::kHeightmapBytes);
  if (!file.problem.empty()) file_node.fail("the terrain file '" + path + "' " + file.problem);
  return parseGridSamples(file.text, path, file_node.key(), csv_scale);
}

}  // namespace kleg
