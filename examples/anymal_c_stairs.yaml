# ANYmal C (52 kg, example-robot-data's URDF) trots up three 5 cm steps,
# 35 cm deep, from x = 0.5, onto the landing. Mass, inertia, the nominal feet
# and their reach come from the URDF at the SRDF's `standing` pose; the
# terrain pass keeps every foot on a tread, clear of the edges.
name: anymal_c_stairs
robot:
  urdf: package://example-robot-data/robots/anymal_c_simple_description/urdf/anymal.urdf
  stand: {srdf: package://example-robot-data/robots/anymal_c_simple_description/srdf/anymal.srdf, config: standing}
  # The derived force limit (124 N a foot) holds at every point of the reach
  # box along every edge of the friction pyramid; a trot pair carries half
  # of ANYmal's 511 N. The plan is allowed 350 N, and the joint check says
  # what that asks of the joints.
  legs:
    - {name: LF, frame: LF_FOOT, max_normal_force: 350}
    - {name: RF, frame: RF_FOOT, max_normal_force: 350}
    - {name: LH, frame: LH_FOOT, max_normal_force: 350}
    - {name: RH, frame: RH_FOOT, max_normal_force: 350}
environment:
  friction: 0.7
  terrain: {type: stairs, x: 0.5, rise: 0.05, run: 0.35, steps: 3}
task:
  start: [0.0, 0.0]
  goal: [2.0, 0.0]
gait:
  dt: 0.04
  # settle 0.2 + 9 cycles × (0.2 + 0.2) + settle 0.2 = 4.0 s
  pattern: {type: trot, cycles: 9, swing: 0.2, stance: 0.0, settle: 0.2}
planner: {enabled: true, planner: RRTConnect, time_limit: 2.0, seed: 1}
solver: {name: kleg-ipm, max_iterations: 500, tolerance: 1.0e-6}
