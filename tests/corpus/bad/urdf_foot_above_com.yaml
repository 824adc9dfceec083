# The stand folds the left leg up over the body.
robot:
  urdf: urdf/stick.urdf
  stand: {L_hip: 3.0, L_knee: -0.2, R_hip: 0.5, R_knee: -1.0}
  legs:
    - {name: L, frame: L_foot}
    - {name: R, frame: R_foot}
task: {start: [0, 0], goal: [0.1, 0]}
gait: {dt: 0.05, phases: [{type: stance, duration: 0.5}]}
