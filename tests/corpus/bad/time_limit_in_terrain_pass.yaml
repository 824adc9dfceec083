# bad: a wall across the walk; the planner may search 30 s, the run has 0.3 s
robot:
  mass: 30.0
  nominal_height: 0.45
  legs:
    - {name: LF, nominal: [0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RF, nominal: [0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: LH, nominal: [-0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RH, nominal: [-0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
environment:
  terrain: {type: flat}
  no_go:
    - {polygon: [[0.9, -3.0], [1.0, -3.0], [1.0, 3.0], [0.9, 3.0]]}
task: {start: [0.0, 0.0], goal: [2.0, 0.0]}
gait:
  dt: 0.05
  pattern: {type: trot, cycles: 5, swing: 0.2, stance: 0.0, settle: 0.2}
planner: {enabled: true, planner: RRTConnect, time_limit: 30}
solver: {name: ipopt, time_limit: 0.3}
