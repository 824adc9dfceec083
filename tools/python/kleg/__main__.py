"""python -m kleg sweep SCENARIO --grid key=v1,v2 ... [--dask [ADDRESS]] --out DIR

What ``kleg sweep`` runs (docs/cli.md): kleg.sweep from the shell, with a
progress bar, the table printed and written to DIR/sweep.csv.
"""

from __future__ import annotations

import argparse
import sys


def grid_value(text: str):
    """``0.02`` → 0.02, ``12`` → 12, anything else as written."""
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def parse_grid(items: list[str]) -> dict[str, list]:
    grid: dict[str, list] = {}
    for item in items:
        key, equals, values = item.partition("=")
        if not equals or not key or not values:
            raise ValueError(f"--grid {item}: expected KEY=V1,V2,...")
        grid[key] = [grid_value(v) for v in values.split(",")]
    return grid


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="kleg", description="kleg from Python")
    commands = parser.add_subparsers(dest="command", required=True)
    sweep = commands.add_parser("sweep", help="plan every combination of a grid of overrides")
    sweep.add_argument("scenario")
    sweep.add_argument("--grid", action="append", default=[], metavar="KEY=V1,V2,...")
    sweep.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    sweep.add_argument("--plugin", action="append", default=[], metavar="PATH")
    sweep.add_argument("--solver")
    sweep.add_argument("--dask", nargs="?", const="dask", metavar="ADDRESS")
    sweep.add_argument("--workers", type=int)
    sweep.add_argument("--out", default="kleg_sweep")
    sweep.add_argument("--quiet", action="store_true")
    arguments = parser.parse_args(argv)

    import kleg

    try:
        grid = parse_grid(arguments.grid)
        if not grid:
            raise ValueError("a sweep needs at least one --grid KEY=V1,V2,...")
        scenario = kleg.Scenario.load(arguments.scenario, overrides=arguments.set, plugins=arguments.plugin)
        table = kleg.sweep(scenario, grid, executor=arguments.dask or "process", out=arguments.out,
                           solver=arguments.solver, workers=arguments.workers, progress=not arguments.quiet)
    except (kleg.InputError, kleg.OutputError, ValueError) as e:
        print(f"kleg: sweep: {e}" if isinstance(e, ValueError) and not isinstance(e, kleg.InputError)
              else f"kleg: {e}", file=sys.stderr)
        return 2
    columns = [c for c in table.columns if c not in ("message", "folder")]
    print(table[columns].to_string())
    converged = int((table["status"] == "converged").sum())
    print(f"{converged} of {len(table)} plans converged; wrote {arguments.out}/sweep.csv")
    return 0 if converged == len(table) else 1


if __name__ == "__main__":
    sys.exit(main())
