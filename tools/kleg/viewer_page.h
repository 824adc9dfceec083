#pragma once
/// The 3D viewer page (tools/viewer): one self-contained HTML file, the
/// viewer's template with the plans inlined, for `kleg view` and the
/// plan.html of `kleg plan`.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "robot_files.h"

namespace kleg::cli {

/// A solution.json to show, with the path it is named by in the legend.
struct ViewedPlan {
  std::string path;
  nlohmann::json solution;
  /// The robot's URDF and meshes, when the solution has robot.urdf and joints.
  std::optional<RobotFiles> robot;
  /// Its simulation as the page overlays it (readViewedSimulation), when one is shown.
  std::optional<nlohmann::json> simulation;
};

/// Reads a solution.json and checks what the viewer draws (time, com, legs,
/// foot, force, contact, joints and their sizes); throws InputError naming
/// the file, the line and the key. With robot.urdf and joints it reads the
/// robot's files (readRobotFiles) and says on stderr, in one line, which of
/// them the page cannot draw.
ViewedPlan readViewedPlan(const std::string& path);

/// The template kleg_viewer.html: KLEG_VIEWER_TEMPLATE, else the one this
/// build made, else the installed one; empty when there is none.
std::string viewerTemplatePath();

/// The page showing these plans; throws std::runtime_error when the template
/// is missing or malformed.
std::string viewerPage(const std::vector<ViewedPlan>& plans);

/// Writes a page of `plans` plans to `out`, whole or not at all (beside it
/// first, then renamed over), and prints the line that says so; throws
/// std::runtime_error when it cannot.
void writePageFile(const std::string& out, const std::string& page, std::size_t plans);

}  // namespace kleg::cli
