"""python3 -m kleg_figures: the same entry as kleg_plot.py."""

import sys

from .cli import main

sys.exit(main())
