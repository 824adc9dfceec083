#pragma once
/// A phase of a gait: a stretch of time with a fixed set of legs in contact.
/// Each phase adds its own blocks to the one problem: a force block for every
/// leg it holds on the ground, the centroidal dynamics of its intervals, the
/// friction pyramid, reachability, and the force and foothold costs. Footholds
/// are not the phase's: a leg that stays down across phases keeps one
/// foothold, so they belong to the contact schedule (see ProblemBuilder).
///
/// This is the interface the assembler sees; the types themselves, their
/// registry and the gaits built from them live in phases/. contribute() is
/// defined with the assembler (core/problem/phase_blocks.cpp), since it
/// makes the blocks.

#include <string>
#include <vector>

namespace kleg {

class ProblemBuilder;

/// Where a phase sits in the discretised horizon.
struct PhaseSpan {
  int index = 0;           ///< position in the gait
  int first_interval = 0;  ///< first interval i of the phase
  int end_interval = 0;    ///< one past the last interval
  std::vector<int> legs;   ///< legs in contact, ascending

  int intervalCount() const { return end_interval - first_interval; }
};

class Phase {
 public:
  explicit Phase(double duration) : duration_(duration) {}
  virtual ~Phase() = default;

  /// The registered type name.
  virtual std::string type() const = 0;
  /// The legs in contact for a robot with `leg_count` legs, ascending.
  virtual std::vector<int> contactLegs(int leg_count) const = 0;
  /// A short human description, e.g. "support [0, 3] 0.30 s".
  virtual std::string describe() const;

  /// Adds this phase's variable, constraint and cost blocks: the physics of
  /// section 1 for its contact set, then whatever addExtraBlocks adds. Not
  /// virtual, so that no phase type can leave the physics out.
  void contribute(const PhaseSpan& span, ProblemBuilder& builder) const;

  double duration() const { return duration_; }  ///< [s]
  /// Whole intervals of length dt in the phase (the duration is validated to
  /// be a multiple of dt when the gait is built).
  int intervalCount(double dt) const;

 protected:
  /// A phase type's own blocks on top of the physics (a plugin's apex
  /// constraint, say); none by default.
  virtual void addExtraBlocks(const PhaseSpan& span, ProblemBuilder& builder) const;

 private:
  /// Friction, reachability and the force and foothold costs of the legs in contact.
  void addContactBlocks(const PhaseSpan& span, ProblemBuilder& builder) const;

  double duration_;
};

/// `duration / dt` rounded, when it is a whole number within 1e-9 relative; else -1.
int wholeIntervals(double duration, double dt);

}  // namespace kleg
