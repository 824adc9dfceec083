# A 6-legged robot's wave gait: one leg off the ground at a time, hind to
# front up the left side (L3, L2, L1), then up the right (R3, R2, R1), five
# legs always down. 0.2 + 6 × 0.2 + 0.2 = 1.6 s at dt 0.02.
name: hexapod_wave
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
