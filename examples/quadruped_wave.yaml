# A quadruped's wave gait: each leg swings alone in turn (LF, RH, RF, LH), the
# other three in support, with a short full stance between steps.
name: quadruped_wave
robot:
  mass: 30.0
  nominal_height: 0.45
  legs:
    - {name: LF, nominal: [0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RF, nominal: [0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: LH, nominal: [-0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RH, nominal: [-0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
task:
  start: [0.0, 0.0]
  goal: [0.5, 0.0]
gait:
  dt: 0.02
  pattern: {type: wave, cycles: 2, swing: 0.3, stance: 0.1, settle: 0.2, order: [0, 3, 1, 2]}
