# A quadruped pronks forward: all four legs leave the ground together.
name: quadruped_pronk
robot:
  mass: 30.0
  nominal_height: 0.45
  max_normal_force: 1200
  legs:
    - {name: LF, nominal: [0.35, 0.20, -0.45], range: [0.15, 0.10, 0.12]}
    - {name: RF, nominal: [0.35, -0.20, -0.45], range: [0.15, 0.10, 0.12]}
    - {name: LH, nominal: [-0.35, 0.20, -0.45], range: [0.15, 0.10, 0.12]}
    - {name: RH, nominal: [-0.35, -0.20, -0.45], range: [0.15, 0.10, 0.12]}
task:
  start: [0.0, 0.0]
  goal: [0.6, 0.0]
gait:
  dt: 0.02
  phases:
    - {type: stance, duration: 0.4}
    - {type: flight, duration: 0.12}
    - {type: stance, duration: 0.3}
    - {type: flight, duration: 0.12}
    - {type: stance, duration: 0.3}
    - {type: flight, duration: 0.12}
    - {type: stance, duration: 0.4}
