# Infeasible on purpose: a 1 s flight between two rests, 2 m to go. In the air
# the CoM falls freely, so landing back within ±0.1 m of its take-off height
# needs a take-off speed near g·T/2 = 4.9 m/s upwards; the 0.2 m of vertical
# reach and 4 × 300 N of leg force (a ≤ 30 m/s² net) give at most
# sqrt(2 · 30 · 0.2) = 3.5 m/s. Solvers must report it as not converged.
name: infeasible_flight
robot:
  mass: 30.0
  nominal_height: 0.45
  max_normal_force: 300
  legs:
    - {name: LF, nominal: [0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RF, nominal: [0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: LH, nominal: [-0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RH, nominal: [-0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
task:
  start: [0.0, 0.0]
  goal: [2.0, 0.0]
  final: {com_xy: true, rest: true}
gait:
  dt: 0.05
  phases:
    - {type: stance, duration: 0.4}
    - {type: flight, duration: 1.0}
    - {type: stance, duration: 0.4}
solver: {name: ipopt, max_iterations: 200, tolerance: 1.0e-6}
