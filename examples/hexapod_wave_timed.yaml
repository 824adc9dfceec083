# The wave gait of hexapod_wave.yaml with the phase durations optimized:
# every swing may take from 0.1 to 0.4 s, the settles too, within the same
# 1.6 s.
name: hexapod_wave_timed
robot:
  mass: 12.0
  nominal_height: 0.2
  legs:
    - {name: L1, nominal: [0.25, 0.18, -0.2], range: [0.08, 0.06, 0.06]}
    - {name: R1, nominal: [0.25, -0.18, -0.2], range: [0.08, 0.06, 0.06]}
    - {name: L2, nominal: [0.0, 0.22, -0.2], range: [0.08, 0.06, 0.06]}
    - {name: R2, nominal: [0.0, -0.22, -0.2], range: [0.08, 0.06, 0.06]}
    - {name: L3, nominal: [-0.25, 0.18, -0.2], range: [0.08, 0.06, 0.06]}
    - {name: R3, nominal: [-0.25, -0.18, -0.2], range: [0.08, 0.06, 0.06]}
task:
  start: [0.0, 0.0]
  goal: [0.2, 0.0]
gait:
  dt: 0.02
  pattern: {type: wave, cycles: 1, swing: 0.2, stance: 0.0, settle: 0.2, order: [4, 2, 0, 5, 3, 1]}
  optimize_durations: {min: 0.1, max: 0.4}
