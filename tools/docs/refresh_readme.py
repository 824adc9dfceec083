#!/usr/bin/python3
"""Regenerates the measured parts of README.md from the current build.

    /usr/bin/python3 tools/docs/refresh_readme.py [--build build] [--only NAME,...] [--quick]

Every generated part of the README sits between two markers,

    <!-- refresh_readme: NAME -->
    ...
    <!-- /refresh_readme -->

and this script replaces what lies between them; the rest of the README is
left as written. The parts:

  timing    how long the default example takes, solve alone and with figures
  figures   examples/figures/: the default example as `kleg plan` draws it,
            and viewer.png, its plan.html in headless Chromium (node, chromium);
            gap_wide's views; gap_wide and stairs with swings drawn and
            optimized side by side: their side views with the reach box and
            the swing check of their summaries
  robots    the robots read from their URDF: each example's solve and its
            joints against their limits, with the Go2 trot's figures
  compare   the solver comparison table (`kleg compare`)
  speed     the grid-refinement table (`kleg_bench`)

Each table and paragraph names the machine and the date it was measured on,
since timings mean nothing without them. --quick takes fewer repeats and skips
the slow SLSQP solves (for trying the script, not for the README).
"""

import argparse
import json
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from datetime import date

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools", "plot"))
from kleg_figures.joints import CHECK_UNITS  # noqa: E402  (the figures' units for the same checks)
DEFAULT_EXAMPLE = "examples/quadruped_trot.yaml"
MARKER = re.compile(r"(<!-- refresh_readme: (\w+) -->\n)(.*?)(<!-- /refresh_readme -->)", re.S)

# The solver comparison: (label, scenario, overrides).
COMPARISONS = [
    ("quadruped_trot, dt 0.05 (48 intervals)", "examples/quadruped_trot.yaml", ["gait.dt=0.05"]),
    ("biped_walk, dt 0.05", "examples/biped_walk.yaml", ["gait.dt=0.05"]),
    ("hexapod_tripod, dt 0.05", "examples/hexapod_tripod.yaml", ["gait.dt=0.05"]),
    ("quadruped_trot, dt 0.02 (120 intervals)", "examples/quadruped_trot.yaml", []),
    ("step_up (terrain pass)", "examples/step_up.yaml", []),
]


def machine_text():
    """'a 2-core Intel(R) Xeon(R) … with 23 GiB, Debian GNU/Linux 12, on 2026-12-15'."""
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    cpu = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    memory = ""
    try:
        with open("/proc/meminfo") as f:
            kib = int(f.readline().split()[1])
            memory = f" with {round(kib / 2**20)} GiB"
    except (OSError, ValueError, IndexError):
        pass
    system = platform.system()
    try:
        with open("/etc/os-release") as f:
            for line in f:
                if line.startswith("PRETTY_NAME="):
                    system = line.split("=", 1)[1].strip().strip('"')
    except OSError:
        pass
    load = os.getloadavg()[0]
    return (f"a {os.cpu_count()}-core {cpu}{memory}, {system}, Release build, load average {load:.1f}"
            f" when measured, on {date.today().isoformat()}")


def run(command, **kwargs):
    result = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, **kwargs)
    if result.returncode not in (0, 1):
        sys.exit(f"refresh_readme: {' '.join(command)} failed ({result.returncode}): {result.stderr.strip()}")
    return result


def timed(command):
    start = time.perf_counter()
    run(command)
    return time.perf_counter() - start


