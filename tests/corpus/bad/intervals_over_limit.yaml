# bad: a trot of 1000 cycles at dt 0.02, 20 020 intervals: more than Ipopt solves in a minute here
robot:
  mass: 30.0
  nominal_height: 0.45
  legs:
    - {name: LF, nominal: [0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RF, nominal: [0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: LH, nominal: [-0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RH, nominal: [-0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
task: {start: [0.0, 0.0], goal: [200.0, 0.0]}
gait:
  dt: 0.02
  pattern: {type: trot, cycles: 1000, swing: 0.2, stance: 0.0, settle: 0.2}
