# An 8-legged robot, legs front to back, left before right (L1, R1 … L4, R4),
# with the alternating gait: {L1, R2, L3, R4} and {R1, L2, R3, L4} take turns,
# the robot's version of the trot and the tripod. 0.2 + 3 × 2 × 0.2 + 0.2 = 1.6 s.
name: octopod_alternating
robot:
  mass: 16.0
  nominal_height: 0.2
  legs:
    - {name: L1, nominal: [0.36, 0.18, -0.2], range: [0.08, 0.06, 0.06]}
    - {name: R1, nominal: [0.36, -0.18, -0.2], range: [0.08, 0.06, 0.06]}
    - {name: L2, nominal: [0.12, 0.22, -0.2], range: [0.08, 0.06, 0.06]}
    - {name: R2, nominal: [0.12, -0.22, -0.2], range: [0.08, 0.06, 0.06]}
    - {name: L3, nominal: [-0.12, 0.22, -0.2], range: [0.08, 0.06, 0.06]}
    - {name: R3, nominal: [-0.12, -0.22, -0.2], range: [0.08, 0.06, 0.06]}
    - {name: L4, nominal: [-0.36, 0.18, -0.2], range: [0.08, 0.06, 0.06]}
    - {name: R4, nominal: [-0.36, -0.18, -0.2], range: [0.08, 0.06, 0.06]}
task:
  start: [0.0, 0.0]
  goal: [0.4, 0.0]
gait:
  dt: 0.02
  pattern: {type: alternating, cycles: 3, swing: 0.2, stance: 0.0, settle: 0.2}
