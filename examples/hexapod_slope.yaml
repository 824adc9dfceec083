# A 12 kg hexapod climbs a 10 % incline with the tripod gait as a rigid body:
# the body may pitch with the ground its feet stand on. The terrain pass
# plans the body path and the footholds on the incline. 2.0 s at dt 0.02.
name: hexapod_slope
model: rigid_body
robot:
  mass: 12.0
  nominal_height: 0.2
  inertia: [0.14, 0.26, 0.38]      # body frame, about the CoM [kg m²]
  legs:
    - {name: L1, nominal: [0.25, 0.18, -0.2], range: [0.08, 0.06, 0.06]}
    - {name: R1, nominal: [0.25, -0.18, -0.2], range: [0.08, 0.06, 0.06]}
    - {name: L2, nominal: [0.0, 0.22, -0.2], range: [0.08, 0.06, 0.06]}
    - {name: R2, nominal: [0.0, -0.22, -0.2], range: [0.08, 0.06, 0.06]}
    - {name: L3, nominal: [-0.25, 0.18, -0.2], range: [0.08, 0.06, 0.06]}
    - {name: R3, nominal: [-0.25, -0.18, -0.2], range: [0.08, 0.06, 0.06]}
environment:
  friction: 0.7
  terrain: {type: slope, x: 0.1, grade: 0.1}
task:
  start: [0.0, 0.0]
  goal: [0.6, 0.0]
gait:
  dt: 0.02
  pattern: {type: tripod, cycles: 4, swing: 0.2, stance: 0.0, settle: 0.2}
planner: {enabled: true, planner: RRTConnect, time_limit: 1.0, seed: 1}
