#!/usr/bin/env python3
"""The figures of a kleg plan: the entry of the package kleg_figures beside
this file (its docstring has the usage, the figures and the input files)."""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from kleg_figures.cli import main  # noqa: E402  (after the path is set)

if __name__ == "__main__":
    sys.exit(main())
