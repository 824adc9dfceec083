# The quadruped of gap.yaml trots 2.3 m over stepping stones: a start and a
# goal platform with a zig-zag between them, square stones on the left and
# round ones on the right, each line half a stride behind the other, their
# tops from 1 to 5 cm high over ground 1 m down. The terrain pass chooses the
# stone of every contact run; the NLP keeps each foot 2 cm inside its stone.
name: stones_trot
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
  terrain:
    type: stones
    depth: 1.0
    stones:
      # the start platform, under the robot's four feet
      - {polygon: [[-0.55, -0.35], [0.47, -0.35], [0.47, 0.35], [-0.55, 0.35]], height: 0.0}
      # the zig-zag
      - {polygon: [[0.53, 0.09], [0.77, 0.09], [0.77, 0.31], [0.53, 0.31]], height: 0.03}
      - {circle: [0.80, -0.20, 0.12], height: 0.04}
      - {polygon: [[0.83, 0.09], [1.07, 0.09], [1.07, 0.31], [0.83, 0.31]], height: 0.05}
      - {circle: [1.10, -0.20, 0.12], height: 0.01}
      - {polygon: [[1.13, 0.09], [1.37, 0.09], [1.37, 0.31], [1.13, 0.31]], height: 0.02}
      - {circle: [1.40, -0.20, 0.12], height: 0.05}
      - {polygon: [[1.43, 0.09], [1.67, 0.09], [1.67, 0.31], [1.43, 0.31]], height: 0.04}
      - {circle: [1.70, -0.20, 0.12], height: 0.02}
      # the goal platform
      - {polygon: [[1.85, -0.35], [2.80, -0.35], [2.80, 0.35], [1.85, 0.35]], height: 0.0}
task:
  start: [0.0, 0.0]
  goal: [2.3, 0.0]
gait:
  dt: 0.04
  # settle 0.2 + 12 cycles × (0.2 + 0.2) + settle 0.2 = 5.2 s
  pattern: {type: trot, cycles: 12, swing: 0.2, stance: 0.0, settle: 0.2}
planner: {enabled: true, planner: RRTConnect, time_limit: 2.0, seed: 1, stone_margin: 0.02}
solver: {name: ipopt, max_iterations: 500, tolerance: 1.0e-6}
