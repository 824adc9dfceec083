# Bolt (1.25 kg biped with point feet, example-robot-data's URDF) walks
# 0.3 m forward: each step one foot in the air, then both down. Its URDF
# gives every joint an effort limit of 1000 N m (a placeholder), so the
# joint check is against that.
name: bolt_walk
robot:
  urdf: package://example-robot-data/robots/bolt_description/robots/bolt.urdf
  stand: {srdf: package://example-robot-data/robots/bolt_description/srdf/bolt.srdf, config: standing}
  legs:
    - {name: L, frame: FL_FOOT}
    - {name: R, frame: FR_FOOT}
environment: {friction: 0.8}
task:
  start: [0.0, 0.0]
  goal: [0.3, 0.0]
gait:
  dt: 0.02
  pattern: {type: walk, cycles: 4, swing: 0.2, stance: 0.06, settle: 0.2}
weights: {k: 1.0, F: 1.0e-4, S: 10.0}
