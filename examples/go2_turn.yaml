# Unitree Go2 (16 kg, example-robot-data's URDF) trots in place while it
# turns 90° left, with the base orientation in the model (rigid_body): its
# inertia I_b comes from the URDF at the SRDF's `standing` pose.
name: go2_turn
model: rigid_body
robot:
  urdf: package://example-robot-data/robots/go2_description/urdf/go2.urdf
  stand: {srdf: package://example-robot-data/robots/go2_description/srdf/go2.srdf, config: standing}
  legs:
    # Go2's feet collide as meshes: the lowest vertex of
    # collisions/foot_convex.stl lies 0.023 m below the foot frame
    - {name: LF, frame: FL_foot, foot_radius: 0.023}
    - {name: RF, frame: FR_foot, foot_radius: 0.023}
    - {name: LH, frame: RL_foot, foot_radius: 0.023}
    - {name: RH, frame: RR_foot, foot_radius: 0.023}
environment: {friction: 0.3}   # a smooth floor: see go2_trot.yaml
task:
  start: [0.0, 0.0]
  goal: [0.0, 0.0]
  start_yaw: 0.0
  yaw: 1.5707963267948966          # π/2: facing +y at the end [rad]
gait:
  dt: 0.02
  # settle 0.2 + 5 cycles × (0.2 + 0.2) + settle 0.2 = 2.4 s
  pattern: {type: trot, cycles: 5, swing: 0.2, stance: 0.0, settle: 0.2}
weights: {k: 1.0, F: 1.0e-4, S: 10.0, theta: 10.0}
