#pragma once
/// What kleg accepts, in one place: sizes checked before an input is read or
/// built whole, so that memory and time stay bounded, and bounds on values
/// beyond which a number is no longer physical (and the NLP would overflow).
/// README.md's limits table lists the same numbers.

#include <cstddef>

namespace kleg::limits {

// Sizes.
constexpr std::size_t kScenarioBytes = 1 << 20;       ///< a scenario file (or a --set value)
constexpr int kYamlDepth = 32;                         ///< nested mappings and lists; a scenario needs 6
constexpr std::size_t kHeightmapBytes = 64ULL << 20;   ///< a heightmap file
/// A URDF or SRDF file (robot.urdf, robot.stand.srdf): example-robot-data's
/// largest, tiago_dual.urdf, has 211 kB.
constexpr std::size_t kRobotFileBytes = 8ULL << 20;
/// A solution.json read back (kleg view, and kleg plot's script, which holds
/// the same number): the largest plan kleg writes, kIntervals of kLegs legs
/// with one in contact, has about 140 MB.
constexpr std::size_t kSolutionBytes = 256ULL << 20;
/// The mesh files of a robot's link visuals, which the viewer page carries
/// (Go2's seven: 5.3 MB).
constexpr std::size_t kMeshBytes = 64ULL << 20;       ///< one mesh file
constexpr std::size_t kMeshesBytes = 256ULL << 20;    ///< all of a robot's mesh files together
constexpr int kMeshFiles = 1000;                       ///< a robot's distinct mesh files
constexpr long long kGridSamples = 1LL << 22;          ///< heightmap samples (2048 × 2048)
constexpr int kLegs = 64;
constexpr std::size_t kLegName = 32;                   ///< characters of a leg's name
constexpr int kPhases = 50000;                         ///< phases of a gait, listed or generated
constexpr int kPushes = 100;                           ///< entries of environment.external_force
constexpr int kNoGoVertices = 1000;                    ///< all no-go regions together; a circle counts one
constexpr int kStoneVertices = 100000;                 ///< all stepping stones together; a circle counts one
/// The horizon, N = T/Δt: what Ipopt solves well within a minute on a 2-core
/// machine (the trot at dt 0.02 with more cycles: 10 020 intervals in 14 s,
/// 16 000 in 34 s, 20 020 in 67 s; the solve grows as N^2.3). A larger
/// horizon could not finish in a time limit a user waits for, and is most
/// likely a typo in dt or a duration.
constexpr long long kIntervals = 16000;
/// The decision vector, 9(N + 1) for c, l, k plus 3 per leg in contact per
/// interval: the trot's at kIntervals, so that more legs mean a shorter
/// horizon rather than a longer solve.
constexpr long long kVariables = 250000;

// Values.
constexpr double kCoordinate = 1e4;         ///< [m] |x|, |y| of any place, and |height| of the ground
constexpr double kRobotSize = 10.0;         ///< [m] nominal height, leg offsets and ranges
constexpr double kMass = 1e5;               ///< [kg]
constexpr double kGravity = 100.0;          ///< [m/s²] four times Jupiter's
constexpr double kFriction = 10.0;          ///< μ; real contacts stay below 2
constexpr double kInertia = 1e8;            ///< [kg m²] |entry| of robot.inertia
constexpr double kMomentum = 1e6;           ///< [kg m/s], [kg m²/s] |component| of a start momentum
constexpr double kAngle = 100.0;            ///< [rad] |component| of a start orientation
constexpr double kForce = 1e6;              ///< [N] |component| of an external force
constexpr double kGrade = 10.0;             ///< slope rise per run (84°)
constexpr double kShortestWavelength = 0.01;  ///< [m] rough ground; shorter bumps overflow its derivatives
constexpr double kFinestResolution = 1e-3;  ///< [m] heightmap sample spacing
constexpr double kPlannerSeconds = 3600.0;  ///< [s] planner.time_limit

}  // namespace kleg::limits
