/// docs/architecture.md's class diagram names types that exist: every class
/// it names is defined in a header under core/, phases/, solvers/ or
/// replan/, and every member it lists appears in that header. A rename that
/// forgets the diagram fails here. Its figure of core's folders and their
/// table follow the order of tools/ci/layers.sh, and the figure's arrows are
/// the includes between the folders.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "support/layer_check.h"

namespace {

std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The lines of the ```mermaid block that starts with classDiagram.
std::vector<std::string> classDiagram(const std::string& markdown) {
  std::istringstream in(markdown);
  std::vector<std::string> lines;
  std::string line;
  bool fence = false, diagram = false;
  while (std::getline(in, line)) {
    if (line.rfind("```mermaid", 0) == 0) {
      fence = true;
      continue;
    }
    if (fence && line.rfind("```", 0) == 0) {
      if (diagram) break;
      fence = false;
      continue;
    }
    if (fence && line.find("classDiagram") != std::string::npos) diagram = true;
    else if (diagram) lines.push_back(line);
  }
  return lines;
}

struct Diagram {
  std::set<std::string> classes;
  std::map<std::string, std::set<std::string>> members;  ///< class -> member names
};

Diagram parse(const std::vector<std::string>& lines) {
  static const std::regex class_line(R"(^\s*class\s+([A-Za-z_]\w*)\s*(\{)?\s*$)");
  static const std::regex member_line(R"(^\s*[+#~-]\s*(?:[\w<>~]+\s+)?([A-Za-z_]\w*)\s*(\()?)");
  static const std::regex arrow(R"((<\|--|\*--|o--|-->|\.\.>|\.\.\|>|--))");
  static const std::regex quoted("\"[^\"]*\"");
  static const std::regex identifier(R"([A-Za-z_]\w*)");
  Diagram d;
  std::string open;  // the class whose body is being read
  for (const std::string& raw : lines) {
    std::smatch m;
    if (!open.empty()) {
      if (raw.find('}') != std::string::npos) open.clear();
      else if (std::regex_search(raw, m, member_line)) d.members[open].insert(m[1]);
      continue;
    }
    if (std::regex_match(raw, m, class_line)) {
      d.classes.insert(m[1]);
      if (m[2].matched) open = m[1];
      continue;
    }
    if (!std::regex_search(raw, arrow)) continue;
    std::string relation = raw.substr(0, raw.find(':'));
    relation = std::regex_replace(relation, quoted, " ");
    relation = std::regex_replace(relation, arrow, " ");
    for (std::sregex_iterator it(relation.begin(), relation.end(), identifier), end; it != end; ++it)
      d.classes.insert(it->str());
  }
  return d;
}

/// Header text by the class or struct it defines.
std::map<std::string, std::string> definitions(const std::filesystem::path& root) {
  static const std::regex definition(R"(\b(?:class|struct)\s+([A-Za-z_]\w*)\s*(?:final\s*)?[:{])");
  std::map<std::string, std::string> found;
  for (const char* layer : {"core", "phases", "solvers", "replan"}) {
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root / layer)) {
      if (entry.path().extension() != ".h") continue;
      const std::string text = readFile(entry.path());
      for (std::sregex_iterator it(text.begin(), text.end(), definition), end; it != end; ++it)
        found[(*it)[1]] += text;
    }
  }
  return found;
}

/// The lines inside `subgraph core` of the ```mermaid flowchart.
std::vector<std::string> coreSubgraph(const std::string& markdown) {
  static const std::regex end(R"(\s*end\s*)");
  std::istringstream in(markdown);
  std::vector<std::string> lines;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.find("subgraph core[") != std::string::npos) inside = true;
    else if (inside && std::regex_match(line, end)) break;
    else if (inside) lines.push_back(line);
  }
  return lines;
}

struct CoreFigure {
  std::vector<std::string> folders;  ///< in the order the figure declares them
  std::set<std::pair<std::string, std::string>> arrows;
};

CoreFigure coreFigure(const std::vector<std::string>& lines) {
  static const std::regex node(R"(^\s*(\w+)\["core/(\w+)/"\]\s*$)");
  static const std::regex arrow(R"(^\s*(\w+)\s*-->\s*(\w+)\s*$)");
  CoreFigure figure;
  std::map<std::string, std::string> folder_of;  // node id -> folder
  for (const std::string& line : lines) {
    std::smatch m;
    if (std::regex_match(line, m, node)) {
      folder_of[m[1]] = m[2];
      figure.folders.push_back(m[2]);
    } else if (std::regex_match(line, m, arrow)) {
      figure.arrows.insert({folder_of.count(m[1]) ? folder_of[m[1]] : "?" + m[1].str(),
                            folder_of.count(m[2]) ? folder_of[m[2]] : "?" + m[2].str()});
    } else if (line.find_first_not_of(" ") != std::string::npos) {
      ADD_FAILURE() << "docs/architecture.md: a line of core's figure that is neither a folder nor an arrow: " << line;
    }
  }
  return figure;
}

