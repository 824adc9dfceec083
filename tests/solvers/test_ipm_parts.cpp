/// The parts of kleg-ipm on their own: the Filter on hand-made (θ, φ) pairs
/// (acceptance, margins, θ_max, the switching condition, Armijo, α_min), the
/// Bounds view (it visits exactly the finite sides of the bounded variables
/// and of the inequality rows, in its order), IpmOptions (every field by
/// name, validate()'s ranges and pairs), the adapter's check of the
/// scenario's `solver.ipm` settings, and the table of docs/solvers.md,
/// whose defaults must be IpmOptions' own.

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "kleg/solvers/ipm/bounds.h"
#include "kleg/solvers/ipm/filter.h"
#include "kleg/solvers/ipm/front_kernels.h"
#include "kleg/solvers/ipm/ipm_options.h"
#include "kleg/solvers/ipm/ipm_solver.h"
#include "kleg/solvers/ipm/iterate.h"
#include "kleg/solvers/solver_registry.h"

namespace kleg::test {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------
// Filter
// ---------------------------------------------------------------------------

TEST(IpmFilter, AnEmptyFilterTakesAnythingUpToThetaMax) {
  const IpmOptions options;
  Filter filter(options);
  filter.setLimits(2.0);
  EXPECT_DOUBLE_EQ(filter.thetaMax(), 1e4 * 2.0);
  EXPECT_DOUBLE_EQ(filter.thetaMin(), 1e-4 * 2.0);
  EXPECT_TRUE(filter.accepts(0.0, 1e30));
  EXPECT_TRUE(filter.accepts(2e4, -1e30));
  EXPECT_FALSE(filter.accepts(2e4 * (1.0 + 1e-12), -1e30)) << "above θ_max";
  filter.setLimits(0.5);  // below 1: the limits are those of θ₀ = 1
  EXPECT_DOUBLE_EQ(filter.thetaMax(), 1e4);
  EXPECT_DOUBLE_EQ(filter.thetaMin(), 1e-4);
}

TEST(IpmFilter, AnEntryRejectsWhatItDominatesWithItsMargins) {
  const IpmOptions options;
  Filter filter(options);
  filter.setLimits(1.0);
  filter.add(1.0, 5.0);  // stored as (1 − γ_θ, 5 − γ_φ)
  EXPECT_EQ(filter.size(), 1u);
  const double theta = 1.0 - options.gamma_theta, phi = 5.0 - options.gamma_phi;
  EXPECT_FALSE(filter.accepts(1.0, 5.0)) << "the pair itself";
  EXPECT_FALSE(filter.accepts(theta, phi)) << "the margins themselves";
  EXPECT_FALSE(filter.accepts(2.0, 6.0));
  EXPECT_TRUE(filter.accepts(theta * (1.0 - 1e-12), 100.0)) << "θ below the margin";
  EXPECT_TRUE(filter.accepts(100.0, phi - 1e-9)) << "φ below the margin";
  filter.add(0.5, 10.0);
  EXPECT_FALSE(filter.accepts(0.6, 10.0)) << "the second entry dominates";
  EXPECT_TRUE(filter.accepts(0.4, 10.0));
  filter.clear();
  EXPECT_EQ(filter.size(), 0u);
  EXPECT_TRUE(filter.accepts(2.0, 6.0));
}

TEST(IpmFilter, TheMarginsAreTheOptions) {
  IpmOptions options;
  options.gamma_theta = 0.5;
  options.gamma_phi = 0.25;
  Filter filter(options);
  filter.setLimits(1.0);
  filter.add(1.0, 1.0);  // (0.5, 0.75)
  EXPECT_FALSE(filter.accepts(0.6, 0.8));
  EXPECT_TRUE(filter.accepts(0.49, 0.8));
  EXPECT_TRUE(filter.accepts(0.6, 0.74));
}

TEST(IpmFilter, SwitchingConditionArmijoAndSufficientDecrease) {
  const IpmOptions options;
  Filter filter(options);
  filter.setLimits(1.0);  // θ_min = 1e-4
  // α (−slope)^s_φ > δ θ₀^s_θ with θ₀ ≤ θ_min and a descent direction.
  EXPECT_TRUE(filter.switching(1.0, 1e-5, -1.0));
  EXPECT_FALSE(filter.switching(1.0, 1e-5, 1.0)) << "not a descent direction";
  EXPECT_FALSE(filter.switching(1.0, 1e-5, 0.0));
  EXPECT_FALSE(filter.switching(1.0, 2e-4, -1.0)) << "θ₀ above θ_min";
  EXPECT_FALSE(filter.switching(1e-9, 1e-5, -1e-3)) << "too short a step";
  // Armijo: φ ≤ φ₀ + η_φ α slope.
  EXPECT_TRUE(filter.armijo(1.0 - options.eta_phi, 1.0, 1.0, -1.0));
  EXPECT_FALSE(filter.armijo(1.0 - 0.5 * options.eta_phi, 1.0, 1.0, -1.0));
  EXPECT_TRUE(filter.armijo(1.0 - 0.5 * options.eta_phi, 1.0, 0.5, -1.0)) << "half the step, half the decrease";
  // θ ≤ (1 − γ_θ) θ₀ or φ ≤ φ₀ − γ_φ θ₀.
  EXPECT_TRUE(filter.sufficientDecrease(1.0 - options.gamma_theta, 2.0, 1.0, 1.0));
  EXPECT_TRUE(filter.sufficientDecrease(1.0, 1.0 - options.gamma_phi, 1.0, 1.0));
  EXPECT_FALSE(filter.sufficientDecrease(1.0, 1.0, 1.0, 1.0));
}

TEST(IpmFilter, TheLeastStepFollowsTheSlope) {
  const IpmOptions o;
  const Filter filter(o);
  EXPECT_DOUBLE_EQ(filter.minimumStep(1.0, 0.0), o.alpha_min_frac * o.gamma_theta);
  EXPECT_DOUBLE_EQ(filter.minimumStep(1.0, 1.0), o.alpha_min_frac * o.gamma_theta);
  // A steep descent from near feasibility: the switching condition's term is least.
  const double theta0 = 1e-6, slope = -10.0;
  const double expected =
      o.alpha_min_frac * std::min({o.gamma_theta, o.gamma_phi * theta0 / -slope,
                                   o.delta * std::pow(theta0, o.s_theta) / std::pow(-slope, o.s_phi)});
  EXPECT_DOUBLE_EQ(filter.minimumStep(theta0, slope), expected);
  EXPECT_LT(expected, o.alpha_min_frac * o.gamma_theta);
}

// ---------------------------------------------------------------------------
// Bounds
// ---------------------------------------------------------------------------

/// Variables: bounded on both sides, above only, fixed, free, below only.
/// Rows: an equality, above only, below only, both sides, free.
struct Fixture {
  Eigen::VectorXd xl{{0.0, -kInf, 1.0, -kInf, -2.0}}, xu{{1.0, 2.0, 1.0, kInf, kInf}};
  Eigen::VectorXd gl{{0.0, -kInf, 1.0, -1.0, -kInf}}, gu{{0.0, 3.0, kInf, 1.0, kInf}};
  std::vector<char> fixed = fixedVariables(xl, xu);
  std::vector<RowKind> kind = rowKinds(gl, gu);
  Bounds bounds{xl, xu, gl, gu, boundedVariables(xl, xu, fixed), inequalityRows(kind)};
};

TEST(IpmBounds, TheProblemFormSortsVariablesAndRows) {
  const Fixture f;
  EXPECT_EQ(f.fixed, (std::vector<char>{0, 0, 1, 0, 0}));
  EXPECT_EQ(f.kind, (std::vector<RowKind>{RowKind::kEquality, RowKind::kInequality, RowKind::kInequality,
                                          RowKind::kInequality, RowKind::kFree}));
  EXPECT_EQ(f.bounds.bounded(), (std::vector<int>{0, 1, 4}));
  EXPECT_EQ(f.bounds.inequalities(), (std::vector<int>{1, 2, 3}));
}

TEST(IpmBounds, VisitsEachFiniteSideOnceInOrder) {
  const Fixture f;
  const Eigen::VectorXd x{{0.25, 1.5, 1.0, 7.0, 0.0}};
  const Eigen::VectorXd s{{0.0, 2.0, 4.0, 0.5, 0.0}};
  std::vector<std::tuple<BoundFamily, int, double, double>> seen;
  f.bounds.forEach(x, s, [&](const Bound& b) { seen.emplace_back(b.family, b.index, b.sign, b.gap); });
  const std::vector<std::tuple<BoundFamily, int, double, double>> expected{
      {BoundFamily::kLowerX, 0, 1.0, 0.25}, {BoundFamily::kUpperX, 0, -1.0, 0.75},
      {BoundFamily::kUpperX, 1, -1.0, 0.5},  {BoundFamily::kLowerX, 4, 1.0, 2.0},
      {BoundFamily::kUpperS, 1, -1.0, 1.0},  {BoundFamily::kLowerS, 2, 1.0, 3.0},
      {BoundFamily::kLowerS, 3, 1.0, 1.5},   {BoundFamily::kUpperS, 3, -1.0, 0.5}};
  EXPECT_EQ(seen, expected);
  for (const auto& [family, index, sign, gap] : seen) {
    const Bound b{family, index, sign, gap};
    EXPECT_EQ(b.onSlack(), family == BoundFamily::kLowerS || family == BoundFamily::kUpperS);
  }
}

TEST(IpmBounds, ByFamilyVisitsTheSameBoundsFamilyAfterFamily) {
  const Fixture f;
  const Eigen::VectorXd x{{0.25, 1.5, 1.0, 7.0, 0.0}};
  const Eigen::VectorXd s{{0.0, 2.0, 4.0, 0.5, 0.0}};
  using Seen = std::tuple<BoundFamily, int, double, double>;
  std::vector<Seen> in_order, by_family;
  f.bounds.forEach(x, s, [&](const Bound& b) { in_order.emplace_back(b.family, b.index, b.sign, b.gap); });
  f.bounds.forEachByFamily(x, s, [&](const Bound& b) { by_family.emplace_back(b.family, b.index, b.sign, b.gap); });
  // Families in the order of BoundFamily, indices rising within each.
  EXPECT_TRUE(std::is_sorted(by_family.begin(), by_family.end()));
  std::sort(in_order.begin(), in_order.end());
  EXPECT_EQ(by_family, in_order);
}

TEST(IpmBounds, MultipliersAndStepPartsAreThoseOfTheirFamily) {
  const Fixture f;
  Iterate point;
  point.resize(5, 5);
  Step step;
  step.resize(5, 5);
  PerBound per;
  per.setZero(5, 5);
  point.zl[0] = 1.0, point.zu[0] = 2.0, point.zu[1] = 3.0, point.zl[4] = 4.0;
  point.vu[1] = 5.0, point.vl[2] = 6.0, point.vl[3] = 7.0, point.vu[3] = 8.0;
  step.dx[0] = 0.5, step.ds[3] = -0.25;
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(5, 0.5), s = Eigen::VectorXd::Constant(5, 0.5);
  std::vector<double> z;
  f.bounds.forEach(x, s, [&](const Bound& b) {
    z.push_back(point.z(b));
    per[b] = b.index + (b.onSlack() ? 10.0 : 0.0);
    if (b.index == 0 && !b.onSlack()) {
      EXPECT_EQ(step.dgap(b), b.sign * 0.5);
    }
    if (b.index == 3 && b.onSlack()) {
      EXPECT_EQ(step.dgap(b), b.sign * -0.25);
    }
    step.dz(b) = -point.z(b);
  });
  EXPECT_EQ(z, (std::vector<double>{1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0}));
  EXPECT_EQ(step.dzl + point.zl, Eigen::VectorXd::Zero(5));
  EXPECT_EQ(step.dvu + point.vu, Eigen::VectorXd::Zero(5));
  EXPECT_EQ(per.upper_x[1], 1.0);
  EXPECT_EQ(per.lower_s[3], 13.0);
  EXPECT_EQ(per.lower_x[1], 0.0) << "variable 1 has no lower bound";
  EXPECT_EQ(per.upper_s[2], 0.0) << "row 2 has no upper bound";
}

// ---------------------------------------------------------------------------
// IpmOptions
// ---------------------------------------------------------------------------

TEST(IpmOptionsFields, EveryFieldIsFoundByItsNameOnce) {
  std::set<std::string> names;
  IpmOptions options;
  for (const IpmOptions::Field& field : IpmOptions::fields()) {
    EXPECT_TRUE(names.insert(field.name).second) << field.name << " twice";
    EXPECT_EQ(IpmOptions::find(field.name), &field);
    EXPECT_NE(field.real == nullptr, field.integer == nullptr) << field.name;
    // Each field reads back what is set, and only it changes.
    const double before = options.get(field);
    EXPECT_EQ(options.set(field, 7.0), "");
    EXPECT_EQ(options.get(field), 7.0) << field.name;
    EXPECT_EQ(options.set(field, before), "");
  }
  EXPECT_GE(names.size(), 40u);
  EXPECT_EQ(IpmOptions::find("no_such_option"), nullptr);
}

TEST(IpmOptionsFields, IntegersRefuseFractions) {
  IpmOptions options;
  EXPECT_EQ(options.set(*IpmOptions::find("max_soc"), 2.5), "must be an integer");
  EXPECT_EQ(options.max_soc, 4);
  EXPECT_EQ(options.set(*IpmOptions::find("max_soc"), 2.0), "");
  EXPECT_EQ(options.max_soc, 2);
  EXPECT_EQ(options.set(*IpmOptions::find("max_refinement_steps"), 1e30), "must be an integer");
}

TEST(IpmOptionsValidate, DefaultsPassAndEachRangeIsChecked) {
  EXPECT_EQ(IpmOptions().validate(), "");
  const std::vector<std::tuple<const char*, double, const char*>> cases{
      {"tau_min", 1.0, "tau_min: must be in (0, 1)"},
      {"tau_min", 0.0, "tau_min: must be in (0, 1)"},
      {"mu_init", -1.0, "mu_init: must be positive and finite"},
      {"mu_init", kInf, "mu_init: must be positive and finite"},
      {"bound_frac", 0.6, "bound_frac: must be in (0, 0.5]"},
      {"s_phi", 1.0, "s_phi: must be above 1 and finite"},
      {"kappa_sigma", 0.5, "kappa_sigma: must be at least 1 and finite"},
      {"max_soc", -1.0, "max_soc: must be an integer of at least 0"},
      {"max_centrality_correctors", -1.0, "max_centrality_correctors: must be an integer of at least 0"},
      {"centrality_step_increase", 1.0, "centrality_step_increase: must be in (0, 1)"},
      {"centrality_beta_min", 0.0, "centrality_beta_min: must be in (0, 1)"},
      {"centrality_beta_max", 1.0, "centrality_beta_max: must be above 1 and finite"},
      {"centrality_acceptance", 1.0, "centrality_acceptance: must be in (0, 1)"},
      {"centrality_threshold", 0.0, "centrality_threshold: must be positive and finite"},
      {"max_restoration_iterations", 0.0, "max_restoration_iterations: must be a positive integer"},
      {"tiny_step_tol", -1e-20, "tiny_step_tol: must be at least 0 and finite"},
      {"perturb_dec_fact", 1.0, "perturb_dec_fact: must be in (0, 1)"},
      {"theta_min_fact", 1e5, "theta_min_fact: must be below theta_max_fact"},
      {"min_hessian_perturbation", 1e-2, "min_hessian_perturbation: must be at most first_hessian_perturbation"},
      {"max_hessian_perturbation", 1e-5, "max_hessian_perturbation: must be above first_hessian_perturbation"},
  };
  for (const auto& [key, value, why] : cases) {
    IpmOptions options;
    ASSERT_EQ(options.set(*IpmOptions::find(key), value), "") << key;
    EXPECT_EQ(options.validate(), why) << key << " = " << value;
  }
  IpmOptions edge;
  edge.max_soc = 0, edge.max_refinement_steps = 0, edge.tiny_step_tol = 0.0, edge.bound_frac = 0.5;
  EXPECT_EQ(edge.validate(), "") << "the ends of the ranges that are allowed";
}

// ---------------------------------------------------------------------------
// The adapter's check of solver.ipm settings
// ---------------------------------------------------------------------------

SolverOptions withSettings(std::vector<BackendSetting> settings) {
  SolverOptions options;
  options.backend_settings = std::move(settings);
  return options;
}

TEST(IpmSettings, GoodSettingsPassAndBadOnesAreNamed) {
  const IpmSolver solver;
  EXPECT_EQ(solver.checkOptions(SolverOptions()).index, -1);
  EXPECT_EQ(solver.checkOptions(withSettings({{"ipm", "max_soc", 2, "a.yaml", 3}, {"ipm", "mu_init", 0.1, "a.yaml", 4}}))
                .index,
            -1);
  RefusedSetting r = solver.checkOptions(withSettings({{"ipm", "mu_init", 0.1, "a.yaml", 3}, {"ipm", "tau_mni", 0.9, "a.yaml", 4}}));
  EXPECT_EQ(r.index, 1);
  EXPECT_EQ(r.why, "unknown key");
  EXPECT_EQ(r.known.size(), IpmOptions::fields().size()) << "the keys there are, for a suggestion";
  EXPECT_NE(std::find(r.known.begin(), r.known.end(), "tau_min"), r.known.end());
  r = solver.checkOptions(withSettings({{"ipm", "max_soc", 2, "a.yaml", 3}, {"ipm", "tau_min", 1.5, "a.yaml", 4}}));
  EXPECT_EQ(r.index, 1);
  EXPECT_EQ(r.why, "must be in (0, 1)");
  r = solver.checkOptions(withSettings({{"ipm", "max_soc", 2.5, "a.yaml", 3}}));
  EXPECT_EQ(r.index, 0);
  EXPECT_EQ(r.why, "must be an integer");
  r = solver.checkOptions(withSettings({{"ipm", "max_soc", 2, "a.yaml", 3}, {"ipm", "max_soc", 3, "a.yaml", 4}}));
  EXPECT_EQ(r.index, 1);
  EXPECT_EQ(r.why, "given twice");
  // A rule between two keys, broken by the one not named first: at that setting, the rule in full.
  r = solver.checkOptions(withSettings({{"ipm", "mu_init", 0.1, "a.yaml", 3}, {"ipm", "first_hessian_perturbation", 1e-30, "a.yaml", 4}}));
  EXPECT_EQ(r.index, 1);
  EXPECT_EQ(r.why, "min_hessian_perturbation: must be at most first_hessian_perturbation");
  r = solver.checkOptions(withSettings({{"ipopt", "max_iter", 3, "a.yaml", 3}}));
  EXPECT_EQ(r.index, 0);
  EXPECT_EQ(r.why, "the solver is kleg-ipm, which reads no solver.ipopt settings");
}

TEST(IpmSettings, OtherSolversRefuseTheIpmSection) {
  for (const std::string& name : solverNames()) {
    if (name == "kleg-ipm") continue;
    const RefusedSetting r = makeSolver(name)->checkOptions(withSettings({{"ipm", "max_soc", 2, "a.yaml", 3}}));
    EXPECT_EQ(r.index, 0) << name;
    EXPECT_EQ(r.why, "the solver is " + name + ", which reads no solver.ipm settings");
    EXPECT_EQ(makeSolver(name)->checkOptions(SolverOptions()).index, -1) << name;
  }
}

// ---------------------------------------------------------------------------
// docs/solvers.md
// ---------------------------------------------------------------------------

/// The cells of a table row "| a | b |", trimmed; empty for other lines.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  if (line.size() < 2 || line[0] != '|') return out;
  std::stringstream stream(line.substr(1));
  for (std::string cell; std::getline(stream, cell, '|');) {
    const auto first = cell.find_first_not_of(' '), last = cell.find_last_not_of(' ');
    out.push_back(first == std::string::npos ? "" : cell.substr(first, last - first + 1));
  }
  return out;
}

