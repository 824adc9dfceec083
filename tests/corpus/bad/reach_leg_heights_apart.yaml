# bad: LF reaches 0.26 to 0.34 m below the CoM, the others 0.35 to 0.55 m: no height holds them down together
robot:
  mass: 30.0
  nominal_height: 0.45
  legs:
    - {name: LF, nominal: [0.35, 0.20, -0.30], range: [0.15, 0.10, 0.04]}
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
