/// The one solve record: options that validate themselves, a status with its
/// name, and a result with a brief and a full report.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "kleg/core/solve/solver_options.h"
#include "kleg/core/solve/solver_result.h"

namespace kleg::test {
namespace {

TEST(SolverOptions, DefaultsValidateAndEachBadFieldIsNamed) {
  EXPECT_EQ(SolverOptions{}.validate(), "");
  const auto why = [](auto change) {
    SolverOptions options;
    change(options);
    return options.validate();
  };
  EXPECT_EQ(why([](SolverOptions& o) { o.name.clear(); }).rfind("name:", 0), 0u);
  EXPECT_EQ(why([](SolverOptions& o) { o.max_iterations = 0; }).rfind("max_iterations:", 0), 0u);
  EXPECT_EQ(why([](SolverOptions& o) { o.tolerance = -1e-6; }).rfind("tolerance:", 0), 0u);
  EXPECT_EQ(why([](SolverOptions& o) { o.tolerance = std::nan(""); }).rfind("tolerance:", 0), 0u);
  EXPECT_EQ(why([](SolverOptions& o) { o.time_limit = 0.0; }).rfind("time_limit:", 0), 0u);
}

TEST(SolverStatus, NamesAndTheConvergenceRule) {
  EXPECT_STREQ(statusName(SolverStatus::kConverged), "converged");
  EXPECT_STREQ(statusName(SolverStatus::kTimeLimit), "time_limit");
  EXPECT_EQ(confirmConvergence(SolverStatus::kConverged, 1e-7, 1e-6), SolverStatus::kConverged);
  // A backend that claims success beyond the tolerance is only acceptable.
  EXPECT_EQ(confirmConvergence(SolverStatus::kConverged, 2e-6, 1e-6), SolverStatus::kAcceptable);
  EXPECT_EQ(confirmConvergence(SolverStatus::kMaxIterations, 0.0, 1e-6), SolverStatus::kMaxIterations);
}

TEST(SolverResult, BriefIsOneLineAndTheFullReportHasEveryField) {
  SolverResult result;
  result.solver = "ipopt";
  result.status = SolverStatus::kMaxIterations;
  result.message = "Ipopt: maximum number of iterations exceeded";
  result.iterations = 7;
  result.seconds = 0.5;
  result.evaluation_seconds = 0.05;
  result.objective = 12.5;
  result.max_violation = 3e-4;
  result.x = Eigen::VectorXd::Ones(4);
  const std::string brief = result.brief();
  EXPECT_EQ(brief.find('\n'), std::string::npos);
  EXPECT_NE(brief.find("max_iterations after 7 iterations"), std::string::npos) << brief;

  const std::string full = result.fullReport();
  for (const char* field : {"ipopt", "max_iterations", "maximum number of iterations exceeded", "7", "0.500000",
                            "10.0 %", "12.5", "3.000e-04", "variables         4"})
    EXPECT_NE(full.find(field), std::string::npos) << field << " missing from\n" << full;
  EXPECT_EQ(full.find("no usable solution"), std::string::npos);
  result.x(1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(result.usable());
  EXPECT_NE(result.fullReport().find("no usable solution"), std::string::npos);
}

}  // namespace
}  // namespace kleg::test
