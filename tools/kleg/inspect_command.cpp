/// `kleg inspect`: the variable and constraint layout, block by block.
#include <cstdio>

#include "command_options.h"
#include "commands.h"
#include "kleg/core/output/layout_text.h"
#include "kleg/core/output/output_folder.h"
#include "kleg/core/output/solution_writer.h"

namespace kleg::cli {

int runInspect(const InspectArguments& arguments) {
  if (!arguments.out.empty()) checkOutputFolderFor(arguments.out, arguments.scenario);
  const PreparedProblem prepared = prepare(arguments.scenario, arguments.out);
  const Problem& problem = prepared.problem->problem;
  const Scenario& s = *prepared.scenario;
  const Layout& layout = prepared.problem->layout;

  std::printf("phases of %s (dt %.4g s):\n%s", s.name.c_str(), s.gait.dt, phaseLines(*prepared.problem, "  ").c_str());

  std::printf("\ncontact runs: %zu, one foothold each\n", layout.schedule->runs().size());
  for (std::size_t r = 0; r < layout.schedule->runs().size(); ++r) {
    const ContactRun& run = layout.schedule->runs()[r];
    const VariableBlock& foothold = problem.variableBlocks()[problem.variableBlockOf(layout.foothold[r])];
    std::printf("  %s  %s  %s  intervals [%d, %d)\n", foothold.name.c_str(),
                phaseSpan(phaseAt(layout, run.first), phaseAt(layout, run.last)).c_str(),
                timeSpan(layout, run.first, run.last + 1).c_str(), run.first, run.last + 1);
  }

  std::printf("\nvariables: %d in %zu blocks\n", problem.variableCount(), problem.variableBlocks().size());
  for (const VariableBlock& block : problem.variableBlocks())
    std::printf("  [%6d, %6d)  %5d  %s\n", block.offset, block.offset + block.size, block.size, block.name.c_str());

  // Jacobian nonzeros per constraint block.
  const SparsityPattern& jac = problem.jacobianPattern();
  std::vector<int> nonzeros(problem.constraintBlocks().size(), 0);
  std::size_t block = 0;
  for (int k = 0; k < jac.nonZeros(); ++k) {
    while (block + 1 < nonzeros.size() && jac.rows[static_cast<std::size_t>(k)] >= problem.constraintOffset(block + 1))
      ++block;
    ++nonzeros[block];
  }
  std::printf("\nconstraints: %d rows in %zu blocks\n", problem.constraintCount(), problem.constraintBlocks().size());
  for (std::size_t b = 0; b < problem.constraintBlocks().size(); ++b) {
    const ConstraintBlock& c = *problem.constraintBlocks()[b];
    // The phase that added the block, its time and its legs in contact.
    std::string phase;
    const int index = b < layout.constraint_phase.size() ? layout.constraint_phase[b] : -1;
    if (index >= 0) {
      const PhaseSpan& span = layout.spans[static_cast<std::size_t>(index)];
      phase = "  phase " + std::to_string(index) + " " + s.gait.phases[static_cast<std::size_t>(index)]->type() +
              "  " + timeSpan(layout, span.first_interval, span.end_interval) + "  legs " + legNames(s, span.legs);
    }
    std::printf("  [%6d, %6d)  %5d rows  %6d nonzeros  %s%s\n", problem.constraintOffset(b),
                problem.constraintOffset(b) + c.rows(), c.rows(), nonzeros[b], c.name().c_str(), phase.c_str());
  }
  std::printf("\ncosts: %zu blocks, %d residuals\n", problem.costBlocks().size(), problem.residualCount());
  for (const QuadraticCost& cost : problem.costBlocks())
    std::printf("  %-10s w = %-8.3g %5d residuals  %s\n", costTermName(cost.term), cost.weight, cost.residualCount(),
                cost.name.c_str());
  std::printf("\nJacobian %d x %d, %d nonzeros (%.3f%%); Hessian of the Lagrangian %d nonzeros (lower triangle)\n",
              problem.constraintCount(), problem.variableCount(), jac.nonZeros(),
              100.0 * jac.nonZeros() / std::max(1.0, 1.0 * problem.constraintCount() * problem.variableCount()),
              problem.hessianPattern().nonZeros());

  if (!arguments.out.empty()) {
    OutputFolder folder(arguments.out, prepared.deadline.remaining());
    folder.write("layout.json", layoutJson(problem));
    if (arguments.plots) drawFigures(folder, {"--layout", folder.staging() + "/layout.json"}, prepared.deadline);
    for (const auto& path : folder.commit()) std::printf("wrote %s\n", path.c_str());
  }
  return kConverged;
}

Command addInspectCommand(CLI::App& kleg) {
  auto inspect = std::make_shared<InspectArguments>();
  CLI::App* command = kleg.add_subcommand("inspect", "show the variable and constraint layout");
  addScenarioOptions(command, inspect->scenario);
  command->add_option("--out", inspect->out, "also write layout.json and the sparsity picture here (default: none)")
      ->type_name("DIR");
  command->add_flag_callback("--no-plots", [inspect] { inspect->plots = false; }, "skip the picture");
  return {command, [inspect] { return runInspect(*inspect); }};
}

}  // namespace kleg::cli
