#include "kleg/tools/simulate/simulate_options.h"

#include <cmath>

#include "kleg/core/input/error.h"
#include "kleg/tools/simulate/simulation_plan.h"

namespace kleg::simulate {

namespace {

/// One line naming the option and its value: "--rate 300: ...".
[[noreturn]] void refuse(const std::string& option, double value, const std::string& why) {
  throw InputError(SourceLocation{option + " " + quantityText(value), 0}, "", why);
}

}  // namespace

void SimulateOptions::validate(const SimulationPlan& plan) const {
  if (!(rate > 0.0) || !std::isfinite(rate)) refuse("--rate", rate, "must be a positive number of steps per second");
  for (std::size_t i = 0; i + 1 < plan.time.size(); ++i) {
    const double interval = plan.time[i + 1] - plan.time[i];
    const double steps = interval * rate;
    if (steps < 1.0 - kStepTolerance * rate || std::fabs(steps - std::round(steps)) > kStepTolerance * rate)
      refuse("--rate", rate,
             "the step 1/rate = " + quantityText(1.0 / rate, "s") + " does not divide the plan's interval " +
                 std::to_string(i) + " of " + quantityText(interval, "s") + " (" + plan.path + ": time)");
  }
  if (friction && !(*friction > 0.0 && std::isfinite(*friction)))
    refuse("--friction", *friction, "must be a positive friction coefficient");
}

}  // namespace kleg::simulate
