# A 40 kg biped walks 0.54 m forward and to its left, turning 45° on
# the way, as a rigid body: each foot swings alone in turn with double
# support between. 3.6 s at dt 0.02.
name: biped_turn
model: rigid_body
robot:
  mass: 40.0
  nominal_height: 0.8
  inertia: [1.6, 1.4, 0.4]         # body frame, about the CoM [kg m²]
  legs:
    - {name: L, nominal: [0.0, 0.1, -0.8], range: [0.25, 0.05, 0.1]}
    - {name: R, nominal: [0.0, -0.1, -0.8], range: [0.25, 0.05, 0.1]}
environment: {friction: 0.8}
task:
  start: [0.0, 0.0]
  goal: [0.5, 0.2]
  start_yaw: 0.0
  yaw: 0.7853981633974483          # π/4 [rad]
gait:
  dt: 0.02
  pattern: {type: walk, cycles: 4, swing: 0.3, stance: 0.1, settle: 0.2}
weights: {k: 1.0, F: 1.0e-4, S: 10.0, theta: 10.0}
