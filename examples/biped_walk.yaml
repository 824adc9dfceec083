# A 40 kg biped walks 0.6 m: each foot swings alone in turn with double support between.
name: biped_walk
robot:
  mass: 40.0
  nominal_height: 0.8
  legs:
    - {name: L, nominal: [0.0, 0.1, -0.8], range: [0.25, 0.05, 0.1]}
    - {name: R, nominal: [0.0, -0.1, -0.8], range: [0.25, 0.05, 0.1]}
environment: {friction: 0.8}
task:
  start: [0.0, 0.0]
  goal: [0.6, 0.0]
gait:
  dt: 0.02
  pattern: {type: walk, cycles: 3, swing: 0.3, stance: 0.1, settle: 0.2}
weights: {k: 1.0, F: 1.0e-4, S: 10.0}