/// A table cell as a number: "1e-4", "100", "1/3"; NaN otherwise.
double cellNumber(const std::string& cell) {
  char* end = nullptr;
  const double value = std::strtod(cell.c_str(), &end);
  if (end == cell.c_str()) return std::nan("");
  if (*end == '\0') return value;
  if (*end != '/') return std::nan("");
  const char* denominator = end + 1;
  const double below = std::strtod(denominator, &end);
  return *end == '\0' && end != denominator ? value / below : std::nan("");
}

TEST(IpmOptionsDocs, TheTableOfSolversMdGivesEveryOptionItsDefault) {
  std::ifstream in(std::filesystem::path(KLEG_SOURCE_DIR) / "docs" / "solvers.md");
  ASSERT_TRUE(in) << "docs/solvers.md";
  std::map<std::string, std::string> documented;
  bool inside = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) inside = line == "## kleg-ipm's options";
    const std::vector<std::string> row = cells(line);
    if (!inside || row.size() < 2 || row[0].size() < 3 || row[0].front() != '`') continue;
    documented[row[0].substr(1, row[0].size() - 2)] = row[1];
  }
  const IpmOptions defaults;
  for (const IpmOptions::Field& field : IpmOptions::fields()) {
    const auto it = documented.find(field.name);
    if (it == documented.end()) {
      ADD_FAILURE() << field.name << " is not in the table of docs/solvers.md";
      continue;
    }
    const double value = defaults.get(field);
    EXPECT_NEAR(cellNumber(it->second), value, 1e-12 * std::abs(value))
        << field.name << ": docs/solvers.md says " << it->second;
    documented.erase(it);
  }
  for (const auto& [key, cell] : documented) ADD_FAILURE() << "docs/solvers.md lists " << key << ", no option";
}

