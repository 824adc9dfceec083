# The quadruped of gap.yaml trots 1.8 m over a 45 cm gap, from x = 0.70 to
# 1.15, wider than the 30 cm a foot reaches. A plain trot cannot cross it: one
# front foot is always down, the front hips share x, and over the gap's
# middle neither front foot has ground in reach, so the widest gap it crosses
# is 2·b_x = 0.3 m. This trot has a 0.2 s flight between its diagonal pairs
# (each stands 0.4 s): the last front foot before the gap leaves the ground
# with its hip at most b_x past the near edge, the next lands with its hip at
# least b_x short of the far edge, so the hips must move on by the gap less
# 2·b_x (15 cm) while all four feet are in the air, and the limit becomes
# 2·b_x + v·t_flight. The gap lies where the flights fall along the
# reference: from x = 0.65, RF's contact from 0.8 to 1.2 s would have no
# ground in reach at its middle (hip at 0.79 m, reach 0.64–0.94 m).
name: gap_wide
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
  terrain: {type: gap, x: 0.7, width: 0.45}
task:
  start: [0.0, 0.0]
  goal: [1.8, 0.0]
gait:
  dt: 0.05
  # settle 0.2 + 2 cycles × (0.4 + 0.2 + 0.4 + 0.2) + settle 0.2 = 2.8 s
  phases:
    - {type: stance, duration: 0.2}
    - {type: support, legs: [0, 3], duration: 0.4}
    - {type: flight, duration: 0.2}
    - {type: support, legs: [1, 2], duration: 0.4}
    - {type: flight, duration: 0.2}
    - {type: support, legs: [0, 3], duration: 0.4}
    - {type: flight, duration: 0.2}
    - {type: support, legs: [1, 2], duration: 0.4}
    - {type: flight, duration: 0.2}
    - {type: stance, duration: 0.2}
planner: {enabled: true, planner: RRTConnect, time_limit: 2.0, seed: 1}
# kleg-ipm reaches Ipopt's optimum (objective 5409.7368) in a tenth of the time.
solver: {name: kleg-ipm, max_iterations: 500, tolerance: 1.0e-6}
