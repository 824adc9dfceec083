"""The plotting entry the ``kleg`` command of the installed package gives
its binary (KLEG_PLOT_SCRIPT): kleg/plot/kleg_plot.py, run as if started
itself, once what it needs (the ``plots`` extra) is known to be installed
in this Python."""

import importlib.util
import runpy
import sys
from pathlib import Path

SCRIPT = Path(__file__).resolve().parent / "plot" / "kleg_plot.py"
#: What the plotting package imports beyond the standard library: the plots extra.
MODULES = ("matplotlib", "jsonschema")
#: kleg_plot.py's exit status for "matplotlib is not installed".
EXIT_NO_MATPLOTLIB = 3

if __name__ == "__main__":
    missing = [name for name in MODULES if importlib.util.find_spec(name) is None]
    if missing:
        print(f"kleg: plots skipped: {' and '.join(missing)} {'is' if len(missing) == 1 else 'are'} not "
              f"installed in {sys.executable} (pip install 'kleg[plots]', or pass --no-plots)", file=sys.stderr)
        sys.exit(EXIT_NO_MATPLOTLIB)
    sys.argv[0] = str(SCRIPT)
    sys.path[0] = str(SCRIPT.parent)  # beside the script: the package it imports, if any
    runpy.run_path(str(SCRIPT), run_name="__main__")