// A front of p pivots handing r on, factored and solved by the kernels for
// its widths (compile-time for the trot's fronts, 15 + 15 to 27 + 33; run-time otherwise),
// against Eigen's dense Cholesky: L = chol(A), W = B L⁻ᵀ, S − W Wᵀ, and the
// triangular solves with L and W.
TEST(IpmFrontKernels, TheyAreTheDenseCholeskyItsSchurComplementAndItsSolves) {
  for (const auto& [p, r] : std::vector<std::pair<int, int>>{
           {15, 15}, {21, 21}, {21, 27}, {15, 21}, {15, 27}, {27, 21}, {27, 33}, {7, 5}, {13, 0}, {1, 9}}) {
    SCOPED_TRACE(std::to_string(p) + " pivots, " + std::to_string(r) + " handed");
    const int n = p + r;
    std::srand(17);
    const Eigen::MatrixXd x = Eigen::MatrixXd::Random(n, n);
    const Eigen::MatrixXd m = x * x.transpose() + n * Eigen::MatrixXd::Identity(n, n);
    Eigen::MatrixXd front = m.leftCols(p), schur = m.bottomRightCorner(r, r);
    front.topRows(p).triangularView<Eigen::StrictlyUpper>().setConstant(7.0);  // not read
    ASSERT_TRUE(front_kernels::kernelsFor(p, r).factor(front.data(), schur.data(), p, r));

    const Eigen::MatrixXd l = m.topLeftCorner(p, p).llt().matrixL();
    // (Eigen's triangular solve reads the first entry of its right-hand side, even of none.)
    const Eigen::MatrixXd w =
        r == 0 ? Eigen::MatrixXd(0, p)
               : Eigen::MatrixXd(l.triangularView<Eigen::Lower>().solve(m.bottomLeftCorner(r, p).transpose()).transpose());
    const Eigen::MatrixXd s = m.bottomRightCorner(r, r) - w * w.transpose();
    const double scale = m.cwiseAbs().maxCoeff();
    EXPECT_LE((Eigen::MatrixXd(front.topRows(p).triangularView<Eigen::Lower>()) - l).cwiseAbs().maxCoeff(), 1e-13 * scale);
    // The solves with it: forward, then backward from a given handed part z.
    const Eigen::VectorXd t = Eigen::VectorXd::Random(n), z = Eigen::VectorXd::Random(r);
    const Eigen::VectorXd y = l.triangularView<Eigen::Lower>().solve(t.head(p));
    const Eigen::VectorXd u = l.transpose().triangularView<Eigen::Upper>().solve(y - w.transpose() * z);
    Eigen::VectorXd work = t;
    const front_kernels::Kernels kernels = front_kernels::kernelsFor(p, r);
    kernels.forward(front.data(), work.data(), p, r);
    EXPECT_LE((work.head(p) - y).cwiseAbs().maxCoeff(), 1e-12);
    if (r > 0) {
      EXPECT_LE((work.tail(r) - (t.tail(r) - w * y)).cwiseAbs().maxCoeff(), 1e-12);
    }
    work.tail(r) = z;
    kernels.backward(front.data(), work.data(), p, r);
    EXPECT_LE((work.head(p) - u).cwiseAbs().maxCoeff(), 1e-12);
    if (r == 0) continue;
    EXPECT_LE((front.bottomRows(r) - w).cwiseAbs().maxCoeff(), 1e-13 * scale);
    EXPECT_LE((Eigen::MatrixXd(schur.triangularView<Eigen::Lower>()) - Eigen::MatrixXd(s.triangularView<Eigen::Lower>()))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-12 * scale);
  }
}

