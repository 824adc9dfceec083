/// A scenario's YAML parsed once where the screen would pass it: the same
/// nodes as yaml-cpp's own load, the screen's first problem in reading
/// order where it would not, and a walk bounded where aliases repeat nodes.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

#include "kleg/core/input/error.h"
#include "kleg/core/input/screened_yaml.h"
#include "support/run_kleg.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;

TEST(ScreenedYaml, EveryExampleLoadsAsYamlCppLoadsIt) {
  int examples = 0;
  for (const auto& entry : fs::directory_iterator(KLEG_EXAMPLES_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string text = readText(entry.path());
    const YAML::Node node = loadScreenedYaml(text, entry.path().string(), "", true);
    EXPECT_EQ(YAML::Dump(node), YAML::Dump(YAML::Load(text))) << entry.path();
    EXPECT_EQ(node.Mark().line, YAML::Load(text).Mark().line) << entry.path();
    ++examples;
  }
  EXPECT_GT(examples, 20);
}

TEST(ScreenedYaml, TheFirstProblemInReadingOrderIsReported) {
  // Bytes that are not UTF-8 on line 2, a syntax error on line 4: yaml-cpp
  // alone would report line 4.
  try {
    (void)loadScreenedYaml("a: 1\nb: \"R\xe9\"\nc: 2\nd: [1, 2\n", "s.yaml", "", true);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 2) << e.what();
    EXPECT_EQ(e.key(), "b") << e.what();
  }
}

TEST(ScreenedYaml, AnAliasBelowTheDepthLimitLoadsWhereItsAnchorNestsDeeper) {
  // The screen sees an alias as one node: 20 + 20 levels through the alias
  // are not nesting.
  const std::string deep = std::string(20, '[') + "1" + std::string(20, ']');
  const std::string text = "a: &deep " + deep + "\nb: " + std::string(19, '[') + "*deep" + std::string(19, ']') + "\n";
  const YAML::Node node = loadScreenedYaml(text, "s.yaml", "", true);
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
  const YAML::Node node = loadScreenedYaml(text, "s.yaml", "", true);
  EXPECT_EQ(node["l9"].size(), 10u);
  EXPECT_EQ(node["l9"][0][0][0][0][0][0][0][0][0][0].Scalar(), "x");
}

TEST(ScreenedYaml, AnEmptyTextIsNull) {
  EXPECT_TRUE(loadScreenedYaml("", "s.yaml", "", true).IsNull());
  EXPECT_TRUE(loadScreenedYaml("# only a comment\n", "s.yaml", "", true).IsNull());
}

}  // namespace
}  // namespace kleg::test
