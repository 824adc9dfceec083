# A 6-legged robot with the alternating tripod gait.
name: hexapod_tripod
robot:
  mass: 12.0
  nominal_height: 0.2
  legs:
    - {name: L1, nominal: [0.25, 0.18, -0.2], range: [0.08, 0.06, 0.06]}
    - {name: R1, nominal: [0.25, -0.18, -0.2], range: [0.08, 0.06, 0.06]}
    - {name: L2, nominal: [0.0, 0.22, -0.2], range: [0.08, 0.06, 0.06]}
    - {name: R2, nominal: [0.0, -0.22, -0.2], range: [0.08, 0.06, 0.06]}
    - {name: L3, nominal: [-0.25, 0.18, -0.2], range: [0.08, 0.06, 0.06]}
    - {name: R3, nominal: [-0.25, -0.18, -0.2], range: [0.08, 0.06, 0.06]}
task:
  start: [0.0, 0.0]
  goal: [0.5, 0.0]
gait:
  dt: 0.02
  pattern: {type: tripod, cycles: 4, swing: 0.2, stance: 0.0, settle: 0.2}
