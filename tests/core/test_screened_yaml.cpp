/// A scenario file's YAML parsed once where the screen would pass it: the
/// same nodes as yaml-cpp's own load, and the screen's message, line and key
/// wherever the screen refuses the text, including texts yaml-cpp's load
/// alone would read in part and accept.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>
#include <vector>

#include "kleg/core/input/error.h"
#include "kleg/core/input/screened_yaml.h"
#include "kleg/core/input/yaml_screen.h"
#include "support/run_kleg.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;

/// What an InputError says, or "" when `load` throws none.
template <class Load>
std::string refusal(Load&& load) {
  try {
    load();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ScreenedYaml, EveryExampleLoadsAsYamlCppLoadsIt) {
  int examples = 0;
  for (const auto& entry : fs::directory_iterator(KLEG_EXAMPLES_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string text = readText(entry.path());
    const YAML::Node node = loadScreenedYaml(text, entry.path().string());
    EXPECT_EQ(YAML::Dump(node), YAML::Dump(YAML::Load(text))) << entry.path();
    EXPECT_EQ(node.Mark().line, YAML::Load(text).Mark().line) << entry.path();
    ++examples;
  }
  EXPECT_GT(examples, 20);
}

TEST(ScreenedYaml, TextsTheScreenRefusesAreRefusedAsItRefusesThem) {
  // Each is refused by the screen. yaml-cpp's load, which reads the first
  // document, accepts the first five: the markers at a line's start, the
  // indented top and the flow top each let a document end before the text.
  const std::vector<std::string> texts = {
      "a: 1\n---\nb: 2\n",                           // a second document
      "  a: 1\nb: 2\n",                              // an indented top, then a second document
      "a: 1\n...\nb: 2\n",                           // a document end, then another
      "[0, 20,task.goal= 0], st5t5d.=.1",            // what followed the list is another document
      "a: 1\n--- [1, 2\n",                           // a syntax error in the second document
      "a: 1\nb: \"R\xe9\"\nc: 2\nd: [1, 2\n",        // not UTF-8 on line 2 before a syntax error on line 4
      "a: " + std::string(40, '[') + std::string(40, ']') + "\n",  // nested too deep
      "a: \"\\uD800\"\n",                            // an escaped surrogate: not UTF-8 once read
      "a: 1\nb: [1,\n",                              // unclosed
      "",                                            // empty: null, refused by the caller
  };
  for (const std::string& text : texts) {
    const std::string screened = refusal([&] { screenYaml(text, "s.yaml", "", true); });
    const std::string loaded = refusal([&] { (void)loadScreenedYaml(text, "s.yaml"); });
    EXPECT_FALSE(screened.empty() && !text.empty()) << text;
    EXPECT_EQ(loaded, screened) << text;
  }
  EXPECT_NE(refusal([&] { (void)loadScreenedYaml(texts[0], "s.yaml"); }).find("s.yaml:2: a second YAML document"), std::string::npos);
  EXPECT_TRUE(loadScreenedYaml("", "s.yaml").IsNull());
  EXPECT_TRUE(loadScreenedYaml("# only a comment\n", "s.yaml").IsNull());
}

TEST(ScreenedYaml, AnAliasBelowTheDepthLimitLoadsWhereItsAnchorNestsDeeper) {
  // The screen sees an alias as one node: 20 + 20 levels through the alias
  // are not nesting.
  const std::string deep = std::string(20, '[') + "1" + std::string(20, ']');
  const std::string text = "a: &deep " + deep + "\nb: " + std::string(19, '[') + "*deep" + std::string(19, ']') + "\n";
  const YAML::Node node = loadScreenedYaml(text, "s.yaml");
  EXPECT_EQ(YAML::Dump(node), YAML::Dump(YAML::Load(text)));
}

TEST(ScreenedYaml, AliasesRepeatedBeyondTheTextsSizeEndTheWalk) {
  // Nine levels of ten aliases each: 10⁹ nodes through the aliases, from a
  // text of a few hundred bytes.
  std::string text = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int level = 1; level < 10; ++level) {
    const std::string below = "*l" + std::to_string(level - 1);
    text += "l" + std::to_string(level) + ": &l" + std::to_string(level) + " [";
    for (int i = 0; i < 10; ++i) text += (i ? ", " : "") + below;
    text += "]\n";
  }
  const YAML::Node node = loadScreenedYaml(text, "s.yaml");
  EXPECT_EQ(node["l9"].size(), 10u);
  EXPECT_EQ(node["l9"][0][0][0][0][0][0][0][0][0][0].Scalar(), "x");
}

}  // namespace
}  // namespace kleg::test
