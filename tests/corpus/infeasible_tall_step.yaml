# Infeasible on purpose with optimized swings: a 17.5 cm step, which the
# terrain pass lets a body cross (planner.step_reach_share 0.9 of the 0.20 m
# vertical reach, 0.18 m). Standing, the feet fit: 0.175 m between a front
# foot on top and a hind foot below is less than the box's 0.20 m. Swinging,
# they do not: the knot before a front foot lands on top holds it 3 cm above
# the top (robot.swing_clearance), 0.205 m above the hind feet still below,
# in the same box. Drawn swings would cut through the edge; optimized ones
# must be reported, naming the leg and the time.
name: infeasible_tall_step
robot:
  mass: 30.0
  nominal_height: 0.45
  max_normal_force: 800
  swing: optimized
  legs:
    - {name: LF, nominal: [0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RF, nominal: [0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: LH, nominal: [-0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RH, nominal: [-0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
environment:
  friction: 0.7
  terrain: {type: step, x: 0.5, height: 0.175}
task:
  start: [0.0, 0.0]
  goal: [1.0, 0.0]
gait:
  dt: 0.04
  pattern: {type: trot, cycles: 5, swing: 0.2, stance: 0.0, settle: 0.2}
planner: {enabled: true, planner: RRTConnect, time_limit: 2.0, seed: 1}
solver: {name: kleg-ipm, max_iterations: 300, tolerance: 1.0e-6}
