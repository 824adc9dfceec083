"""The command line: arguments, the figures drawn and their process pool."""

import argparse
import importlib
import os
import sys
import time

from .inputs import (InputError, check_layout, check_solution, load_json, load_mpc, load_simulate,
                     load_terrain_file)
from .output import Writer, import_matplotlib, new_figure
from .scenario import load_scenario_legs


EXIT_BAD_INPUT = 2
EXIT_NO_MATPLOTLIB = 3

# The figures by file stem, in drawing order: (stem, module.function that
# draws it, needs). By name: the modules need numpy, imported once the input
# is valid.
FIGURES = (("com", "timeline.figure_com", "solution"),
           ("momentum", "timeline.figure_momentum", "solution"),
           ("forces", "timeline.figure_forces", "solution"),
           ("feet", "timeline.figure_feet", "solution"),
           ("top_view", "top_view.figure_top_view", "solution"),
           ("side_view", "side_view.figure_side_view", "solution"),
           ("orientation", "orientation.figure_orientation", "solution"),
           ("joints", "joints.figure_joints", "solution"),
           ("plan", "animation.write_animation", "solution"),
           ("layout", "layout.figure_layout", "layout"))
FIGURE_NAMES = tuple(name for name, _, _ in FIGURES)
MAX_JOBS = 4


def drawing_function(qualified):
    """The function named "module.function" in this package."""
    module, name = qualified.rsplit(".", 1)
    return getattr(importlib.import_module(f"{__package__}.{module}"), name)


def run_task(task):
    """Draws one figure; returns the paths written and the seconds it took."""
    figure, data, folder = task
    start = time.perf_counter()
    writer = Writer(folder)
    figure(data, writer)
    return writer.written, time.perf_counter() - start


def warm_up():
    """Loads the fonts once, so that forked workers inherit them."""
    fig = new_figure((1.0, 1.0), 50)
    fig.text(0.5, 0.5, r"warm $f_z$ [N]", fontweight="bold")
    fig.canvas.draw()


def render(tasks, jobs):
    """Runs the tasks, in forked worker processes when jobs > 1; yields
    (paths, seconds) per task as each finishes."""
    import multiprocessing
    jobs = min(jobs, len(tasks))
    if jobs <= 1 or "fork" not in multiprocessing.get_all_start_methods():
        yield from map(run_task, tasks)
        return
    from concurrent.futures import ProcessPoolExecutor, as_completed
    warm_up()
    try:
        pool = ProcessPoolExecutor(max_workers=jobs,
                                   mp_context=multiprocessing.get_context("fork"))
    except OSError:  # no semaphores here (e.g. no /dev/shm): draw in turn
        yield from map(run_task, tasks)
        return
    with pool:
        futures = [pool.submit(run_task, task) for task in tasks]
        for future in as_completed(futures):
            yield future.result()


def default_jobs():
    try:
        cpus = len(os.sched_getaffinity(0))
    except AttributeError:
        cpus = os.cpu_count() or 1
    return max(1, min(MAX_JOBS, cpus))


def figure_list(text, parser):
    names = [name.strip() for name in text.split(",") if name.strip()]
    unknown = [name for name in names if name not in FIGURE_NAMES]
    if unknown or not names:
        parser.error(f"--only: unknown figure '{(unknown or [text])[0]}' "
                     f"(one of: {', '.join(FIGURE_NAMES)})")
    return set(names)


def parse_args(argv):
    parser = argparse.ArgumentParser(
        prog="kleg_plot.py", description="Figures for a kleg plan.")
    parser.add_argument("solution", nargs="?", help="solution.json written by kleg plan")
    parser.add_argument("--out", required=True, help="folder for the figures")
    parser.add_argument("--terrain", help="terrain.json (overrides the solution's terrain)")
    parser.add_argument("--layout", help="layout.json: draw layout.png")
    parser.add_argument("--scenario", help="the plan's scenario file: its legs' reach boxes, "
                                           "drawn in the side and top views")
    parser.add_argument("--no-animation", action="store_true", help="skip plan.gif")
    parser.add_argument("--only", metavar="NAME,...",
                        help="draw only these figures, by file stem: " + ", ".join(FIGURE_NAMES))
    parser.add_argument("--progress", action="store_true",
                        help="a line per figure with its seconds and the total, "
                             "in place of the paths")
    parser.add_argument("--drawn-before", nargs=2, type=float, default=[0, 0.0], metavar=("COUNT", "SECONDS"),
                        help="figures the caller drew and their seconds, counted in --progress's total")
    parser.add_argument("--jobs", type=int, default=default_jobs(),
                        help="figures drawn in parallel (default: CPUs, at most "
                             f"{MAX_JOBS}; 1 draws them in this process)")
    args = parser.parse_args(argv)
    if args.solution is None and args.layout is None:
        parser.error("give SOLUTION.json, --layout LAYOUT.json, or both")
    for option in ("terrain", "scenario"):
        if getattr(args, option) and args.solution is None:
            parser.error(f"--{option} needs SOLUTION.json")
    if args.jobs < 1:
        parser.error("--jobs must be at least 1")
    args.only = figure_list(args.only, parser) if args.only is not None else set(FIGURE_NAMES)
    if args.no_animation:
        args.only.discard("plan")
    return args


