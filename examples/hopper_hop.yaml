# A one-legged hopper (K = 1) hops 0.3 m: three flights, each followed by a
# landing stance on its one foot. 0.2 + 3 × (0.12 + 0.2) + 0.2 = 1.36 s at dt 0.02.
name: hopper_hop
robot:
  mass: 5.0
  nominal_height: 0.5
  max_normal_force: 400
  legs:
    - {name: foot, nominal: [0.0, 0.0, -0.5], range: [0.15, 0.08, 0.12]}
environment: {friction: 0.8}
task:
  start: [0.0, 0.0]
  goal: [0.3, 0.0]
gait:
  dt: 0.02
  pattern: {type: hop, cycles: 3, swing: 0.12, stance: 0.2, settle: 0.2}
