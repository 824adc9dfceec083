# A 30 kg quadruped turns 90° to its left on the spot, trotting, as a rigid
# body: its orientation is a variable, driven by the angular momentum the
# feet give it. 2.4 s at dt 0.02.
name: quadruped_turn
model: rigid_body
robot:
  mass: 30.0
  nominal_height: 0.45
  max_normal_force: 800
  inertia: [0.5, 1.3, 1.6]       # body frame, about the CoM [kg m²]
  legs:
    - {name: LF, nominal: [0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RF, nominal: [0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: LH, nominal: [-0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RH, nominal: [-0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
task:
  start: [0.0, 0.0]
  goal: [0.0, 0.0]
  start_yaw: 0.0
  yaw: 1.5707963267948966          # π/2: facing +y at the end [rad]
gait:
  dt: 0.02
  # settle 0.2 + 5 cycles × (0.2 + 0.2) + settle 0.2 = 2.4 s
  pattern: {type: trot, cycles: 5, swing: 0.2, stance: 0.0, settle: 0.2}
weights: {k: 1.0, F: 1.0e-4, S: 10.0, theta: 10.0}
