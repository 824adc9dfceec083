#pragma once
/// The fixture of the command-line tests: a fresh folder per test holding
/// small.yaml, the small trot of test_scenarios.h; removed afterwards.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "support/json_file.h"
#include "support/run_kleg.h"
#include "support/test_scenarios.h"

namespace kleg::test {

class SmallTrotFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    folder_ = freshFolder(std::string("kleg_") + test->test_suite_name() + "_" + test->name());
    scenario_ = (folder_ / "small.yaml").string();
    std::ofstream(scenario_) << "name: small_trot\n" << smallTrot(0.05);
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }

  std::filesystem::path folder_;
  std::string scenario_;
};

}  // namespace kleg::test
