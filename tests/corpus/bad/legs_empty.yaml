# bad: a robot without legs
robot:
  mass: 30.0
  nominal_height: 0.45
  legs: []
task: {start: [0.0, 0.0], goal: [0.3, 0.0]}
gait:
  dt: 0.05
  phases:
    - {type: stance, duration: 0.2}
    - {type: support, legs: [0, 3], duration: 0.3}
    - {type: stance, duration: 0.2}