// Two sets of kernels factor a random positive definite front of p pivots
// handing r on, then solve with it: true when every value of the factor,
// the Schur complement and the solution is the same to the last bit.
void expectBitForBitEqual(const front_kernels::Kernels& one, const front_kernels::Kernels& other, int p, int r,
                          unsigned seed) {
  SCOPED_TRACE(std::to_string(p) + " pivots, " + std::to_string(r) + " handed");
  const int n = p + r;
  std::srand(seed);
  const Eigen::MatrixXd x = Eigen::MatrixXd::Random(n, n);
  const Eigen::MatrixXd m = x * x.transpose() + n * Eigen::MatrixXd::Identity(n, n);
  ASSERT_NE(one.factor, other.factor);
  Eigen::MatrixXd front[2] = {m.leftCols(p), m.leftCols(p)};
  Eigen::MatrixXd schur[2] = {m.bottomRightCorner(r, r), m.bottomRightCorner(r, r)};
  Eigen::VectorXd work[2] = {Eigen::VectorXd::Random(n), Eigen::VectorXd()};
  work[1] = work[0];
  for (int k = 0; k < 2; ++k) {
    const front_kernels::Kernels& kernels = k == 0 ? one : other;
    ASSERT_TRUE(kernels.factor(front[k].data(), schur[k].data(), p, r));
    kernels.forward(front[k].data(), work[k].data(), p, r);
    kernels.backward(front[k].data(), work[k].data(), p, r);
  }
  EXPECT_TRUE((front[0].array() == front[1].array()).all());
  EXPECT_TRUE((schur[0].array() == schur[1].array()).all());
  EXPECT_TRUE((work[0].array() == work[1].array()).all());
}

