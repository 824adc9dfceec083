#pragma once
/// Ground that is level between straight edges across x: flat ground, a
/// step, stairs. A physics engine builds it from boxes with the planner's
/// heights and edges; other terrains have no such description.

#include <optional>
#include <vector>

namespace kleg {

class Terrain;

/// h = heights[k] between edges[k − 1] and edges[k] (edges increasing; the
/// first and last pieces unbounded), each edge smoothed over
/// kEdgeSmoothingWidth by the terrain itself.
struct LevelPieces {
  std::vector<double> edges;    ///< [n] x of each edge [m]
  std::vector<double> heights;  ///< [n + 1] [m]

  /// The height of the piece holding x, the edges sharp (x on an edge: the piece after it).
  double height(double x) const;
};

/// The pieces of a flat, step or stairs terrain; none for any other (a gap,
/// whose footholds the planner refuses, stones, slopes, heightmaps).
std::optional<LevelPieces> levelPiecesOf(const Terrain& terrain);

}  // namespace kleg
