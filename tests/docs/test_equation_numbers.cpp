/// docs/model.md numbers its equations (1), (2), … at the end of their
/// lines in the displayed formulas; every "eq (N)", "eqs (N)–(M)" or
/// "rows (N)" that the docs and the source comments cite must be one of
/// them, so a citation cannot point at an equation that is not there.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "docs/doc_reading.h"

namespace kleg::test {
namespace {

/// The labels "(N)" that end lines of model.md's fenced formulas, in order.
std::vector<int> equationLabels() {
  std::vector<int> labels;
  bool fence = false;
  const std::regex label(R"re(\s\((\d+)\)\s*$)re");
  for (const std::string& line : lines(readDoc("docs/model.md"))) {
    const std::size_t start = line.find_first_not_of(' ');
    if (start != std::string::npos && line.compare(start, 3, "```") == 0) fence = !fence;
    std::smatch m;
    // Displayed formulas are indented four spaces or fenced.
    if ((fence || line.rfind("    ", 0) == 0) && std::regex_search(line, m, label)) labels.push_back(std::stoi(m[1]));
  }
  return labels;
}

struct Citation {
  std::string file;
  int number;
};

/// Every equation number cited in a text: "eq (7)", "eqs (1)–(2)", "rows (5)
/// and (6)", "eqs (5)–(7) and (8)".
void collectCitations(const std::string& file, const std::string& text, std::vector<Citation>& out) {
  const std::regex cited(R"re(\b(?:eqs?|rows?|row)\.?\s+\(\d+\)(?:\s*(?:–|-|and|,)\s*\(\d+\))*)re");
  const std::regex number(R"re(\((\d+)\))re");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), cited); it != std::sregex_iterator(); ++it) {
    const std::string match = it->str();
    for (auto n = std::sregex_iterator(match.begin(), match.end(), number); n != std::sregex_iterator(); ++n)
      out.push_back({file, std::stoi((*n)[1])});
  }
}

std::vector<Citation> citations() {
  std::vector<Citation> found;
  for (const char* folder : {"docs", "core", "phases", "solvers", "replan", "tools", "tests"}) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(kRoot / folder)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".md" && ext != ".h" && ext != ".cpp" && ext != ".py")) continue;
      if (entry.path().filename() == "test_equation_numbers.cpp") continue;  // its own examples
      const std::string relative = std::filesystem::relative(entry.path(), kRoot).string();
      collectCitations(relative, readText(entry.path()), found);
    }
  }
  collectCitations("README.md", readDoc("README.md"), found);
  return found;
}

TEST(EquationNumbers, ModelMdNumbersItsEquationsOnceInOrder) {
  const std::vector<int> labels = equationLabels();
  ASSERT_FALSE(labels.empty());
  for (std::size_t i = 0; i < labels.size(); ++i)
    EXPECT_EQ(labels[i], static_cast<int>(i) + 1) << "the " << i + 1 << "th numbered equation of docs/model.md";
}

TEST(EquationNumbers, EveryCitedEquationIsNumberedInModelMd) {
  const std::vector<int> labels = equationLabels();
  const std::set<int> numbered(labels.begin(), labels.end());
  const std::vector<Citation> cited = citations();
  // The docs cite the dynamics and the orientation rows in many places.
  ASSERT_GE(cited.size(), 10u);
  for (const Citation& c : cited)
    EXPECT_TRUE(numbered.count(c.number)) << c.file << " cites eq (" << c.number << "), which docs/model.md does not number";
}

TEST(EquationNumbers, TheCitationReaderFindsEveryForm) {
  std::vector<Citation> found;
  collectCitations("x", "eq (7) integrated; eqs (1)–(2) of; rows (5) and (6) alone; eqs (5)–(7) and (8)", found);
  std::vector<int> numbers;
  for (const Citation& c : found) numbers.push_back(c.number);
  EXPECT_EQ(numbers, (std::vector<int>{7, 1, 2, 5, 6, 5, 7, 8}));
}

}  // namespace
}  // namespace kleg::test
