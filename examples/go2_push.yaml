# Unitree Go2 (16.085 kg, from its URDF as in go2_trot.yaml) trots 0.75 m
# forward and is shoved sideways half-way by 80.4 N for 0.2 s: 1 m/s per
# kilogram of impulse (m · 1 m/s / 0.2 s), quadruped_mpc's push, which its
# planner is not told of. `kleg mpc --plant mujoco --horizon 0.8` replans
# every 0.02 s from the robot simulated in MuJoCo and comes back to the goal;
# the first plan tracked by the same controller under the same push, without
# replanning, falls (docs/simulate.md, push recovery).
name: go2_push
robot:
  urdf: package://example-robot-data/robots/go2_description/urdf/go2.urdf
  stand: {srdf: package://example-robot-data/robots/go2_description/srdf/go2.srdf, config: standing}
  # The push is taken by stepping sideways: a foot set 0.08 m out from its
  # nominal place leans the leg's force 14° into the push. The derived box
  # (±0.04 m sideways: s · reach_aspect, s = 0.041 m set by the knee's
  # limit) is traded for a flatter one the legs reach as well (checked at
  # load).
  # At μ 0.7 the derived force limit is 56 N a foot, less than the 79 N a
  # trot pair carries; written here, 120 N, as go2_dash.yaml.
  legs:
    - {name: LF, frame: FL_foot, foot_radius: 0.023, max_normal_force: 120, range: [0.06, 0.08, 0.02]}
    - {name: RF, frame: FR_foot, foot_radius: 0.023, max_normal_force: 120, range: [0.06, 0.08, 0.02]}
    - {name: LH, frame: RL_foot, foot_radius: 0.023, max_normal_force: 120, range: [0.06, 0.08, 0.02]}
    - {name: RH, frame: RR_foot, foot_radius: 0.023, max_normal_force: 120, range: [0.06, 0.08, 0.02]}
environment:
  friction: 0.7
  terrain: {type: flat}
task:
  start: [0.0, 0.0]
  goal: [0.75, 0.0]
gait:
  dt: 0.02
  # settle 0.2 + 5 cycles × (0.2 + 0.2) + settle 0.2 = 2.4 s
  pattern: {type: trot, cycles: 5, swing: 0.2, stance: 0.0, settle: 0.2}
# Go2 rolls with an inertia of 0.19 kg m² (the derived robot.inertia): the
# 1 kg m²/s of angular momentum a plan may lean on at weight 1 is 5 rad/s of
# roll, which the body cannot take. Weighed 1000 times the linear momentum,
# the windows push through the CoM and step instead.
weights: {k: 1000}
simulation:
  pushes: {force: [0.0, 80.4, 0.0], start: 1.0, duration: 0.2}
