# A 30 kg quadruped trots 1.4 m over measured ground: heights on a 0.1 m grid in
# heightmap_mound.csv beside this file (a 6 cm mound, then a 4 cm rise).
name: heightmap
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
  terrain: {type: heightmap, file: heightmap_mound.csv, resolution: 0.1, origin: [-0.8, -0.6]}
task:
  start: [0.0, 0.0]
  goal: [1.4, 0.0]
gait:
  dt: 0.05
  # settle 0.2 + 7 cycles × (0.2 + 0.2) + settle 0.2 = 3.2 s
  pattern: {type: trot, cycles: 7, swing: 0.2, stance: 0.0, settle: 0.2}
planner: {enabled: true, planner: RRTConnect, time_limit: 2.0, seed: 1}
solver: {name: kleg-ipm, max_iterations: 500, tolerance: 1.0e-6}
