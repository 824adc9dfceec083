# A 30 kg quadruped trots 1 m forward on flat ground: 2.4 s at dt 0.02.
name: quadruped_trot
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
weights: {k: 1.0, F: 1.0e-4, S: 10.0}
solver: {name: kleg-ipm, max_iterations: 500, tolerance: 1.0e-6}
