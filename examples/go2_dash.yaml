# Unitree Go2 (16.085 kg, from its URDF as in go2_trot.yaml) dashes 0.6 m in
# three trot cycles on a grippy floor (μ 1.0), starting and stopping hard:
# its feet push with up to 0.69 of their normal force sideways to the
# ground. `kleg simulate --friction 0.3` runs the plan on a floor that
# gives less (docs/simulate.md, slip): the feet slip and the summary says so.
name: go2_dash
robot:
  urdf: package://example-robot-data/robots/go2_description/urdf/go2.urdf
  stand: {srdf: package://example-robot-data/robots/go2_description/srdf/go2.srdf, config: standing}
  # The derived force limit holds every edge of the friction pyramid within
  # the effort limits: at μ 1.0 that is 44.6 N a foot, less than the 79 N a
  # trot pair carries. Written here, 120 N; the joint check (summary.txt)
  # finds every joint within its limits along this plan.
  legs:
    - {name: LF, frame: FL_foot, foot_radius: 0.023, max_normal_force: 120}
    - {name: RF, frame: FR_foot, foot_radius: 0.023, max_normal_force: 120}
    - {name: LH, frame: RL_foot, foot_radius: 0.023, max_normal_force: 120}
    - {name: RH, frame: RR_foot, foot_radius: 0.023, max_normal_force: 120}
environment:
  friction: 1.0
  terrain: {type: flat}
task:
  start: [0.0, 0.0]
  goal: [0.6, 0.0]
gait:
  dt: 0.02
  # settle 0.1 + 3 cycles × (0.2 + 0.2) + settle 0.1 = 1.4 s
  pattern: {type: trot, cycles: 3, swing: 0.2, stance: 0.0, settle: 0.1}
