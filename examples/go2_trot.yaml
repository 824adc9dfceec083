# Unitree Go2 (15 kg) trots 1.5 m forward on flat ground: its mass, inertia,
# legs and reach come from its URDF (example-robot-data, docs/robots.md).
name: go2_trot
robot:
  urdf: package://example-robot-data/robots/go2_description/urdf/go2.urdf
  stand: {srdf: package://example-robot-data/robots/go2_description/srdf/go2.srdf, config: standing}
  # The foot's collision shape is a mesh, not a sphere: the lowest vertex of
  # collisions/foot_convex.stl lies 0.023 m below the foot frame.
  legs:
    - {name: LF, frame: FL_foot, foot_radius: 0.023}
    - {name: RF, frame: FR_foot, foot_radius: 0.023}
    - {name: LH, frame: RL_foot, foot_radius: 0.023}
    - {name: RH, frame: RR_foot, foot_radius: 0.023}
environment:
  # A smooth floor. The derived max_normal_force keeps every edge of the
  # friction pyramid within the joints' effort limits: at μ 0.7 that leaves
  # each foot 56 N, less than the 79 N a trot pair carries of the 158 N
  # weight; at μ 0.3, 88 N.
  friction: 0.3
  terrain: {type: flat}
task:
  start: [0.0, 0.0]
  goal: [1.5, 0.0]
gait:
  dt: 0.02
  # settle 0.2 + 10 cycles × (0.2 + 0.2) + settle 0.2 = 4.4 s
  pattern: {type: trot, cycles: 10, swing: 0.2, stance: 0.0, settle: 0.2}
