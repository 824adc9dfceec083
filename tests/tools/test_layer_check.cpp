/// tools/ci/layers.sh keeps core's folders in one order: on a small tree of
/// its own (--root) it passes while every include points down core_folders
/// and fails, naming the file and line, on an include up the order, on a
/// folder it does not list and on a listed folder that is missing; the real
/// tree passes.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/layer_check.h"
#include "support/run_kleg.h"

namespace {

namespace fs = std::filesystem;

using kleg::test::coreFolders;
using kleg::test::runLayers;
using Check = kleg::test::LayerCheck;

void write(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
}

/// A tree of core's folders, one header each; each includes the header of
/// the folder just below its own, so every include points down the order.
class LayerTree : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = kleg::test::freshFolder("kleg_layers");
    const std::vector<std::string> folders = coreFolders();
    for (std::size_t i = 0; i < folders.size(); ++i) {
      std::string text = "#pragma once\n";
      if (i > 0) text += "#include \"kleg/core/" + folders[i - 1] + "/part.h\"\n";
      write(root_ / "core" / folders[i] / "part.h", text);
    }
  }
  void TearDown() override { fs::remove_all(root_); }

  Check check() const { return runLayers("--root '" + root_.string() + "'"); }

  fs::path root_;
};

TEST(LayerCheck, ListsModelBelowTheBlocksAndTheProblemAboveBoth) {
  const std::vector<std::string> folders = coreFolders();
  const auto at = [&](const std::string& name) { return std::find(folders.begin(), folders.end(), name) - folders.begin(); };
  ASSERT_GE(folders.size(), 10u);
  EXPECT_LT(at("model"), at("blocks"));
  EXPECT_LT(at("model"), at("terrain_pass"));
  EXPECT_LT(at("blocks"), at("problem"));
  EXPECT_LT(at("terrain_pass"), at("problem"));
}

TEST_F(LayerTree, PassesWhenEveryIncludePointsDown) {
  const Check result = check();
  EXPECT_EQ(result.status, 0) << result.output;
  EXPECT_NE(result.output.find("layers: every include runs one way"), std::string::npos) << result.output;
}

TEST_F(LayerTree, FailsOnAnIncludeUpTheOrderNamingFileLineAndFolder) {
  write(root_ / "core" / "model" / "seed.h",
        "#pragma once\n#include \"kleg/core/model/part.h\"\n#include \"kleg/core/blocks/part.h\"\n");
  const Check result = check();
  EXPECT_EQ(result.status, 1) << result.output;
  EXPECT_NE(result.output.find("layers: core/model/seed.h:3 includes kleg/core/blocks/part.h, above core/model"),
            std::string::npos)
      << result.output;
  EXPECT_EQ(result.output.find("seed.h:2"), std::string::npos) << "an include of its own folder is allowed\n"
                                                               << result.output;
}

TEST_F(LayerTree, FailsOnASourceFileIncludingUpTheOrder) {
  write(root_ / "core" / "input" / "reader.cpp", "#include \"kleg/core/output/part.h\"\n");
  const Check result = check();
  EXPECT_EQ(result.status, 1) << result.output;
  EXPECT_NE(result.output.find("layers: core/input/reader.cpp:1 includes kleg/core/output/part.h, above core/input"),
            std::string::npos)
      << result.output;
}

TEST_F(LayerTree, FailsOnAFolderTheOrderDoesNotList) {
  write(root_ / "core" / "extra" / "thing.h", "#pragma once\n");
  write(root_ / "core" / "problem" / "user.h", "#pragma once\n#include \"kleg/core/extra/thing.h\"\n");
  const Check result = check();
  EXPECT_EQ(result.status, 1) << result.output;
  EXPECT_NE(result.output.find("layers: core/extra is a folder of core not in core_folders"), std::string::npos)
      << result.output;
  EXPECT_NE(result.output.find("layers: core/problem/user.h:2 includes kleg/core/extra/thing.h, in core/extra, a "
                               "folder not in core_folders"),
            std::string::npos)
      << result.output;
}

TEST_F(LayerTree, FailsOnAListedFolderThatIsMissing) {
  fs::remove_all(root_ / "core" / "output");
  const Check result = check();
  EXPECT_EQ(result.status, 1) << result.output;
  EXPECT_NE(result.output.find("layers: core/output is in core_folders but not in the tree"), std::string::npos)
      << result.output;
}

TEST(LayerCheck, TheRealTreePassesAndPrintsTheGraphOfCoresFolders) {
  const Check result = runLayers("--core");
  EXPECT_EQ(result.status, 0) << result.output;
  EXPECT_NE(result.output.find("between core's folders:"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("core/blocks -> core/model"), std::string::npos) << result.output;
}

TEST(LayerCheck, RefusesAnUnknownOption) {
  const Check result = runLayers("--cores");
  EXPECT_EQ(result.status, 2) << result.output;
  EXPECT_NE(result.output.find("layers: unknown option --cores"), std::string::npos) << result.output;
}

}  // namespace
