# Unitree Go2 (16.085 kg, from its URDF as in go2_trot.yaml) trots 0.75 m
# forward and is shoved sideways half-way, a push its planner is not told
# of: 80.4 N for 0.2 s, 1 m/s per kilogram of impulse (m · 1 m/s / 0.2 s),
# as quadruped_mpc's 150 N on 30 kg. `kleg mpc --plant mujoco` replans every
# 0.02 s from the robot simulated in MuJoCo; the first plan tracked by the
# same controller under the same push, without replanning, falls or drifts.
# On μ 0.3 with the derived reach box this push topples both loops;
# go2_push.yaml recovers from it (docs/simulate.md, push recovery).
name: go2_mpc
robot:
  urdf: package://example-robot-data/robots/go2_description/urdf/go2.urdf
  stand: {srdf: package://example-robot-data/robots/go2_description/srdf/go2.srdf, config: standing}
  legs:
    - {name: LF, frame: FL_foot, foot_radius: 0.023}
    - {name: RF, frame: FR_foot, foot_radius: 0.023}
    - {name: LH, frame: RL_foot, foot_radius: 0.023}
    - {name: RH, frame: RR_foot, foot_radius: 0.023}
environment:
  friction: 0.3
  terrain: {type: flat}
task:
  start: [0.0, 0.0]
  goal: [0.75, 0.0]
gait:
  dt: 0.02
  # settle 0.2 + 5 cycles × (0.2 + 0.2) + settle 0.2 = 2.4 s
  pattern: {type: trot, cycles: 5, swing: 0.2, stance: 0.0, settle: 0.2}
simulation:
  pushes: {force: [0.0, 80.4, 0.0], start: 1.0, duration: 0.2}
