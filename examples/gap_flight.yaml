# The quadruped of gap.yaml pronks 1.8 m over a 55 cm gap, from x = 0.5 to
# 1.05, wider than a bound's swing carries it: all four feet leave the ground
# together for 0.3 s, the front feet cross during one flight and the hind
# feet during the next.
name: gap_flight
robot:
  mass: 30.0
  nominal_height: 0.45
  max_normal_force: 1500
  legs:
    - {name: LF, nominal: [0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RF, nominal: [0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: LH, nominal: [-0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RH, nominal: [-0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
environment:
  friction: 0.7
  terrain: {type: gap, x: 0.5, width: 0.55}
task:
  start: [0.0, 0.0]
  goal: [1.8, 0.0]
gait:
  dt: 0.05
  # settle 0.3 + 4 cycles × (0.3 flight + 0.3 stance) + settle 0.3 = 3.0 s
  pattern: {type: pronk, cycles: 4, swing: 0.3, stance: 0.3, settle: 0.3}
planner: {enabled: true, planner: RRTConnect, time_limit: 2.0, seed: 1}
solver: {name: kleg-ipm, max_iterations: 500, tolerance: 1.0e-6}
