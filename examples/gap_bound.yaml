# The quadruped of gap.yaml crosses a 45 cm gap, from x = 0.65 to 1.10, wider
# than the 30 cm a foot reaches. A plain trot cannot: one of its front feet
# (and one hind foot) is always down, and over the gap's middle neither front
# foot has ground in reach (gap_wide.yaml adds flights to the trot). A bound
# lifts both front feet together for the 0.4 s swing while the hind feet
# stand, then the hind feet while the front feet stand: each pair flies over
# the gap while the body moves on.
name: gap_bound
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
  terrain: {type: gap, x: 0.65, width: 0.45}
task:
  start: [0.0, 0.0]
  goal: [1.8, 0.0]
gait:
  dt: 0.05
  # settle 0.2 + 4 cycles × (0.4 + 0.4) + settle 0.2 = 3.6 s
  pattern: {type: bound, cycles: 4, swing: 0.4, stance: 0.0, settle: 0.2}
planner: {enabled: true, planner: RRTConnect, time_limit: 2.0, seed: 1}
solver: {name: kleg-ipm, max_iterations: 500, tolerance: 1.0e-6}
