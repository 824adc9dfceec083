# bad: a pattern whose settle is longer than the greatest duration
robot:
  mass: 30.0
  nominal_height: 0.45
  legs:
    - {name: LF, nominal: [0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RF, nominal: [0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: LH, nominal: [-0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RH, nominal: [-0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
task: {start: [0.0, 0.0], goal: [0.3, 0.0]}
gait:
  dt: 0.05
  pattern: {type: trot, cycles: 2, swing: 0.2, settle: 0.3}
  optimize_durations:
    min: 0.1
    max: 0.25
