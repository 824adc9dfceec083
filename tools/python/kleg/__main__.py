"""python -m kleg sweep SCENARIO --grid KEY=V1,V2 ... [--dask [ADDRESS]] [--workers N] --out DIR

What ``kleg sweep`` runs (docs/cli.md): kleg.sweep from the shell, with a
progress bar, the table printed and written to DIR/sweep.csv.
"""

from __future__ import annotations

import argparse
import re
import sys

#: --dask without an address: a local cluster.
LOCAL_CLUSTER = object()

_INT = re.compile(r"[-+]?[0-9]+")
_FLOAT = re.compile(r"[-+]?(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][-+]?[0-9]+)?")
_QUOTE_CLOSE = {"'": "'", '"': '"'}
_BRACKET_CLOSE = {"[": "]", "{": "}"}


def grid_value(text: str):
    """``0.02`` → 0.02, ``12`` → 12 (the table's numbers); anything else the
    YAML text as written, which the scenario's loader reads."""
    if _INT.fullmatch(text):
        return int(text)
    if _FLOAT.fullmatch(text):
        return float(text)
    return text


def split_values(item: str, values: str) -> list[str]:
    """``0.1,[1,2],{a: 1},'x,y'`` → its YAML flow sequence's entries, split at
    the commas outside brackets, braces and quotes."""
    entries, depth, start, quote = [], [], 0, ""
    for i, c in enumerate(values):
        if quote:
            quote = "" if c == quote else quote
        elif c in _QUOTE_CLOSE:
            quote = c
        elif c in _BRACKET_CLOSE:
            depth.append(_BRACKET_CLOSE[c])
        elif c in "]}":
            if not depth or depth.pop() != c:
                raise ValueError(f"--grid {item}: '{c}' closes nothing")
        elif c == "," and not depth:
            entries.append(values[start:i])
            start = i + 1
    if quote or depth:
        raise ValueError(f"--grid {item}: {'a quote' if quote else repr(depth[-1])} is not closed")
    entries.append(values[start:])
    entries = [entry.strip() for entry in entries]
    if "" in entries:
        raise ValueError(f"--grid {item}: value {entries.index('') + 1} is empty")
    return entries


def parse_grid(items: list[str]) -> dict[str, list]:
    """``KEY=V1,V2,…`` items as a grid: each the body of a YAML flow sequence
    of the key's values (``KEY=[a,b]`` is one value, the list), a key once."""
    grid: dict[str, list] = {}
    for item in items:
        key, equals, values = item.partition("=")
        key = key.strip()
        if not equals or not key or not values.strip():
            raise ValueError(f"--grid {item}: expected KEY=V1,V2,...")
        if key in grid:
            raise ValueError(f"--grid {item}: {key} has a --grid already; give all its values in one")
        grid[key] = [grid_value(v) for v in split_values(item, values)]
    return grid


def positive_count(text: str) -> int:
    """--workers N: a positive whole number."""
    if not re.fullmatch(r"\+?[0-9]+", text) or int(text) < 1:
        raise ValueError(f"--workers {text}: must be a positive whole number (leave the option out for every core)")
    return int(text)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="kleg", description="kleg from Python")
    commands = parser.add_subparsers(dest="command", required=True)
    sweep = commands.add_parser("sweep", help="plan every combination of a grid of overrides")
    sweep.add_argument("scenario")
    sweep.add_argument("--grid", action="append", default=[], metavar="KEY=V1,V2,...")
    sweep.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    sweep.add_argument("--plugin", action="append", default=[], metavar="PATH")
    sweep.add_argument("--solver")
    sweep.add_argument("--dask", nargs="?", const=LOCAL_CLUSTER, metavar="ADDRESS")
    sweep.add_argument("--workers")
    sweep.add_argument("--out", default="kleg_sweep")
    sweep.add_argument("--quiet", action="store_true")
    arguments = parser.parse_args(argv)

    import kleg
    from kleg.sweep import scheduler_address

    try:
        grid = parse_grid(arguments.grid)
        if not grid:
            raise ValueError("a sweep needs at least one --grid KEY=V1,V2,...")
        workers = None if arguments.workers is None else positive_count(arguments.workers)
        executor = ("process" if arguments.dask is None else "dask" if arguments.dask is LOCAL_CLUSTER
                    else scheduler_address(arguments.dask))
    except ValueError as e:
        print(f"kleg: sweep: {e}", file=sys.stderr)
        return 2
    try:
        scenario = kleg.Scenario.load(arguments.scenario, overrides=arguments.set, plugins=arguments.plugin)
    except kleg.InputError as e:
        print(f"kleg: {e}", file=sys.stderr)
        return 2
    try:
        table = kleg.sweep(scenario, grid, executor=executor, out=arguments.out, solver=arguments.solver,
                           workers=workers, progress=not arguments.quiet)
    except (ValueError, kleg.OutputError) as e:  # InputError is a ValueError: a grid value
        print(f"kleg: sweep: {e}", file=sys.stderr)
        return 2
    columns = [c for c in table.columns if c not in ("message", "folder")]
    print(table[columns].to_string())
    failed = table[table["status"] != "converged"]
    for point, row in failed.iterrows():  # the messages the table above leaves out, whole
        if row["message"]:
            print(f"point {point}: {row['status']}: {row['message']}")
    print(f"{len(table) - len(failed)} of {len(table)} plans converged; wrote {arguments.out}/sweep.csv")
    return 0 if failed.empty else 1


if __name__ == "__main__":
    sys.exit(main())
