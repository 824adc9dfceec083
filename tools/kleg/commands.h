#pragma once
/// The `kleg` subcommands (docs/cli.md). Each returns the exit status.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "kleg/tools/session/deadline.h"
#include "kleg/tools/session/exit_code.h"
#include "kleg/tools/session/figures.h"
#include "kleg/tools/session/prepared_problem.h"
#include "kleg/tools/session/solves.h"
#include "kleg/solvers/solver_registry.h"

namespace CLI {
class App;
}

namespace kleg::cli {

// The command line is a front end of the session: its names are the CLI's own.
using namespace kleg::session;

/// One subcommand of `kleg`: its options, bound to its arguments, and what
/// runs it once they are parsed.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

/// The subcommands added to `kleg` for the command line argv, in the order
/// its help lists them; each declares its own options in its own file
/// (add*Command below). A command named first comes alone, `kleg --version`
/// has none, any other command line has every one.
std::vector<Command> addCommands(CLI::App& kleg, int argc, const char* const* argv);

Command addPlanCommand(CLI::App& kleg);
Command addCompareCommand(CLI::App& kleg);
Command addMpcCommand(CLI::App& kleg);
Command addCheckCommand(CLI::App& kleg);
Command addInspectCommand(CLI::App& kleg);
Command addListCommand(CLI::App& kleg);
Command addPlotCommand(CLI::App& kleg);
Command addViewCommand(CLI::App& kleg);
Command addSimulateCommand(CLI::App& kleg);
Command addSweepCommand(CLI::App& kleg);
Command addHelpCommand(CLI::App& kleg);

/// "plan, compare, mpc, check, inspect, list, plot, view, simulate, sweep, help".
std::string commandList(CLI::App& kleg);
/// "unknown command 'plann' (did you mean plan?); the commands are plan, ...".
std::string unknownCommand(CLI::App& kleg, const std::string& name);

struct PlanArguments {
  ScenarioArguments scenario;
  std::string solver;  ///< overrides solver.name
  std::string out = "kleg_out";
  bool plots = true;
  std::vector<std::string> figures;  ///< --plots: the figure stems to draw; every one when empty
  bool quiet = false;                ///< no per-iteration progress, no figure progress
};

/// A solver comparison (one model, several solvers) or a model comparison
/// (several models, one solver).
struct CompareArguments {
  ScenarioArguments scenario;
  std::vector<std::string> solvers;  ///< empty: every solver this build has, or with --models the scenario's
  std::vector<std::string> models;   ///< empty: the scenario's; several: a model comparison
  std::string out = "kleg_compare";
  bool plots = true;  ///< the figure of a model comparison
};

/// `kleg check`, and with --derivatives the check of every block's derivatives.
struct CheckArguments {
  ScenarioArguments scenario;
  bool derivatives = false;
  int points = 3;       ///< random points besides the initial guess
  double step = 1e-6;   ///< central-difference step
};

struct InspectArguments {
  ScenarioArguments scenario;
  std::string out;  ///< where layout.json and layout.png go; none when empty
  bool plots = true;
};

/// The closed loop of receding-horizon replanning.
struct MpcArguments {
  ScenarioArguments scenario;
  std::string solver;   ///< overrides solver.name
  std::optional<std::string> horizon;  ///< H [s] as written; none: 0.6 s, or the plan's length if shorter
  std::optional<std::string> rate;     ///< ticks per second as written; none: one tick per gait.dt
  std::string out = "kleg_mpc";
  std::string plant = "rk4";  ///< rk4: the centroidal model; mujoco: the URDF robot in MuJoCo
  bool quiet = false;
  bool plots = true;    ///< mpc_tracking.png and mpc_top_view.png
};

/// The 3D viewer page of one or more solutions (tools/viewer).
struct ViewArguments {
  std::vector<std::string> solutions;
  std::string out;  ///< the page; plan.html beside the first solution when empty
  std::string simulation;  ///< the first solution's kleg simulate folder; empty: simulate beside each, if any
};

/// Every combination of a grid of overrides planned (tools/python).
struct SweepArguments {
  ScenarioArguments scenario;
  std::vector<std::string> grid;  ///< KEY=V1,V2,...
  std::string solver;
  bool dask = false;               ///< --dask: a LocalCluster, or the scheduler at dask_address
  std::string dask_address;
  int workers = 0;                 ///< 0: every core (2 Dask workers)
  std::string out = "kleg_sweep";
  bool quiet = false;
};

int runPlan(const PlanArguments& arguments);
int runSweep(const SweepArguments& arguments);
int runMpc(const MpcArguments& arguments);
int runCompare(const CompareArguments& arguments);
int runCheck(const CheckArguments& arguments);
int runInspect(const InspectArguments& arguments);
int runList(const std::vector<std::string>& plugins);
int runPlot(const std::string& solution, const std::string& out);
int runView(const ViewArguments& arguments);

}  // namespace kleg::cli
