#pragma once
/// A CSV file kleg writes (a header, then rows of numbers; nan where a value
/// does not exist), read back for the tests.

#include <istream>
#include <sstream>
#include <string>
#include <vector>

namespace kleg::test {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;

  /// The index of the column `name`, −1 when there is none.
  int column(const std::string& name) const {
    for (std::size_t c = 0; c < header.size(); ++c)
      if (header[c] == name) return static_cast<int>(c);
    return -1;
  }
};

inline CsvTable parseCsv(const std::string& text) {
  CsvTable csv;
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  std::istringstream names(line);
  for (std::string name; std::getline(names, name, ',');) csv.header.push_back(name);
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::vector<double> row;
    for (std::string field; std::getline(fields, field, ',');) row.push_back(std::stod(field));
    csv.rows.push_back(row);
  }
  return csv;
}

}  // namespace kleg::test
