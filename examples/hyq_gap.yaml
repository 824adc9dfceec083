# HyQ (87 kg, example-robot-data's URDF) trots over a 20 cm gap at
# x = 0.7; the terrain pass puts every foothold clear of it.
name: hyq_gap
robot:
  urdf: package://example-robot-data/robots/hyq_description/robots/hyq_no_sensors.urdf
  stand: {srdf: package://example-robot-data/robots/hyq_description/srdf/hyq.srdf, config: standing}
  # The derived force limit (224 N a foot) holds at every point of the reach
  # box along every edge of the friction pyramid; a trot pair carries half
  # of HyQ's 851 N. The plan is allowed 500 N, and the joint check says
  # what that asks of the joints.
  legs:
    - {name: LF, frame: lf_foot, max_normal_force: 500}
    - {name: RF, frame: rf_foot, max_normal_force: 500}
    - {name: LH, frame: lh_foot, max_normal_force: 500}
    - {name: RH, frame: rh_foot, max_normal_force: 500}
environment:
  friction: 0.7
  terrain: {type: gap, x: 0.7, width: 0.2}
task:
  start: [0.0, 0.0]
  goal: [1.5, 0.0]
gait:
  dt: 0.04
  # settle 0.2 + 7 cycles × (0.24 + 0.24) + settle 0.2 = 3.76 s
  pattern: {type: trot, cycles: 7, swing: 0.24, stance: 0.0, settle: 0.2}
planner: {enabled: true, planner: RRTConnect, time_limit: 2.0, seed: 1}
solver: {name: kleg-ipm, max_iterations: 500, tolerance: 1.0e-6}
