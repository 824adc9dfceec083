"""The type stubs of kleg._core (tools/python/kleg/_core.pyi), generated from
the built module by nanobind's stubgen.

    python tools/python/stubs.py [--build build]           rewrites the stubs
    python tools/python/stubs.py [--build build] --check   exit 1 with a diff when they differ

Run with the Python the module was built for (.venv/bin/python); ctest runs
--check as the test python_stubs.
"""

import argparse
import difflib
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
STUBS = os.path.join(HERE, "kleg", "_core.pyi")


def generated(python_path: str) -> str:
    """The stubs stubgen writes for the module found on `python_path`."""
    with tempfile.TemporaryDirectory() as folder:
        out = os.path.join(folder, "_core.pyi")
        subprocess.run([sys.executable, "-m", "nanobind.stubgen", "-q", "-i", python_path, "-m", "kleg._core",
                        "-o", out], check=True)
        with open(out, encoding="utf-8") as f:
            return f.read()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default=os.path.join(HERE, "..", "..", "build"), help="the build folder")
    parser.add_argument("--check", action="store_true", help="compare instead of rewriting")
    arguments = parser.parse_args()
    text = generated(os.path.join(os.path.abspath(arguments.build), "python"))
    with open(STUBS, encoding="utf-8") as f:
        checked_in = f.read()
    if not arguments.check:
        if text != checked_in:
            with open(STUBS, "w", encoding="utf-8") as f:
                f.write(text)
        return 0
    if text == checked_in:
        return 0
    sys.stdout.writelines(difflib.unified_diff(checked_in.splitlines(True), text.splitlines(True),
                                               "tools/python/kleg/_core.pyi (checked in)", "stubgen of the build"))
    print("stubs: tools/python/kleg/_core.pyi differs from the built module's; "
          "regenerate it with python tools/python/stubs.py", file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())
