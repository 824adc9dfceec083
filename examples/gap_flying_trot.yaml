# The quadruped of gap_wide.yaml trots 2.2 m with 0.24 s flights between
# its diagonal pairs (each stands 0.3 s) over a 50 cm gap from x = 0.7 to
# 1.2. Timed with the minimum-jerk profile, LF would stand from 1.28 to
# 1.58 s with no ground in reach; the terrain pass times the body along the
# path instead so that every contact run has ground at each of its knots,
# the front feet crossing during one flight and the hind feet during a later
# one. The gap may lie anywhere from x = 0.6 to 1.1.
name: gap_flying_trot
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
  terrain: {type: gap, x: 0.7, width: 0.5}
task:
  start: [0.0, 0.0]
  goal: [2.2, 0.0]
gait:
  dt: 0.02
  # settle 0.2 + 3 cycles × (0.3 + 0.24 + 0.3 + 0.24) + settle 0.2 = 3.64 s
  phases:
    - {type: stance, duration: 0.2}
    - {type: support, legs: [0, 3], duration: 0.3}
    - {type: flight, duration: 0.24}
    - {type: support, legs: [1, 2], duration: 0.3}
    - {type: flight, duration: 0.24}
    - {type: support, legs: [0, 3], duration: 0.3}
    - {type: flight, duration: 0.24}
    - {type: support, legs: [1, 2], duration: 0.3}
    - {type: flight, duration: 0.24}
    - {type: support, legs: [0, 3], duration: 0.3}
    - {type: flight, duration: 0.24}
    - {type: support, legs: [1, 2], duration: 0.3}
    - {type: flight, duration: 0.24}
    - {type: stance, duration: 0.2}
planner: {enabled: true, planner: RRTConnect, time_limit: 2.0, seed: 1}
