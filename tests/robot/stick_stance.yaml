# The two-legged stick robot of tests/corpus/bad/urdf/stick.urdf (its base's
# mesh resolves nowhere) shifts its weight 5 cm forward on both feet. Its
# legs swing fore and aft only: their boxes are written, flat across.
robot:
  urdf: ../corpus/bad/urdf/stick.urdf
  stand: {L_hip: 0.5, L_knee: -1.0, R_hip: 0.5, R_knee: -1.0}
  legs:
    - {name: L, frame: L_foot, range: [0.04, 0.0, 0.03]}
    - {name: R, frame: R_foot, range: [0.04, 0.0, 0.03]}
task: {start: [0, 0], goal: [0.05, 0]}
gait: {dt: 0.05, phases: [{type: stance, duration: 0.5}]}
