/// The help of every command, the version, and `kleg help`: shown as
/// `kleg`, not the path it was run by, and free of CLI11's "{false}".

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/run_kleg.h"

namespace kleg::test {
namespace {

const std::vector<std::string> kCommands = {"plan", "compare", "mpc", "check", "inspect", "list", "plot", "view", "sweep", "help"};

/// Help text that reads clean: named kleg, no braces around defaults.
void expectCleanHelp(const RunResult& run, const std::string& usage) {
  EXPECT_EQ(run.exit_status, 0) << run.output();
  EXPECT_EQ(run.err, "");
  EXPECT_NE(run.out.find("Usage: " + usage + " "), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find(KLEG_BINARY), std::string::npos) << "the full path shown:\n" << run.out;
  EXPECT_EQ(run.out.find("/kleg"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find('{'), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find('}'), std::string::npos) << run.out;
}

TEST(Help, EveryCommandsHelpIsNamedKlegAndClean) {
  for (const std::string& command : kCommands) {
    SCOPED_TRACE(command);
    const RunResult run = launchKleg({command, "--help"});
    expectCleanHelp(run, "kleg " + command);
    if (command == "help") continue;
    // `kleg help COMMAND` shows the same.
    const RunResult help = launchKleg({"help", command});
    expectCleanHelp(help, "kleg " + command);
    EXPECT_EQ(help.out, run.out);
  }
  const RunResult plan = launchKleg({"help", "plan"});
  for (const char* option : {"--solver", "--out", "--no-plots", "--quiet", "--set", "--plugin"})
    EXPECT_NE(plan.out.find(option), std::string::npos) << option;
  EXPECT_NE(plan.out.find("default: kleg_out"), std::string::npos) << plan.out;
}

TEST(Help, KlegHelpListsTheCommands) {
  for (const std::vector<std::string>& arguments : {std::vector<std::string>{"--help"}, {"help"}}) {
    SCOPED_TRACE(arguments[0]);
    const RunResult run = launchKleg(arguments);
    expectCleanHelp(run, "kleg");
    for (const std::string& command : kCommands)
      EXPECT_NE(run.out.find("\n  " + command + " "), std::string::npos) << command << "\n" << run.out;
    EXPECT_NE(run.out.find("--version"), std::string::npos);
  }
  EXPECT_EQ(launchKleg({"help"}).out, launchKleg({"--help"}).out);
}

TEST(Help, VersionIsTheProjects) {
  const RunResult run = launchKleg({"--version"});
  EXPECT_EQ(run.exit_status, 0) << run.output();
  EXPECT_EQ(run.out, std::string("kleg ") + KLEG_VERSION + "\n");
  EXPECT_EQ(run.err, "");
}

TEST(Help, AnUnknownCommandListsTheCommandsAndSuggestsANearOne) {
  const RunResult near = launchKleg({"plann"});
  EXPECT_EQ(near.exit_status, 2);
  EXPECT_NE(near.err.find("unknown command 'plann' (did you mean plan?)"), std::string::npos) << near.err;
  for (const std::string& command : kCommands) EXPECT_NE(near.err.find(command), std::string::npos) << command;
  const RunResult far = launchKleg({"zzzzzz"});
  EXPECT_EQ(far.exit_status, 2);
  EXPECT_EQ(far.err.find("did you mean"), std::string::npos) << far.err;
  EXPECT_NE(far.err.find("the commands are plan, compare"), std::string::npos) << far.err;
  const RunResult help = launchKleg({"help", "comapre"});
  EXPECT_EQ(help.exit_status, 2);
  EXPECT_NE(help.err.find("did you mean compare?"), std::string::npos) << help.err;
  EXPECT_EQ(help.out, "");
}

}  // namespace
}  // namespace kleg::test