def part_timing(kleg, repeats):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out")
        bare, full, solve = [], [], []
        for _ in range(repeats):
            bare.append(timed([kleg, "plan", DEFAULT_EXAMPLE, "--out", out, "--no-plots", "--quiet"]))
            with open(os.path.join(out, "solution.json")) as f:
                doc = json.load(f)
            solve.append(doc["solve_seconds"])
        for _ in range(max(1, repeats // 2)):
            full.append(timed([kleg, "plan", DEFAULT_EXAMPLE, "--out", out, "--quiet"]))
        figures = len([n for n in os.listdir(out) if n.endswith((".png", ".gif", ".html"))])
    n = doc["problem"]["intervals"] if "intervals" in doc.get("problem", {}) else len(doc["time"]) - 1
    return (
        f"How long a plan takes: the solve alone takes milliseconds, the figures\n"
        f"seconds. On the default example (`{DEFAULT_EXAMPLE}`, {n} intervals),\n"
        f"medians of {repeats} runs on {machine_text()}: the {doc['solver']} solve took\n"
        f"{statistics.median(solve):.3f} s (`solve_seconds`, {doc['iterations']} iterations), "
        f"`kleg plan --no-plots`\n{statistics.median(bare):.2f} s from start to exit, and `kleg plan` "
        f"with its {figures} figures\n{statistics.median(full):.1f} s.\n"
    )


VIEWER_SHOT = "viewer.png"  # the screenshot of plan.html in examples/figures
GAP_EXAMPLE = "examples/gap_wide.yaml"  # its top and side views show a gap crossed
GAP_VIEWS = ("top_view", "side_view")
ROBOT_SHOWN = "examples/go2_trot.yaml"  # the robot example whose figures the README shows
ROBOT_FIGURES = {"joints": "go2_trot_joints.png", "viewer": "go2_trot_viewer.png"}  # the robots part's own


def screenshot(kleg, page, target, share="0.5"):
    """`page` (a plan.html) as headless Chromium shows it at `share` of the plan."""
    build = os.path.dirname(os.path.dirname(kleg))
    modules = os.path.join(build, "tools", "viewer", "npm", "node_modules")
    run(["node", os.path.join(ROOT, "tools", "viewer", "screenshot.mjs"), page, target, share],
        env={**os.environ, "KLEG_VIEWER_NODE_MODULES": modules})


def part_figures(kleg):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "out")
        run([kleg, "plan", DEFAULT_EXAMPLE, "--out", out, "--quiet"])
        target = os.path.join(ROOT, "examples", "figures")
        os.makedirs(target, exist_ok=True)
        for name in os.listdir(target):
            if name.endswith((".png", ".gif")) and name not in ROBOT_FIGURES.values():
                os.remove(os.path.join(target, name))
        drawn = sorted(n for n in os.listdir(out) if n.endswith((".png", ".gif")))
        for name in drawn:
            shutil.copyfile(os.path.join(out, name), os.path.join(target, name))
        # plan.html as headless Chromium shows it, halfway through the plan.
        screenshot(kleg, os.path.join(out, "plan.html"), os.path.join(target, VIEWER_SHOT))
        drawn.append(VIEWER_SHOT)
        gap_out = os.path.join(tmp, "gap")
        run([kleg, "plan", GAP_EXAMPLE, "--out", gap_out, "--quiet", "--plots", ",".join(GAP_VIEWS)])
        gap_drawn = []
        for view in GAP_VIEWS:
            name = f"gap_wide_{view}.png"
            shutil.copyfile(os.path.join(gap_out, view + ".png"), os.path.join(target, name))
            gap_drawn.append(name)
    captions = {
        "forces.png": "contact forces and gait diagram",
        "top_view.png": "top view: CoM path, desired and optimized footholds",
        "com.png": "CoM",
        "momentum.png": "momenta with their references",
        "feet.png": "foot positions per leg",
        "side_view.png": "side view",
        "plan.gif": "the plan animated",
        "layout.png": "variable layout and Jacobian sparsity",
        VIEWER_SHOT: "plan.html, the plan in 3D in the browser",
    }
    order = [n for n in captions if n in drawn] + [n for n in drawn if n not in captions]
    lines = [f"The default example as `kleg plan` draws it (`examples/figures/`, drawn on {date.today().isoformat()}):", ""]
    lines += [f"![{captions.get(n, os.path.splitext(n)[0])}](examples/figures/{n})" for n in order]
    lines += ["", f"`{os.path.basename(GAP_EXAMPLE)}`, a flying trot over a 45 cm gap (the hatched band):", ""]
    lines += [f"![gap_wide.yaml, {n[len('gap_wide_'):-len('.png')].replace('_', ' ')}](examples/figures/{n})"
              for n in gap_drawn]
    return "\n".join(lines) + "\n\n" + part_swings(kleg)


SWING_EXAMPLES = ("examples/gap_wide.yaml", "examples/stairs.yaml")  # drawn and optimized swings side by side
SWING_MODES = ("drawn", "optimized")
SWING_CHECK = re.compile(r"swing feet \((?P<mode>\w+)\), (?P<knots>\d+) knots: (?P<check>.*)")


def swing_figure(scenario, mode):
    """The swings part's image of one scenario and mode, in examples/figures."""
    return f"{os.path.splitext(os.path.basename(scenario))[0]}_side_view_{mode}.png"


def swing_plan(kleg, scenario, mode, out):
    """`kleg plan` with robot.swing = mode; Ipopt's plan where kleg-ipm's
    does not converge. The summary's swing check and the solver."""
    for solver in ([], ["--solver", "ipopt"]):
        result = run([kleg, "plan", scenario, "--set", f"robot.swing={mode}", "--out", out, "--quiet",
                      "--no-plots", *solver])
        if result.returncode == 0:
            break
    with open(os.path.join(out, "summary.txt")) as f:
        check = SWING_CHECK.search(f.read())
    if check is None:
        sys.exit(f"refresh_readme: {out}/summary.txt has no swing check line")
    with open(os.path.join(out, "solution.json")) as f:
        solution = json.load(f)
    return check, solution["solver"], solution["status"]


def part_swings(kleg):
    """gap_wide and stairs, side views with the reach box, drawn and
    optimized side by side, the swing check of each summary under it."""
    target = os.path.join(ROOT, "examples", "figures")
    plot = os.path.join(ROOT, "tools", "plot", "kleg_plot.py")
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for scenario in SWING_EXAMPLES:
            stem = os.path.splitext(os.path.basename(scenario))[0]
            images, notes = [], []
            for mode in SWING_MODES:
                out = os.path.join(tmp, f"{stem}_{mode}")
                check, solver, status = swing_plan(kleg, scenario, mode, out)
                run([sys.executable, plot, os.path.join(out, "solution.json"), "--scenario", scenario,
                     "--out", out, "--only", "side_view", "--jobs", "1"])
                name = swing_figure(scenario, mode)
                shutil.copyfile(os.path.join(out, "side_view.png"), os.path.join(target, name))
                images.append(f"![{stem}.yaml, side view, robot.swing: {mode}](examples/figures/{name})")
                notes.append(f"`{mode}` ({solver}, {status}), {check['knots']} swing knots: {check['check']}")
            rows.append((stem, images, notes))
    lines = [f"Swing feet drawn after the solve (`robot.swing: drawn`, left) and optimized in the model "
             f"(`optimized`, right): the side view with the reach box (dashed) of the swing foot farthest "
             f"out of it (×), at that knot; under each, the swing check of its `summary.txt` (drawn on "
             f"{date.today().isoformat()}):", ""]
    for stem, images, notes in rows:
        lines += [f"| `{stem}.yaml`, drawn | `{stem}.yaml`, optimized |", "|---|---|",
                  "| " + " | ".join(images) + " |", "| " + " | ".join(notes) + " |", ""]
    return "\n".join(lines)


def urdf_examples():
    """The examples that read their robot from a URDF (`urdf:` under `robot:`), by name."""
    found = []
    for name in sorted(os.listdir(os.path.join(ROOT, "examples"))):
        if name.endswith(".yaml"):
            with open(os.path.join(ROOT, "examples", name)) as f:
                if "\n  urdf:" in f.read():
                    found.append("examples/" + name)
    return found


def check_cell(check, what):
    """One joint check as the README states it: the joint, its worst value
    and the limit, and when; the margin for a position."""
    if not check:
        return "–"
    unit = CHECK_UNITS[what]
    when = f"t = {check['time']:.2f} s"
    if what == "position":
        past = "past" if check["exceeded"] else "from"
        return (f"{check['joint']} {check['value']:.3f} {unit}, {abs(check['value'] - check['limit']):.3f} {past} "
                f"its bound {check['limit']:.3f} ({when})")
    verb = "**over**" if check["exceeded"] else "of"
    return f"{check['joint']} {abs(check['value']):.3g} {verb} {check['limit']:.3g} {unit} ({when})"


def verdict(checks):
    """'within limits', or the limits exceeded."""
    over = [what for what in ("position", "velocity", "torque") if checks.get(what) and checks[what]["exceeded"]]
    if over:
        return "**exceeded: " + ", ".join("speed" if what == "velocity" else what for what in over) + "**"
    return "within limits"


def limits_no_motor_has(checks):
    """Whether the URDF gives limits no motor has (example-robot-data's
    Solo-12 and Bolt: 1000 rad/s and 1000 N m), so that its check says little."""
    return any(checks.get(what) and checks[what]["limit"] >= 1000 for what in ("velocity", "torque"))


def robot_row(kleg, scenario, out, plots):
    """The README's row of a URDF example, planned into `out` (with `plots`,
    e.g. ["--plots", "joints"], or ["--no-plots"]), and its solution."""
    run([kleg, "plan", scenario, "--out", out, "--quiet"] + plots)
    with open(os.path.join(out, "solution.json")) as f:
        doc = json.load(f)
    robot, checks = doc["robot"], doc["joints"]["checks"]
    urdf = "/".join(robot["urdf"].split("/")[-3:])
    row = (f"| `{os.path.basename(scenario)}` | `{urdf}` | {robot['mass']:.2f} | {doc['model']} | "
           f"{doc['solver']}: {doc['status']}, {doc['iterations']} iterations | {verdict(checks)} | "
           f"{check_cell(checks.get('position'), 'position')} | {check_cell(checks.get('velocity'), 'velocity')} | "
           f"{check_cell(checks.get('torque'), 'torque')} |")
    return row, doc


def part_robots(kleg):
    rows, placeholders = [], []
    target = os.path.join(ROOT, "examples", "figures")
    os.makedirs(target, exist_ok=True)
    with tempfile.TemporaryDirectory() as tmp:
        for scenario in urdf_examples():
            out = os.path.join(tmp, os.path.splitext(os.path.basename(scenario))[0])
            shown = scenario == ROBOT_SHOWN
            row, doc = robot_row(kleg, scenario, out, ["--plots", "joints,view"] if shown else ["--no-plots"])
            rows.append(row)
            if limits_no_motor_has(doc["joints"]["checks"]):
                placeholders.append(f"`{os.path.basename(scenario)}`")
            if shown:
                shutil.copyfile(os.path.join(out, "joints.png"), os.path.join(target, ROBOT_FIGURES["joints"]))
                screenshot(kleg, os.path.join(out, "plan.html"), os.path.join(target, ROBOT_FIGURES["viewer"]), "0.4")
    head = [
        f"Each robot example as `kleg plan` plans it, its joints checked against the URDF's limits "
        f"(planned on {machine_text()}):",
        "",
        "| file | URDF | mass [kg] | model | solve | joints | closest to a position bound [rad] | fastest joint | "
        "largest torque |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    tail = []
    if placeholders:
        tail += ["", f"The URDFs of {' and '.join(placeholders)} give speed and effort limits of 1000, which no "
                 f"motor has: placeholders, so their joint check tells little."]
    shown = os.path.basename(ROBOT_SHOWN)
    tail += ["", f"`{shown}`'s joints against their limits (`joints.png`) and its `plan.html`, the Go2 drawn "
             f"from its URDF's meshes and posed by the joint plan:", "",
             f"![{shown}, joints.png](examples/figures/{ROBOT_FIGURES['joints']})",
             f"![{shown}, plan.html](examples/figures/{ROBOT_FIGURES['viewer']})"]
    return "\n".join(head + rows + tail) + "\n"


def number(value, digits):
    return "–" if value is None else f"{value:.{digits}g}"


def part_compare(kleg, quick):
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for label, scenario, overrides in COMPARISONS:
            out = os.path.join(tmp, "compare")
            solvers = "ipopt,kleg-ipm,ceres" if quick else "ipopt,kleg-ipm,nlopt-slsqp,ceres"
            command = [kleg, "compare", scenario, "--solvers", solvers, "--out", out]
            for item in overrides:
                command += ["--set", item]
            if "step_up" in scenario:
                command[4] = "ipopt,kleg-ipm,ceres"  # the pass's problem is far beyond SLSQP's size limit
            run(command)
            with open(os.path.join(out, "compare.json")) as f:
                records = json.load(f)
            for k, r in enumerate(records):
                status = r["status"]
                if status == "refused" and r.get("message"):
                    # "NLopt SLSQP: the problem is too large … (2001 variables, …)" → the reason alone
                    status += ": " + r["message"].split(": ", 1)[-1].split(" (")[0]
                rows.append(
                    "| {} | {} | {} | {} | {:.3g} | {} | {} | {} |".format(
                        label if k == 0 else "", r["solver"], status, r["iterations"] or "–", r["solve_seconds"],
                        "–" if r["objective"] is None else f"{r['objective']:.10g}",
                        "–" if r["max_violation"] is None else f"{r['max_violation']:.1e}",
                        "–" if r["resimulation_error"] is None else f"{r['resimulation_error']:.1e}",
                    )
                )
    head = [
        f"Measured with `kleg compare` on {machine_text()} (tolerance 1e-6):",
        "",
        "| scenario | solver | status | iterations | seconds | objective | max violation | re-sim error |",
        "|---|---|---|---|---|---|---|---|",
    ]
    return "\n".join(head + rows) + "\n"


def bench_rows(output):
    """The rows and the per-solver exponents of one kleg_bench run."""
    rows, slopes = [], {}
    for line in output.splitlines():
        cells = line.split()
        if len(cells) == 12 and re.fullmatch(r"[0-9.]+", cells[0]):
            keys = ["dt", "knots", "variables", "constraints", "solver", "iterations", "solve", "cpu",
                    "per_iteration", "share", "per_knot", "status"]
            rows.append(dict(zip(keys, cells)))
        found = re.search(r"^(\S+): solve time grows as knots\^([0-9.]+)", line)
        if found:
            slopes[found.group(1)] = found.group(2)
    return rows, slopes


def part_speed(bench, repeats):
    rows, slopes = bench_rows(run([bench, "--repeats", str(repeats)]).stdout)
    wave, _ = bench_rows(
        run([bench, os.path.join(ROOT, "examples", "octopod_alternating.yaml"), "--repeats", str(repeats),
             "--dt", "0.02", "--set", "gait.pattern.type=wave"]).stdout)
    head = [
        f"Medians of {repeats} solves on {machine_text()}, the grids and the solvers taking turns:",
        "",
        "| dt | knots | variables | constraints | solver | iterations | solve [ms] | CPU [ms] | per iteration [ms] | own evaluations [%] |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    lines = [
        f"| {r['dt']} | {r['knots']} | {r['variables']} | {r['constraints']} | {r['solver']} | {r['iterations']} | "
        f"{1000 * float(r['solve']):.1f} | {1000 * float(r['cpu']):.1f} | {float(r['per_iteration']):.2f} | {r['share']} |"
        for r in rows
    ]
    tail = []
    if slopes:
        fits = ", ".join(f"{name} p = {p}" for name, p in slopes.items())
        tail += ["", f"A least-squares fit solve ∝ knots^p over the grid gives {fits}."]
    if wave:
        each = ", ".join(
            f"{r['solver']} {1000 * float(r['solve']):.1f} ms ({r['iterations']} iterations)" for r in wave)
        tail += ["", f"The octopod wave (`octopod_alternating.yaml` with `gait.pattern.type=wave`, dt 0.02, "
                 f"{wave[0]['knots']} knots, {wave[0]['variables']} variables): {each}."]
    return "\n".join(head + lines + tail) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", default="build", help="the build folder (default: build)")
    parser.add_argument("--only", default="", help="comma-separated parts to refresh (default: all)")
    parser.add_argument("--quick", action="store_true", help="fewer repeats, no SLSQP")
    args = parser.parse_args()
    kleg = os.path.join(ROOT, args.build, "bin", "kleg")
    bench = os.path.join(ROOT, args.build, "bin", "kleg_bench")
    for tool in (kleg, bench):
        if not os.access(tool, os.X_OK):
            sys.exit(f"refresh_readme: {tool} is missing; build first")
    repeats = 3 if args.quick else 11
    makers = {
        "timing": lambda: part_timing(kleg, repeats),
        "figures": lambda: part_figures(kleg),
        "robots": lambda: part_robots(kleg),
        "compare": lambda: part_compare(kleg, args.quick),
        "speed": lambda: part_speed(bench, repeats),
    }
    wanted = [p for p in args.only.split(",") if p] or list(makers)
    unknown = [p for p in wanted if p not in makers]
    if unknown:
        sys.exit(f"refresh_readme: unknown part {unknown[0]} (one of {', '.join(makers)})")

    path = os.path.join(ROOT, "README.md")
    with open(path) as f:
        text = f.read()
    present = {m.group(2) for m in MARKER.finditer(text)}
    missing = [p for p in wanted if p not in present]
    if missing:
        sys.exit(f"refresh_readme: README.md has no '<!-- refresh_readme: {missing[0]} -->' part")
    made = {}
    for part in wanted:
        print(f"refresh_readme: {part} ...", flush=True)
        made[part] = makers[part]()
    text = MARKER.sub(lambda m: m.group(1) + made.get(m.group(2), m.group(3)) + m.group(4), text)
    with open(path, "w") as f:
        f.write(text)
    print(f"refresh_readme: wrote {', '.join(wanted)} into README.md")


if __name__ == "__main__":
    main()
