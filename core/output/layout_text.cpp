#include "kleg/core/output/layout_text.h"

#include <cstdio>

namespace kleg {

int phaseAt(const Layout& layout, int interval) {
  for (const PhaseSpan& span : layout.spans)
    if (interval >= span.first_interval && interval < span.end_interval) return span.index;
  return -1;
}

std::string legNames(const Scenario& scenario, const std::vector<int>& legs) {
  std::string names;
  for (int leg : legs) names += (names.empty() ? "" : " ") + scenario.robot.legs[static_cast<std::size_t>(leg)].name;
  return names.empty() ? "none" : names;
}

std::string timeSpan(const Layout& layout, int first, int end) {
  char text[64];
  std::snprintf(text, sizeof text, "%.3f–%.3f s", first * layout.dt, end * layout.dt);
  return text;
}

std::string phaseSpan(int first, int last) {
  return first == last ? "phase " + std::to_string(first)
                       : "phases " + std::to_string(first) + "–" + std::to_string(last);
}

std::string terrainPassLine(const TerrainPassSummary& pass) {
  char text[256];
  switch (pass.source) {
    case BodyPathSource::planner:
      std::snprintf(text, sizeof text, "terrain pass: %s found a body path of %.3g m in %.3g s; ",
                    pass.planner.c_str(), pass.path_length, pass.seconds);
      break;
    case BodyPathSource::planner_legs_down:
      std::snprintf(text, sizeof text,
                    "terrain pass: %s found a body path of %.3g m with ground for the legs down in %.3g s; ",
                    pass.planner.c_str(), pass.path_length, pass.seconds);
      break;
    case BodyPathSource::straight_line:
      std::snprintf(text, sizeof text,
                    "terrain pass: the straight line of %.3g m has ground for the legs down, no search, in %.3g s; ",
                    pass.path_length, pass.seconds);
      break;
    case BodyPathSource::in_place:
      std::snprintf(text, sizeof text, "terrain pass: start and goal coincide, no search, in %.3g s; ",
                    pass.seconds);
      break;
  }
  std::string line = text;
  if (pass.retimed) {
    std::snprintf(text, sizeof text, "timed for ground in reach at every knot, at most %.3g m/s; ", pass.fastest);
    line += text;
  }
  const char* mover = pass.on_stones ? "the stone search" : "snapping";
  if (pass.moved == 0) {
    line += std::string(mover) + " moved none of the " + std::to_string(pass.footholds) + " footholds";
  } else {
    std::snprintf(text, sizeof text, "%s moved %d of %d footholds, at most %.3g m", mover, pass.moved, pass.footholds,
                  pass.largest_move);
    line += text;
  }
  if (pass.left_to_timing > 0) {
    // "no foothold for leg RF, on the ground from t = 0.8 to 1.2 s: …": up to the colon.
    const std::string first = pass.first_left_to_timing.substr(0, pass.first_left_to_timing.find(':'));
    line += "; the written timing leaves " + std::to_string(pass.left_to_timing) +
            (pass.left_to_timing == 1 ? " contact run" : " contact runs") +
            " without ground in reach, left to the optimized durations (" + first + ")";
  }
  return line;
}

std::string phaseLines(const PlanningProblem& pp, const std::string& indent) {
  const Scenario& s = *pp.scenario;
  std::string lines;
  for (const PhaseSpan& span : pp.layout.spans) {
    char line[160];
    std::snprintf(line, sizeof line, "%3d  %-8s %s  intervals [%d, %d)  legs ", span.index,
                  s.gait.phases[static_cast<std::size_t>(span.index)]->type().c_str(),
                  timeSpan(pp.layout, span.first_interval, span.end_interval).c_str(), span.first_interval,
                  span.end_interval);
    lines += indent + line + legNames(s, span.legs) + "\n";
  }
  return lines;
}

}  // namespace kleg
