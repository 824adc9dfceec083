# bad: the CoM 0.7 m up, the feet reach 0.35 to 0.55 m below it: no foot touches the ground
robot:
  mass: 30.0
  nominal_height: 0.7
  legs:
    - {name: LF, nominal: [0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RF, nominal: [0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: LH, nominal: [-0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RH, nominal: [-0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
task: {start: [0.0, 0.0], goal: [0.3, 0.0]}
gait:
  dt: 0.05
  phases:
    - {type: stance, duration: 0.2}
    - {type: support, legs: [0, 3], duration: 0.3}
    - {type: stance, duration: 0.2}