// The widths fixed at compile time change how the loops are unrolled, not
// the order of any sum: the factor and the solves equal the run-time loops'
// to the last bit, so a plan's iterates do not depend on which one a front
// takes.
TEST(IpmFrontKernels, CompileTimeWidthsGiveTheRunTimeLoopsResultsBitForBit) {
  for (const auto& [p, r] :
       std::vector<std::pair<int, int>>{{15, 15}, {21, 21}, {21, 27}, {15, 21}, {15, 27}, {27, 21}, {27, 33}})
    expectBitForBitEqual(front_kernels::kernelsFor(p, r), front_kernels::kernelsOf<0, 0>(), p, r, 29);
}

// The copy of the loops compiled for AVX2 (where the processor has it) does
// the same operations in the same order as the baseline one: the factor
// and the solves equal it to the last bit, at compile-time and run-time
// widths alike.
TEST(IpmFrontKernels, TheAvx2LoopsGiveTheBaselineResultsBitForBit) {
  using front_kernels::InstructionSet;
  if (front_kernels::fastestInstructionSet() != InstructionSet::kAvx2)
    GTEST_SKIP() << "no AVX2 on this processor or build";
  for (const auto& [p, r] :
       std::vector<std::pair<int, int>>{{15, 15}, {21, 21}, {21, 27}, {27, 33}, {7, 5}, {13, 0}, {9, 30}})
    expectBitForBitEqual(front_kernels::kernelsFor(p, r, InstructionSet::kBaseline),
                         front_kernels::kernelsFor(p, r, InstructionSet::kAvx2), p, r, 31);
}

