# bad: two feet at a time of 50 N each cannot carry 30 kg (294 N) to a rest
robot:
  mass: 30.0
  nominal_height: 0.45
  max_normal_force: 50
  legs:
    - {name: LF, nominal: [0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RF, nominal: [0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: LH, nominal: [-0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RH, nominal: [-0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
task: {start: [0.0, 0.0], goal: [0.3, 0.0]}
gait:
  dt: 0.05
  pattern: {type: trot, cycles: 2, swing: 0.3, stance: 0.1}
