# bad: the terrain pass over an area far too large to classify (goal x = 5000 m)
robot:
  mass: 30.0
  nominal_height: 0.45
  legs:
    - {name: LF, nominal: [0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RF, nominal: [0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: LH, nominal: [-0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RH, nominal: [-0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
task: {start: [0.0, 0.0], goal: [5000.0, 0.0]}
gait:
  dt: 0.05
  pattern: {type: trot, cycles: 1, swing: 0.2}
planner: {enabled: true}
