/// Input files are read with their size checked first and a reason in words
/// when they cannot be: a folder, a symbolic-link loop, a device, a file over
/// its limit; a heightmap's samples are counted as they are read and its
/// heights kept within the bound.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "kleg/core/input/config_node.h"
#include "kleg/core/terrain/height_grid_file.h"
#include "kleg/core/terrain/terrain_registry.h"
#include "support/run_kleg.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;

class InputFiles : public testing::Test {
 protected:
  void SetUp() override { folder_ = freshFolder("kleg_input_files"); }
  void TearDown() override { fs::remove_all(folder_); }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path path = folder_ / name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  /// A file of `bytes` zero bytes that takes no room on disk.
  fs::path sparse(const std::string& name, std::uintmax_t bytes) {
    const fs::path path = write(name, "");
    fs::resize_file(path, bytes);
    return path;
  }
  fs::path symlinkLoop() {
    fs::create_symlink(folder_ / "loop_b", folder_ / "loop_a");
    fs::create_symlink(folder_ / "loop_a", folder_ / "loop_b");
    return folder_ / "loop_a";
  }

  fs::path folder_;
};

std::string loadError(const fs::path& path) {
  try {
    ConfigNode::loadFile(path.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST_F(InputFiles, AScenarioThatIsAFolderSaysSo) {
  const std::string e = loadError(folder_);
  EXPECT_TRUE(has(e, "is a directory")) << e;
}

TEST_F(InputFiles, ASymbolicLinkLoopSaysWhy) {
  const std::string e = loadError(symlinkLoop());
  EXPECT_TRUE(has(e, "too many levels of symbolic links")) << e;
}

TEST_F(InputFiles, AMissingScenarioSaysItDoesNotExist) {
  const std::string e = loadError(folder_ / "none.yaml");
  EXPECT_TRUE(has(e, "does not exist")) << e;
}

TEST_F(InputFiles, ADeviceIsRefusedWithoutReadingIt) {
  const auto start = std::chrono::steady_clock::now();
  const std::string e = loadError("/dev/zero");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
  EXPECT_TRUE(has(e, "not a regular file")) << e;
}

TEST_F(InputFiles, AScenarioOverOneMebibyteIsRefusedBeforeItIsRead) {
  const std::string over = loadError(sparse("big.yaml", (1 << 20) + 1));
  EXPECT_TRUE(has(over, "more than the 1048576 bytes")) << over;
  // At the limit it is read (and found to be no YAML mapping).
  const std::string at = loadError(sparse("edge.yaml", 1 << 20));
  EXPECT_FALSE(has(at, "bytes")) << at;
}

/// The message of loading a heightmap terrain that names `file`.
std::string heightmapError(const fs::path& folder, const std::string& file, const std::string& extra = "") {
  try {
    const ConfigNode terrain = ConfigNode::loadString(
        "terrain: {type: heightmap, file: '" + file + "', resolution: 0.1" + extra + "}\n",
        (folder / "scenario.yaml").string())["terrain"];
    makeTerrain(terrain);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST_F(InputFiles, AHeightmapThatIsALoopOrAFolderSaysWhy) {
  symlinkLoop();
  EXPECT_TRUE(has(heightmapError(folder_, "loop_a"), "too many levels of symbolic links"))
      << heightmapError(folder_, "loop_a");
  fs::create_directory(folder_ / "sub");
  EXPECT_TRUE(has(heightmapError(folder_, "sub"), "is a directory")) << heightmapError(folder_, "sub");
}

TEST_F(InputFiles, AHeightmapOverSixtyFourMebibytesIsRefusedBeforeItIsRead) {
  sparse("big.csv", (64ULL << 20) + 1);
  const auto start = std::chrono::steady_clock::now();
  const std::string e = heightmapError(folder_, "big.csv");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
  EXPECT_TRUE(has(e, "more than the 67108864 bytes")) << e;
}

TEST_F(InputFiles, ACsvHeightmapOverTheSampleLimitIsRefusedAtTheRowThatPassesIt) {
  // 2049 rows of 2048 zeros: one row more than 2048 × 2048 samples.
  std::string row;
  for (int c = 0; c < 2048; ++c) row += c ? ",0" : "0";
  row += "\n";
  std::string text;
  for (int r = 0; r < 2049; ++r) text += row;
  write("many.csv", text);
  const std::string e = heightmapError(folder_, "many.csv");
  EXPECT_TRUE(has(e, "many.csv:2049:")) << e;
  EXPECT_TRUE(has(e, "4194304 samples")) << e;
}

TEST_F(InputFiles, APgmHeaderOverTheSampleLimitIsRefused) {
  write("wide.pgm", "P5 4096 1025 255\n");
  const std::string e = heightmapError(folder_, "wide.pgm", ", scale: 0.01");
  EXPECT_TRUE(has(e, "4194304 samples")) << e;
}

TEST_F(InputFiles, AHeightBeyondTenKilometresIsRefusedAtItsLine) {
  write("huge.csv", "0, 0\n# a comment\n0, 1e300\n");
  const std::string e = heightmapError(folder_, "huge.csv");
  EXPECT_TRUE(has(e, "huge.csv:3:")) << e;
  EXPECT_TRUE(has(e, "10000 m")) << e;
  write("scaled.csv", "0, 0\n0, 2\n");
  EXPECT_TRUE(has(heightmapError(folder_, "scaled.csv", ", scale: 6000"), "scaled.csv:2:"))
      << heightmapError(folder_, "scaled.csv", ", scale: 6000");
  EXPECT_EQ(heightmapError(folder_, "scaled.csv", ", scale: 5000"), "(accepted)");
}

TEST_F(InputFiles, APgmScaleThatLiftsTheGroundBeyondTheBoundIsBlamedOnScale) {
  write("grey.pgm", "P2 2 2 255\n0 255\n255 0\n");
  const std::string e = heightmapError(folder_, "grey.pgm", ", scale: 100");
  EXPECT_TRUE(has(e, "terrain.scale")) << e;
  EXPECT_EQ(heightmapError(folder_, "grey.pgm", ", scale: 10"), "(accepted)");
}

}  // namespace
}  // namespace kleg::test
