# Solo-12 (2.5 kg, example-robot-data's URDF) bounds 0.6 m forward: hind
# legs, then front legs. Its URDF gives every joint an effort limit of
# 1000 N m (a placeholder: Solo's motors give about 2.7 N m), so the joint
# check is against that.
name: solo12_bound
robot:
  urdf: package://example-robot-data/robots/solo_description/robots/solo12.urdf
  stand: {srdf: package://example-robot-data/robots/solo_description/srdf/solo.srdf, config: standing}
  legs:
    - {name: FL, frame: FL_FOOT}
    - {name: FR, frame: FR_FOOT}
    - {name: HL, frame: HL_FOOT}
    - {name: HR, frame: HR_FOOT}
environment:
  friction: 0.7
  terrain: {type: flat}
task:
  start: [0.0, 0.0]
  goal: [0.6, 0.0]
gait:
  dt: 0.02
  # settle 0.2 + 6 cycles × (0.16 + 0.16) + settle 0.2 = 2.32 s
  pattern: {type: bound, cycles: 6, swing: 0.16, stance: 0.0, settle: 0.2}
solver: {name: kleg-ipm, max_iterations: 500, tolerance: 1.0e-6}
