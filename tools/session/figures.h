#pragma once
/// The figures of a plan: drawn by matplotlib (tools/plot/kleg_plot.py) in a
/// child process that the run's deadline can stop, and the viewer page.

#include <string>
#include <vector>

#include "kleg/core/output/output_folder.h"
#include "kleg/tools/session/deadline.h"

namespace kleg::session {

/// Draws figures with kleg_plot.py into the folder the arguments name,
/// killing the script at the deadline; `echo` passes on the paths it prints.
/// Returns false (with a message on stderr) when the figures were not all drawn.
bool runPlotScript(const std::vector<std::string>& arguments, const Deadline& deadline, bool echo);

/// runPlotScript into the staging folder (`--out` added); figures that were
/// not all drawn are dropped, so the folder has all of them or none.
void drawFigures(OutputFolder& folder, std::vector<std::string> arguments, const Deadline& deadline,
                 bool echo = false);

/// The figure name of plan.html, the 3D viewer page that kleg writes itself.
inline constexpr const char* kViewerFigure = "view";

/// The figures of `kleg plan --plots` by name: those kleg_plot.py draws, by
/// file stem (com for com.png, plan for plan.gif), and kViewerFigure.
const std::vector<std::string>& figureNames();
/// The file a figure of figureNames() is drawn into: com.png, plan.gif, plan.html.
std::string figureFile(const std::string& name);

}  // namespace kleg::session
