# A 30 kg quadruped trots 1 m forward across a 20 cm gap from x = 0.45 to 0.65.
# The body passes over it; no foot may stand in it.
name: gap
robot:
  mass: 30.0
  nominal_height: 0.45
  max_normal_force: 800
  legs:
    - {name: LF, nominal: [0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RF, nominal: [0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: LH, nominal: [-0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RH, nominal: [-0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
environment:
  friction: 0.7
  terrain: {type: gap, x: 0.45, width: 0.2}
task:
  start: [0.0, 0.0]
  goal: [1.0, 0.0]
gait:
  dt: 0.04
  # settle 0.2 + 5 cycles × (0.2 + 0.2) + settle 0.2 = 2.4 s
  pattern: {type: trot, cycles: 5, swing: 0.2, stance: 0.0, settle: 0.2}
planner: {enabled: true, planner: RRTConnect, time_limit: 2.0, seed: 1}
solver: {name: kleg-ipm, max_iterations: 500, tolerance: 1.0e-6}
