"""kleg_figures: the figures of a kleg plan (CoM, momenta, contact forces,
feet, top and side views over the terrain, an animation, and the problem
layout), one module per family of figures. Run as tools/plot/kleg_plot.py or
`python3 -m kleg_figures` with tools/plot on the path.

Usage
    kleg_plot.py SOLUTION.json --out DIR [--terrain TERRAIN.json] [--scenario SCENARIO.yaml] [--no-animation]
    kleg_plot.py --layout LAYOUT.json --out DIR
    kleg_plot.py SOLUTION.json --layout LAYOUT.json --out DIR     (both at once)
    kleg_plot.py models --out DIR --labels A,B,... SOL_A.json SOL_B.json ...
    kleg_plot.py mpc --out DIR MPC_FOLDER        (mpc.csv and mpc.json of kleg mpc)
    --scenario SCENARIO.yaml: the legs' reach boxes (robot.legs' nominal and
    range) for the side and top views, when solution.json has no `robot`.
    --jobs J draws J figures at a time in forked processes (default: the CPUs,
    at most 4; --jobs 1 draws everything in this process).
    --only NAME,... draws only the figures of these names (the file stems:
    com, momentum, forces, feet, top_view, side_view, orientation, plan, layout).
    --progress prints a line per figure with its seconds and the total in
    place of the paths; --drawn-before COUNT SECONDS adds to that total the
    figures the caller drew (kleg plan's plan.html).

Figures written to DIR (PNG, 1200 x 800 px unless said):
    com.png         CoM x, y, z over time, with the reference when given
    momentum.png    linear and angular momentum per axis, references dashed
    forces.png      contact force per leg: f_z and f_max on the left axis,
                    f_x, f_y and the friction band (|f_x|, |f_y| <= mu f_z)
                    on a right axis of their own scale; the gait diagram
    feet.png        foot x, y, z at the knots, one column per leg, gaps shaded
    top_view.png    terrain (one cell per sample), body path, heading, the
                    bodies that stand apart with their times, foot paths,
                    desired and optimized footholds, gaps and no-go regions,
                    the reach box of the swing foot farthest out of it
    side_view.png   the view at true scale along the reference path (else
                    the CoM path): terrain profile under the path (vertical
                    risers for steps and stairs), CoM, feet, the reach box
                    of the swing foot farthest out of it, and the bodies
                    that stand apart, legs from the hips, with their times
    orientation.png roll, pitch, yaw against (0, 0, reference yaw) and the
                    ground's roll and pitch under the CoM (only with
                    `orientation`)
    plan.gif        animation (960 x 432 px, fonts of 11 px and more) of the
                    side view along the path, as side_view.png, and the top
                    view: feet, legs from the hips, body, CoM and contact
                    forces, with a leg legend and a force scale (skipped with
                    --no-animation or when Pillow is missing)
    models.png      (models form, 1400 x 800 px) CoM and momenta of one
                    scenario under several models, and the objective terms
                    as bars labelled with their values ("none" where a model
                    has no such term), on a log axis when they spread over
                    more than a factor 100
    mpc_tracking.png (mpc form) per tick of the closed loop: the distance of
                    the CoM from the first plan's, and the solve and setup
                    times on a log axis against the tick's deadline
    mpc_top_view.png (mpc form) top view of the first plan, its open-loop
                    replay and the closed loop under the same push; under
                    it a panel with y stretched: the closed loop against
                    the first plan, their largest distance marked
    layout.png      variable blocks, constraint blocks and the Jacobian
                    sparsity pattern (layout mode); the blocks too narrow
                    for a label on their bar named in a side table

SOLUTION.json: the keys of docs/outputs.md (scenario, solver, status, dt, mass,
gravity[3], friction, legs, time[N+1], com/lin_mom/ang_mom[N+1][3],
contact[N][K], force[N][K][3], foot[N][K][3], swing[N+1][K] ([3] in the
air, null in contact), footholds, external_force[N][3]), and optionally
    model             str (point_mass, centroidal, rigid_body)
    orientation       [N+1][3] roll, pitch, yaw of the base per knot [rad]
    objective_terms   {name: number}
    reference         {com, lin_mom, ang_mom: [N+1][3], yaw: [N+1]}, each optional
    max_normal_force  number or null
    robot             {legs: [{nominal: [3], range: [3]}, ...]} (a robot read
                      from its URDF): the legs' reach boxes
    durations, written_durations
                      [phases] optimized and written phase durations [s];
                      with them time[] is the optimized time (steps need
                      not be dt) and the figures are drawn on it
    terrain           {type: str,
                       samples: {x: [nx], y: [ny], height: [ny][nx]},
                       gaps: [[x0, x1], ...],
                       no_go: [{circle: [x, y, r]} | {polygon: [[x, y], ...]}],
                       stones: [{circle: [x, y, r] | polygon: [[x, y], ...],
                                 height}]  (stepping stones only)}
TERRAIN.json holds the same terrain object (bare, or as {"terrain": {...}}) and
takes precedence over the one in SOLUTION.json. Without samples the ground is
drawn from the foothold heights (0 when there are none).

LAYOUT.json:
    {"variables":   [{"name": str, "offset": int, "size": int}, ...],
     "constraints": [{"name": str, "offset": int, "size": int}, ...],
     "jacobian":    {"rows": [int, ...], "cols": [int, ...]},
     "variable_count": int, "constraint_count": int}
Offsets are 0-based indices into the variable vector and the constraint rows;
jacobian holds one (row, col) pair per structural nonzero.

Exit status: 0 written; 2 bad usage or malformed input (one line on stderr
naming the file and the key, nothing written); 3 matplotlib is not installed.
The paths written are printed one per line.
"""
