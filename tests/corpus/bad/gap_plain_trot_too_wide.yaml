# gap_wide.yaml's trot without flights at dt 0.02 over a 0.40 m gap: a front
# foot is always down, so no timing crosses more than 2 b_x + v_max dt.
name: gap_plain_trot_too_wide
robot:
  mass: 30.0
  nominal_height: 0.45
  max_normal_force: 800
  legs:
    - {name: LF, nominal: [0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RF, nominal: [0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: LH, nominal: [-0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RH, nominal: [-0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
environment:
  friction: 0.7
  terrain: {type: gap, x: 0.7, width: 0.40}
task:
  start: [0.0, 0.0]
  goal: [1.8, 0.0]
gait:
  dt: 0.02
  pattern: {type: trot, cycles: 4, swing: 0.3, stance: 0.0, settle: 0.2}
planner: {enabled: true, planner: RRTConnect, time_limit: 2.0, seed: 1}