def command_parser(command, description, out_help="folder for the figures"):
    """The parser of the `kleg_plot.py COMMAND` forms, with their --out."""
    parser = argparse.ArgumentParser(prog=f"kleg_plot.py {command}", description=description)
    parser.add_argument("--out", required=True, help=out_help)
    return parser


def parse_models_args(argv):
    parser = command_parser(
        "models", "models.png: the plans of one scenario under several models.",
        out_help="folder for models.png")
    parser.add_argument("solutions", nargs="+", metavar="SOLUTION.json")
    parser.add_argument("--labels", required=True,
                        help="comma-separated names of the models, one per solution")
    args = parser.parse_args(argv)
    args.labels = [label.strip() for label in args.labels.split(",")]
    if len(args.labels) != len(args.solutions):
        parser.error(f"--labels names {len(args.labels)} models for "
                     f"{len(args.solutions)} solutions")
    return args


def parse_mpc_args(argv):
    parser = command_parser(
        "mpc", "mpc_tracking.png and mpc_top_view.png from the folder of kleg mpc.")
    parser.add_argument("folder", metavar="MPC_FOLDER", help="holds mpc.csv and mpc.json")
    return parser.parse_args(argv)


def parse_simulate_args(argv):
    parser = command_parser(
        "simulate", "simulate.png from the folder of kleg simulate.")
    parser.add_argument("folder", metavar="SIMULATE_FOLDER", help="holds simulate.csv and simulate.json")
    parser.add_argument("--solution", help="the plan simulated (default: simulate.json's solution)")
    return parser.parse_args(argv)


def prepare_out(folder):
    """Creates the output folder; returns an exit status, or None when done."""
    try:
        import_matplotlib()
    except ImportError:
        print("kleg: plots skipped: matplotlib is not installed "
              "(apt-get install python3-matplotlib)", file=sys.stderr)
        return EXIT_NO_MATPLOTLIB
    try:
        os.makedirs(folder, exist_ok=True)
    except OSError as e:
        print(f"kleg: {folder}: cannot create the output folder: {e.strerror}",
              file=sys.stderr)
        return EXIT_BAD_INPUT
    return None


def load_inputs(load, folder):
    """Reads and checks the inputs (load() raises InputError on bad input),
    then makes the output folder: (inputs, None), else (None, exit status)."""
    try:
        inputs = load()
    except InputError as e:
        print(e, file=sys.stderr)
        return None, EXIT_BAD_INPUT
    return inputs, prepare_out(folder)


def draw_all(folder, load, draw):
    """The `models` and `mpc` forms: draw(inputs, writer) in this process
    once the inputs are read, the paths printed; the exit status."""
    inputs, failed = load_inputs(load, folder)
    if failed is not None:
        return failed
    writer = Writer(folder)
    draw(inputs, writer)
    for path in writer.written:
        print(path)
    return 0


def main_models(argv):
    args = parse_models_args(argv)

    def draw(docs, writer):
        from .models import figure_models
        from .plan import Plan
        figure_models([Plan(doc, doc.get("terrain")) for doc in docs], args.labels, writer)
    return draw_all(args.out, lambda: [check_solution(load_json(path), path)
                                       for path in args.solutions], draw)


def main_mpc(argv):
    args = parse_mpc_args(argv)

    def draw(run, writer):
        from .mpc import figure_mpc_top_view, figure_mpc_tracking
        figure_mpc_tracking(*run, writer)
        figure_mpc_top_view(*run, writer)
    return draw_all(args.out, lambda: load_mpc(args.folder), draw)


def main_simulate(argv):
    args = parse_simulate_args(argv)

    def draw(run, writer):
        from .simulate import figure_simulate
        figure_simulate(*run, writer)
    return draw_all(args.out, lambda: load_simulate(args.folder, args.solution), draw)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["models"]:
        return main_models(argv[1:])
    if argv[:1] == ["mpc"]:
        return main_mpc(argv[1:])
    if argv[:1] == ["simulate"]:
        return main_simulate(argv[1:])
    args = parse_args(argv)

    def load():
        solution = layout = terrain = legs = None
        if args.solution:
            solution = check_solution(load_json(args.solution), args.solution)
            terrain = solution.get("terrain")
            if args.terrain:
                terrain = load_terrain_file(args.terrain)
            if args.scenario:
                legs = load_scenario_legs(args.scenario, solution["legs"])
        if args.layout:
            layout = check_layout(load_json(args.layout), args.layout)
        return solution, terrain, layout, legs
    inputs, failed = load_inputs(load, args.out)
    if failed is not None:
        return failed
    solution, terrain, layout, legs = inputs
    from .plan import Plan
    start = time.perf_counter() - args.drawn_before[1]
    data = {"solution": Plan(solution, terrain, legs) if solution is not None else None,
            "layout": layout}
    tasks = [(drawing_function(figure), data[needs], args.out)
             for name, figure, needs in FIGURES
             if name in args.only and data[needs] is not None]
    count = int(args.drawn_before[0])
    for paths, seconds in render(tasks, args.jobs):
        for path in paths:
            count += 1
            if args.progress:
                print(f"  drew {os.path.basename(path):<16} {seconds:6.2f} s", flush=True)
            else:
                print(path, flush=True)
    if args.progress:
        print(f"figures: {count} drawn in {time.perf_counter() - start:.2f} s", flush=True)
    return 0
