# A trotting quadruped takes a 60 N sideways shove for 0.3 s and still ends at the goal at rest.
name: quadruped_push
robot:
  mass: 30.0
  nominal_height: 0.45
  legs:
    - {name: LF, nominal: [0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RF, nominal: [0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: LH, nominal: [-0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RH, nominal: [-0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
environment:
  external_force: {force: [0.0, 60.0, 0.0], start: 0.8, duration: 0.3}
task:
  start: [0.0, 0.0]
  goal: [0.8, 0.0]
gait:
  dt: 0.02
  pattern: {type: trot, cycles: 5, swing: 0.2, stance: 0.0, settle: 0.2}
