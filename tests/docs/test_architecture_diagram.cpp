/// docs/architecture.md's class diagram names types that exist: every class
/// it names is defined in a header under core/, phases/, solvers/ or
/// replan/, and every member it lists appears in that header. A rename that
/// forgets the diagram fails here.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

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
