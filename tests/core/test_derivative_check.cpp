/// The public derivative check (core/nlp/derivative_check.h): it passes the
/// blocks kleg assembles, finds a wrong entry, an entry left out of the
/// pattern and a wrong Hessian, and names where; and every block type an
/// example assembles is one the block factory tests.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <typeinfo>

#include "kleg/core/nlp/derivative_check.h"
#include "kleg/phases/gait_builder.h"
#include "support/block_factory.h"
#include "support/boxed_variables.h"
#include "support/plugin_path.h"
#include "support/test_scenarios.h"
#include "support/example_scenarios.h"

namespace kleg::test {
namespace {

namespace fs = std::filesystem;

/// g = (x₀ x₁, x₁²) with one derivative wrong in the way of `fault`.
class MiswrittenBlock : public ConstraintBlock {
 public:
  enum class Fault { kNone, kWrongEntry, kMissingEntry, kWrongHessian };
  explicit MiswrittenBlock(Fault fault) : ConstraintBlock("miswritten", 2), fault_(fault) {}

  void values(const double* x, double* g) const override {
    g[0] = x[0] * x[1];
    g[1] = x[1] * x[1];
  }
  void jacobian(const double* x, SparseWriter& jacobian) const override {
    jacobian.add(0, 0, x[1]);
    if (fault_ != Fault::kMissingEntry) jacobian.add(0, 1, x[0]);
    jacobian.add(1, 1, fault_ == Fault::kWrongEntry ? 3.0 * x[1] : 2.0 * x[1]);
  }
  void hessian(const double*, const double* multipliers, SparseWriter& hessian) const override {
    hessian.add(1, 0, multipliers[0]);
    hessian.add(1, 1, (fault_ == Fault::kWrongHessian ? 2.5 : 2.0) * multipliers[1]);
  }

 private:
  Fault fault_;
};

Problem miswrittenProblem(MiswrittenBlock::Fault fault) {
  VariableBlock x = boxedVariables("x", 3);
  x.initial << 0.7, -1.3, 0.2;
  std::vector<std::unique_ptr<ConstraintBlock>> rows;
  rows.push_back(std::make_unique<MiswrittenBlock>(fault));
  QuadraticCost cost{"pull", CostTerm::kOther, 2.0, {}, {}};
  const double target[3] = {1.0, 0.5, -0.5};
  cost.addTracking(0, target, 3);
  return Problem({x}, std::move(rows), {cost});
}

TEST(DerivativeCheck, PassesCorrectDerivativesAndReportsEveryBlockThenTheObjective) {
  const DerivativeCheckReport report = checkDerivatives(miswrittenProblem(MiswrittenBlock::Fault::kNone));
  EXPECT_TRUE(report.passed());
  EXPECT_EQ(report.points, 4);
  ASSERT_EQ(report.blocks.size(), 2u);
  EXPECT_EQ(report.blocks[0].block, "miswritten");
  EXPECT_EQ(report.blocks[1].block, kObjectiveName);
  EXPECT_LT(report.blocks[0].jacobian.relative, 1e-8);
  EXPECT_LT(report.blocks[0].hessian.relative, 1e-8);
}

TEST(DerivativeCheck, NamesTheRowAndVariableOfAWrongJacobianEntry) {
  const DerivativeCheckReport report = checkDerivatives(miswrittenProblem(MiswrittenBlock::Fault::kWrongEntry));
  EXPECT_FALSE(report.passed());
  const DerivativeError& e = report.blocks[0].jacobian;
  EXPECT_GT(e.relative, 0.1);
  EXPECT_EQ(e.row, 1);
  EXPECT_EQ(e.variable, 1);
  EXPECT_NEAR(e.analytic, 1.5 * e.numeric, 1e-6 * (1.0 + std::abs(e.numeric)));
  EXPECT_EQ(report.worst(), &report.blocks[0]);
}

TEST(DerivativeCheck, FindsAnEntryThePatternLeavesOut) {
  const DerivativeCheckReport report = checkDerivatives(miswrittenProblem(MiswrittenBlock::Fault::kMissingEntry));
  EXPECT_FALSE(report.passed());
  const DerivativeError& e = report.blocks[0].jacobian;
  EXPECT_EQ(e.row, 0);
  EXPECT_EQ(e.variable, 1);
  EXPECT_EQ(e.analytic, 0.0);
  EXPECT_NE(e.numeric, 0.0);
}

TEST(DerivativeCheck, NamesBothVariablesOfAWrongHessianEntry) {
  const DerivativeCheckReport report = checkDerivatives(miswrittenProblem(MiswrittenBlock::Fault::kWrongHessian));
  EXPECT_FALSE(report.passed());
  EXPECT_LT(report.blocks[0].jacobian.relative, 1e-8);
  const DerivativeError& e = report.blocks[0].hessian;
  EXPECT_GT(e.relative, 1e-3);
  EXPECT_EQ(e.row, 1);
  EXPECT_EQ(e.variable, 1);
}

TEST(DerivativeCheck, RefusesUnusableOptions) {
  const Problem problem = miswrittenProblem(MiswrittenBlock::Fault::kNone);
  DerivativeCheckOptions options;
  options.step = 0.0;
  EXPECT_THROW(checkDerivatives(problem, options), std::invalid_argument);
  options = {};
  options.random_points = -1;
  EXPECT_THROW(checkDerivatives(problem, options), std::invalid_argument);
}

TEST(DerivativeCheck, PassesTheAssembledSmallTrot) {
  const PlanningProblem pp = problemFrom(smallTrot());
  const DerivativeCheckReport report = checkDerivatives(pp.problem);
  EXPECT_TRUE(report.passed()) << report.worst()->block;
  EXPECT_EQ(report.blocks.size(), pp.problem.constraintBlocks().size() + 1);
}

/// The dynamic type of a block, as typeid names it.
std::string typeName(const ConstraintBlock& block) { return typeid(block).name(); }

TEST(BlockFactory, HoldsEveryBlockTypeTheExamplesAssemble) {
  std::set<std::string> tested;
  for (const BlockVariant& variant : blockVariants())
    if (const BlockUnderTest b = variant.make(); b.constraint() != nullptr) tested.insert(typeName(*b.constraint()));

  loadPhasePlugin(pluginPath("kleg_jump_phase"), SourceLocation{"--plugin", 0});
  const std::vector<fs::path> examples = loadableExamples();
  for (const fs::path& example : examples) {
    const auto scenario = std::make_shared<Scenario>(loadScenarioFile(example.string(), {kUnhurriedPlanner}));
    std::vector<Model> models{Model::point_mass, Model::centroidal};
    if (scenario->model == Model::rigid_body) models.push_back(Model::rigid_body);  // needs the inertia
    for (const PlanningProblem& pp : assembleModels(scenario, models))
      for (const auto& block : pp.problem.constraintBlocks())
        EXPECT_TRUE(tested.count(typeName(*block)))
            << example.filename() << ": block '" << block->name() << "' (" << typeName(*block)
            << ") has no variant in tests/support/block_factory.cpp";
  }
  EXPECT_GE(examples.size(), 16u);
}

}  // namespace
}  // namespace kleg::test
