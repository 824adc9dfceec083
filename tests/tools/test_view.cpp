/// `kleg view` and the plan.html of `kleg plan`: the page holds the plans it
/// was given, in the viewer's template, and bad solutions are refused with
/// the file and key. What the page shows is checked in a browser
/// (tests/viewer).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/small_trot_folder.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The plans a page holds: the text of its <script id="kleg-plans"> element.
json plansOf(const fs::path& page) {
  const std::string html = readText(page);
  const std::string open = "<script id=\"kleg-plans\" type=\"application/json\">";
  const std::size_t start = html.find(open);
  if (start == std::string::npos) return json();
  const std::size_t end = html.find("</script>", start);
  return json::parse(html.substr(start + open.size(), end - start - open.size()));
}

class View : public SmallTrotFolder {
 protected:

  fs::path plan(const std::string& name, std::vector<std::string> extra = {}) {
    const fs::path out = folder_ / name;
    std::vector<std::string> arguments{"plan", scenario_, "--quiet", "--out", out.string()};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    const RunResult run = launchKleg(arguments);
    EXPECT_EQ(run.exit_status, 0) << run.output();
    return out;
  }
};

TEST_F(View, ThePageHoldsEachSolutionInOrder) {
  const fs::path a = plan("a", {"--no-plots"});
  const fs::path b = plan("b", {"--no-plots", "--set", "gait.dt=0.025"});
  const fs::path page = folder_ / "both.html";
  const RunResult run = launchKleg({"view", (a / "solution.json").string(), (b / "solution.json").string(), "--out",
                                    page.string()});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  EXPECT_NE(run.out.find("wrote " + page.string() + " (2 plans"), std::string::npos) << run.out;
  const std::string html = readText(page);
  EXPECT_EQ(html.find("@KLEG_PLANS@"), std::string::npos);
  EXPECT_EQ(html.find("@KLEG_VIEWER_SCRIPT@"), std::string::npos);
  EXPECT_NE(html.find("<canvas id=\"scene\">"), std::string::npos);
  // Self-contained: nothing is fetched when it opens.
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("<link "), std::string::npos);
  const json plans = plansOf(page);
  ASSERT_EQ(plans.size(), 2u);
  EXPECT_EQ(plans[0]["path"], (a / "solution.json").string());
  const json original = json::parse(readText(b / "solution.json"));
  const json& shown = plans[1]["solution"];
  EXPECT_EQ(shown["time"].size(), original["time"].size());
  EXPECT_EQ(shown["legs"], original["legs"]);
  EXPECT_EQ(shown["contact"], original["contact"]);
  // Rounded to 6 significant digits, no further.
  const double z = original["com"][3][2], shown_z = shown["com"][3][2];
  EXPECT_NEAR(shown_z, z, 1e-6 * std::abs(z) + 1e-300);
  EXPECT_FALSE(shown.contains("lin_mom"));  // what the page does not draw stays out
}

TEST_F(View, ThePageGoesBesideTheFirstSolutionByDefault) {
  const fs::path a = plan("a", {"--no-plots"});
  ASSERT_FALSE(fs::exists(a / "plan.html"));
  const RunResult run = launchKleg({"view", (a / "solution.json").string()});
  ASSERT_EQ(run.exit_status, 0) << run.output();
  EXPECT_EQ(plansOf(a / "plan.html").size(), 1u);
}

TEST_F(View, PlanWritesPlanHtmlUnlessTheFiguresAreLeftOut) {
  const fs::path only = plan("only", {"--plots", "view"});
  EXPECT_EQ(plansOf(only / "plan.html").size(), 1u);
  EXPECT_FALSE(fs::exists(only / "com.png"));
  const fs::path other = plan("other", {"--plots", "com"});
  EXPECT_FALSE(fs::exists(other / "plan.html"));
  EXPECT_TRUE(fs::exists(other / "com.png"));
  EXPECT_FALSE(fs::exists(plan("none", {"--no-plots"}) / "plan.html"));
}

TEST_F(View, BadSolutionsAreRefusedWithTheFileAndKey) {
  const fs::path truncated = folder_ / "truncated.json";
  std::ofstream(truncated) << "{\n  \"time\": [0,\n";
  RunResult run = launchKleg({"view", truncated.string(), "--out", (folder_ / "never.html").string()});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_EQ(run.err, "kleg: " + truncated.string() + ":3: not valid JSON\n");

  const fs::path short_foot = folder_ / "short.json";
  json solution = json::parse(readText(plan("a", {"--no-plots"}) / "solution.json"));
  solution["foot"].erase(solution["foot"].begin());
  std::ofstream(short_foot) << solution.dump();
  run = launchKleg({"view", short_foot.string(), "--out", (folder_ / "never.html").string()});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_NE(run.err.find(short_foot.string() + ": foot: expected an array of 20"), std::string::npos) << run.err;

  solution.erase("foot");
  std::ofstream(short_foot) << solution.dump();
  run = launchKleg({"view", short_foot.string(), "--out", (folder_ / "never.html").string()});
  EXPECT_EQ(run.exit_status, 2);
  EXPECT_NE(run.err.find(short_foot.string() + ": foot: missing"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(folder_ / "never.html"));

  EXPECT_EQ(launchKleg({"view"}).exit_status, 2);
  EXPECT_EQ(launchKleg({"view", (folder_ / "nope.json").string()}).exit_status, 2);
}

TEST_F(View, AMissingTemplateIsOneLineAndPlanStillWritesItsFiles) {
  const fs::path a = plan("a", {"--no-plots"});
  RunOptions options;
  options.environment = {"KLEG_VIEWER_TEMPLATE=/nonexistent/kleg_viewer.html"};
  const RunResult view = launchKleg({"view", (a / "solution.json").string()}, options);
  EXPECT_EQ(view.exit_status, 2);
  EXPECT_NE(view.err.find("kleg_viewer.html"), std::string::npos) << view.err;
  const fs::path out = folder_ / "b";
  const RunResult run = launchKleg({"plan", scenario_, "--quiet", "--plots", "view", "--out", out.string()}, options);
  EXPECT_EQ(run.exit_status, 0) << run.output();
  EXPECT_NE(run.err.find("kleg: plots skipped: plan.html: "), std::string::npos) << run.err;
  EXPECT_TRUE(fs::exists(out / "solution.json"));
  EXPECT_FALSE(fs::exists(out / "plan.html"));
}

}  // namespace
}  // namespace kleg::test
