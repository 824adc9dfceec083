"""The ``kleg`` command of the installed package (``pip install .``): the
kleg binary shipped in kleg/bin, run in this process's place, so that its
arguments, exit status and signals are the binary's own. It draws its
figures and runs its sweeps with this Python, whose matplotlib
(``pip install 'kleg[plots]'``) and kleg package it finds. A variable
already set in the environment is kept.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import Mapping

PACKAGE = Path(__file__).resolve().parent
#: The kleg binary of the wheel; it finds the libraries beside the module (RPATH).
BINARY = PACKAGE / "bin" / "kleg"
#: What the binary runs to draw the figures: kleg/plot/kleg_plot.py behind a matplotlib check.
PLOT_ENTRY = PACKAGE / "_plots.py"
#: The viewer page's template, for ``kleg view`` and plan.html.
VIEWER_TEMPLATE = PACKAGE / "share" / "kleg_viewer.html"


def environment(base: Mapping[str, str] = os.environ) -> dict[str, str]:
    """`base` with the variables that point the binary at this install
    (docs/cli.md, environment variables), those it sets already kept."""
    env = dict(base)
    env.setdefault("KLEG_PYTHON", sys.executable)        # figures
    env.setdefault("KLEG_SWEEP_PYTHON", sys.executable)  # kleg sweep: python -m kleg
    env.setdefault("KLEG_PLOT_SCRIPT", str(PLOT_ENTRY))
    if VIEWER_TEMPLATE.is_file():
        env.setdefault("KLEG_VIEWER_TEMPLATE", str(VIEWER_TEMPLATE))
    return env


def main() -> int:
    if not os.access(BINARY, os.X_OK):
        print(f"kleg: this install of the kleg package has no kleg binary ({BINARY}): reinstall it "
              "with pip install .", file=sys.stderr)
        return 2
    sys.stdout.flush()
    try:
        os.execve(BINARY, ["kleg", *sys.argv[1:]], environment())
    except OSError as e:  # execve returns only when it fails
        print(f"kleg: cannot run {BINARY}: {e.strerror}", file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