#if KLEG_FRONT_KERNELS_AVX2
// The kernels ask cpuid themselves, at the first solve: the answer is the
// compiler's own run-time test's.
TEST(IpmFrontKernels, TheAvx2TestAgreesWithTheCompilersOwn) {
  EXPECT_EQ(front_kernels::processorHasAvx2(), static_cast<bool>(__builtin_cpu_supports("avx2")));
}
#endif

// A pivot block with a negative eigenvalue is refused, at every width.
TEST(IpmFrontKernels, AMatrixThatIsNotPositiveDefiniteIsRefused) {
  for (const auto& [p, r] : std::vector<std::pair<int, int>>{{15, 15}, {21, 21}, {21, 27}, {27, 33}, {6, 4}}) {
    SCOPED_TRACE(std::to_string(p) + " pivots");
    const int n = p + r;
    Eigen::MatrixXd m = Eigen::MatrixXd::Identity(n, n);
    m(p - 1, p - 2) = m(p - 2, p - 1) = 2.0;  // the last 2 × 2 pivot block has eigenvalues 3 and −1
    Eigen::MatrixXd front = m.leftCols(p), schur = m.bottomRightCorner(r, r);
    EXPECT_FALSE(front_kernels::kernelsFor(p, r).factor(front.data(), schur.data(), p, r));
  }
}

}  // namespace
}  // namespace kleg::test
