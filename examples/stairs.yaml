# A 30 kg quadruped trots up three 7 cm steps, 35 cm deep, from x = 0.4, onto the landing.
# The terrain pass keeps every foot on a tread, clear of the edges.
name: stairs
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
  terrain: {type: stairs, x: 0.4, rise: 0.07, run: 0.35, steps: 3}
task:
  start: [0.0, 0.0]
  goal: [1.8, 0.0]
gait:
  dt: 0.04
  # settle 0.2 + 8 cycles × (0.2 + 0.2) + settle 0.2 = 3.6 s
  pattern: {type: trot, cycles: 8, swing: 0.2, stance: 0.0, settle: 0.2}
planner: {enabled: true, planner: RRTConnect, time_limit: 2.0, seed: 1}
solver: {name: kleg-ipm, max_iterations: 500, tolerance: 1.0e-6}
