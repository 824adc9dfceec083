# bad: rough ground with the terrain pass off: the body's reference would stay at the start's height
robot:
  mass: 30.0
  nominal_height: 0.45
  legs:
    - {name: LF, nominal: [0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RF, nominal: [0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: LH, nominal: [-0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RH, nominal: [-0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
environment:
  terrain: {type: rough, amplitude: 0.02, wavelength: 0.6, seed: 1}
task: {start: [0.0, 0.0], goal: [0.3, 0.0]}
planner: {enabled: false}
gait:
  dt: 0.05
  phases:
    - {type: stance, duration: 0.2}
    - {type: support, legs: [0, 3], duration: 0.3}
    - {type: stance, duration: 0.2}
