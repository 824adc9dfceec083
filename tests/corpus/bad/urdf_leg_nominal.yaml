# A URDF robot's nominal is derived, not written.
robot:
  urdf: urdf/stick.urdf
  stand: {L_hip: 0.5, L_knee: -1.0, R_hip: 0.5, R_knee: -1.0}
  legs:
    - {name: L, frame: L_foot, nominal: [0, 0.1, -0.35]}
    - {name: R, frame: R_foot}
task: {start: [0, 0], goal: [0.1, 0]}
gait: {dt: 0.05, phases: [{type: stance, duration: 0.5}]}
