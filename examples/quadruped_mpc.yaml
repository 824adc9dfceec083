# A 30 kg quadruped trots 2 m forward and is shoved sideways by 150 N for
# 0.2 s half-way, a push its planner is not told of. `kleg mpc` replans every
# 0.02 s over a 0.6 s window from the simulated robot's state; the first
# plan replayed open loop under the same push drifts far off its path.
name: quadruped_mpc
robot:
  mass: 30.0
  nominal_height: 0.45
  max_normal_force: 800
  inertia: [0.5, 1.3, 1.6]
  legs:
    - {name: LF, nominal: [0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RF, nominal: [0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: LH, nominal: [-0.35, 0.20, -0.45], range: [0.15, 0.10, 0.10]}
    - {name: RH, nominal: [-0.35, -0.20, -0.45], range: [0.15, 0.10, 0.10]}
task:
  start: [0.0, 0.0]
  goal: [2.0, 0.0]
gait:
  dt: 0.02
  # settle 0.2 + 8 cycles × (0.2 + 0.2) + settle 0.2 = 3.6 s
  pattern: {type: trot, cycles: 8, swing: 0.2, stance: 0.0, settle: 0.2}
simulation:
  pushes: {force: [0.0, 150.0, 0.0], start: 1.6, duration: 0.2}
