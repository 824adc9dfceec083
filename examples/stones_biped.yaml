# The biped of biped_walk.yaml walks 1 m on stepping stones: six round
# stones 14 cm across, 2 to 5 cm high, 13 cm apart along the walk and
# alternately under the left and the right foot (a stride of 26 cm per
# foot), between a start and a goal platform, over ground 1 m down. The
# terrain pass times the body so that each step lands on the next stone,
# and the NLP keeps each foot 2 cm inside it.
name: stones_biped
robot:
  mass: 40.0
  nominal_height: 0.8
  legs:
    - {name: L, nominal: [0.0, 0.1, -0.8], range: [0.25, 0.05, 0.1]}
    - {name: R, nominal: [0.0, -0.1, -0.8], range: [0.25, 0.05, 0.1]}
environment:
  friction: 0.8
  terrain:
    type: stones
    stones:
      - {polygon: [[-0.15, -0.2], [0.1, -0.2], [0.1, 0.2], [-0.15, 0.2]], height: 0.0}
      - {circle: [0.22, 0.1, 0.07], height: 0.02}
      - {circle: [0.35, -0.1, 0.07], height: 0.04}
      - {circle: [0.48, 0.1, 0.07], height: 0.05}
      - {circle: [0.61, -0.1, 0.07], height: 0.03}
      - {circle: [0.74, 0.1, 0.07], height: 0.02}
      - {circle: [0.87, -0.1, 0.07], height: 0.01}
      - {polygon: [[0.95, -0.2], [1.2, -0.2], [1.2, 0.2], [0.95, 0.2]], height: 0.0}
task:
  start: [0.0, 0.0]
  goal: [1.0, 0.0]
gait:
  dt: 0.02
  # settle 0.2 + 4 cycles × (0.3 + 0.1 + 0.3 + 0.1) + settle 0.2 = 3.6 s
  pattern: {type: walk, cycles: 4, swing: 0.3, stance: 0.1, settle: 0.2}
weights: {k: 1.0, F: 1.0e-4, S: 10.0}
planner: {enabled: true, planner: RRTConnect, time_limit: 2.0, seed: 1}