/// The folders of the table of core's folders, top to bottom.
std::vector<std::string> coreTable(const std::string& markdown) {
  static const std::regex row(R"(^\| `core/(\w+)/` \|)");
  std::istringstream in(markdown);
  std::vector<std::string> folders;
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (std::regex_search(line, m, row)) folders.push_back(m[1]);
  }
  return folders;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : " ") + name;
  return text;
}

TEST(ArchitectureDiagram, CoreFoldersFollowTheLayerCheck) {
  const std::string markdown = readFile(std::filesystem::path(KLEG_SOURCE_DIR) / "docs" / "architecture.md");
  const std::vector<std::string> order = kleg::test::coreFolders();
  ASSERT_GE(order.size(), 10u) << "layers.sh --order printed too few folders";
  const CoreFigure figure = coreFigure(coreSubgraph(markdown));
  EXPECT_EQ(joined(figure.folders), joined(order)) << "docs/architecture.md: core's figure, lowest first";
  EXPECT_EQ(joined(coreTable(markdown)), joined(order)) << "docs/architecture.md: the table of core's folders";

  std::map<std::string, std::size_t> rank;
  for (std::size_t i = 0; i < order.size(); ++i) rank[order[i]] = i;
  for (const auto& [from, to] : figure.arrows)
    EXPECT_TRUE(rank.count(from) && rank.count(to) && rank[to] < rank[from])
        << "docs/architecture.md draws " << from << " --> " << to << ", which does not point down the order";
  std::set<std::pair<std::string, std::string>> includes;
  for (const auto& edge : kleg::test::coreFolderEdges()) includes.insert(edge);
  ASSERT_FALSE(includes.empty()) << "layers.sh --core printed no includes between core's folders";
  for (const auto& [from, to] : includes)
    EXPECT_TRUE(figure.arrows.count({from, to})) << "core/" << from << " includes core/" << to
                                                 << "; docs/architecture.md draws no arrow " << from << " --> " << to;
  for (const auto& [from, to] : figure.arrows)
    EXPECT_TRUE(includes.count({from, to})) << "docs/architecture.md draws " << from << " --> " << to
                                            << ", but no file of core/" << from << " includes core/" << to;
}

TEST(ArchitectureDiagram, CoreFigureParserSeesFoldersAndArrows) {
  const CoreFigure figure = coreFigure(coreSubgraph(
      "flowchart BT\n  subgraph core[\"kleg_core\"]\n    low[\"core/low/\"]\n    high[\"core/high/\"]\n"
      "    high --> low\n  end\n  other --> core\n"));
  EXPECT_EQ(figure.folders, (std::vector<std::string>{"low", "high"}));
  EXPECT_EQ(figure.arrows, (std::set<std::pair<std::string, std::string>>{{"high", "low"}}));
}

TEST(ArchitectureDiagram, EveryClassExistsInTheHeaders) {
  const std::filesystem::path root = KLEG_SOURCE_DIR;
  const Diagram diagram = parse(classDiagram(readFile(root / "docs" / "architecture.md")));
  ASSERT_GE(diagram.classes.size(), 20u) << "the class diagram was not found or not parsed";
  const auto headers = definitions(root);
  for (const std::string& name : diagram.classes) {
    const auto header = headers.find(name);
    if (header == headers.end()) {
      ADD_FAILURE() << "docs/architecture.md names " << name << ", which no header under core/, phases/, solvers/ or replan/ defines";
      continue;
    }
    const auto listed = diagram.members.find(name);
    if (listed == diagram.members.end()) continue;
    for (const std::string& member : listed->second)
      EXPECT_TRUE(std::regex_search(header->second, std::regex("\\b" + member + "\\b")))
          << "docs/architecture.md lists " << name << "::" << member << ", which its header does not have";
  }
}

TEST(ArchitectureDiagram, ParserSeesClassesRelationsAndMembers) {
  const Diagram d = parse({"  class Alpha {", "    +Beta beta", "    +run(x) int", "  }", "  Alpha <|-- Gamma",
                           "  Alpha \"1\" *-- \"many\" Delta : owns"});
  EXPECT_EQ(d.classes, (std::set<std::string>{"Alpha", "Gamma", "Delta"}));
  EXPECT_EQ(d.members.at("Alpha"), (std::set<std::string>{"beta", "run"}));
}

}  // namespace
