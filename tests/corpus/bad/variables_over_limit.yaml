# bad: eight legs standing 12 s at dt 0.001: 12 000 intervals (within the limit) but 396 009 variables
robot:
  mass: 60.0
  nominal_height: 0.45
  legs:
    - {name: L1, nominal: [0.6, 0.25, -0.45], range: [0.1, 0.1, 0.1]}
    - {name: R1, nominal: [0.6, -0.25, -0.45], range: [0.1, 0.1, 0.1]}
    - {name: L2, nominal: [0.2, 0.25, -0.45], range: [0.1, 0.1, 0.1]}
    - {name: R2, nominal: [0.2, -0.25, -0.45], range: [0.1, 0.1, 0.1]}
    - {name: L3, nominal: [-0.2, 0.25, -0.45], range: [0.1, 0.1, 0.1]}
    - {name: R3, nominal: [-0.2, -0.25, -0.45], range: [0.1, 0.1, 0.1]}
    - {name: L4, nominal: [-0.6, 0.25, -0.45], range: [0.1, 0.1, 0.1]}
    - {name: R4, nominal: [-0.6, -0.25, -0.45], range: [0.1, 0.1, 0.1]}
task: {start: [0.0, 0.0], goal: [0.0, 0.0]}
gait:
  dt: 0.001
  phases:
    - {type: stance, duration: 12.0}
