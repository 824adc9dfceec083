# The trot of quadruped_trot.yaml with the phase durations left to the
# optimizer: each phase keeps its knots, its length may go from half to twice
# what is written, and together they still last 2.4 s.
name: quadruped_trot_timed
robot:
  mass: 30.0
  nominal_height: 0.45
  max_normal_force: 800
  inertia: [0.5, 1.3, 1.6]       # body frame, about the CoM [kg m²]; used by model: rigid_body
  legs:
    - {name: LF, nominal: [0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RF, nominal: [0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: LH, nominal: [-0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RH, nominal: [-0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
environment:
  gravity: 9.81
  friction: 0.7
  terrain: {type: flat}
task:
  start: [0.0, 0.0]
  goal: [1.0, 0.0]
  final: {com_xy: true, rest: true}
gait:
  dt: 0.02
  # settle 0.2 + 5 cycles × (0.2 + 0.2) + settle 0.2 = 2.4 s
  pattern: {type: trot, cycles: 5, swing: 0.2, stance: 0.0, settle: 0.2}
  optimize_durations: {}         # {min, max} [s]; default per phase d/2 and 2d
weights: {k: 1.0, F: 1.0e-4, S: 10.0}
solver: {name: kleg-ipm, max_iterations: 500, tolerance: 1.0e-6}
