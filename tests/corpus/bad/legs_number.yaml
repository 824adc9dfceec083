# bad: legs is a number, not a list
robot:
  mass: 30.0
  nominal_height: 0.45
  legs: 3
task: {start: [0.0, 0.0], goal: [0.3, 0.0]}
gait:
  dt: 0.05
  phases:
    - {type: stance, duration: 0.2}
    - {type: support, legs: [0, 3], duration: 0.3}
    - {type: stance, duration: 0.2}
