# bad: a walk of one cycle whose feet cannot carry the body 1 m: each foot down lets it move 0.3 m
robot:
  mass: 30.0
  nominal_height: 0.45
  max_normal_force: 400
  legs:
    - {name: LF, nominal: [0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RF, nominal: [0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: LH, nominal: [-0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RH, nominal: [-0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
task:
  start: [0.0, 0.0]
  goal: [1.0, 0.0]
gait:
  dt: 0.05
  pattern: {type: wave, cycles: 1, swing: 0.2, stance: 0.0, settle: 0.2}
