# A 30 kg quadruped crosses a field of no-go regions: a circle stands on the
# straight line from start to goal and a wall below it leaves too narrow a way
# past, so the terrain pass sends the body through the 1.1 m opening above it,
# turning along the path. The feet stay out of every region and the CoM in a
# corridor around the path.
name: no_go_field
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
  terrain: {type: flat}
  no_go:
    - {circle: [0.9, -0.1, 0.3]}
    - {polygon: [[0.75, -0.75], [1.05, -0.75], [1.05, -2.5], [0.75, -2.5]]}
    - {circle: [0.9, 1.6, 0.3]}
    - {circle: [0.15, 1.0, 0.15]}
    - {circle: [1.9, 1.0, 0.15]}
task:
  start: [0.0, 0.0]
  goal: [1.8, 0.0]
gait:
  dt: 0.04
  # settle 0.2 + 9 cycles × (0.2 + 0.2) + settle 0.2 = 4.0 s
  pattern: {type: trot, cycles: 9, swing: 0.2, stance: 0.0, settle: 0.2}
planner: {enabled: true, planner: RRTConnect, time_limit: 2.0, seed: 1}
solver: {name: kleg-ipm, max_iterations: 500, tolerance: 1.0e-6}
