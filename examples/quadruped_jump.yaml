# A quadruped jumps forward with the `jump` phase type of the example plugin:
# a flight in which the CoM must rise at least `apex` above takeoff by
# mid-flight. The type is not built in; load the plugin first:
#   kleg plan examples/quadruped_jump.yaml --plugin build/plugins/libkleg_jump_phase.so
name: quadruped_jump
robot:
  mass: 30.0
  nominal_height: 0.45
  max_normal_force: 1200
  legs:
    - {name: LF, nominal: [0.35, 0.20, -0.45], range: [0.15, 0.10, 0.12]}
    - {name: RF, nominal: [0.35, -0.20, -0.45], range: [0.15, 0.10, 0.12]}
    - {name: LH, nominal: [-0.35, 0.20, -0.45], range: [0.15, 0.10, 0.12]}
    - {name: RH, nominal: [-0.35, -0.20, -0.45], range: [0.15, 0.10, 0.12]}
task:
  start: [0.0, 0.0]
  goal: [0.3, 0.0]
gait:
  dt: 0.02
  phases:
    - {type: stance, duration: 0.4}
    # A free flight of 0.32 s rises about 0.14 m by its middle; 0.15 m makes
    # the robot push off harder than it would on its own.
    - {type: jump, duration: 0.32, apex: 0.15}
    - {type: stance, duration: 0.4}
