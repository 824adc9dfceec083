"""kleg.sweep's executors from a user's script: the default thread pool gives
the sequential table and needs no guard; a script that starts processes
outside `if __name__ == "__main__":` is refused with the fix, not crashed."""

import os
import re
import subprocess
import sys
import textwrap

import pandas
import pytest

import kleg

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))
TROT = os.path.join(ROOT, "examples", "quadruped_trot.yaml")
SAME = ["robot.mass", "solver.max_iterations", "status", "iterations", "objective", "max_violation", "message"]
# The kleg under test, for scripts run from another folder (PYTHONPATH may be relative).
ENV = {**os.environ, "PYTHONPATH": os.pathsep.join([os.path.dirname(os.path.dirname(os.path.abspath(kleg.__file__))),
                                                    os.environ.get("PYTHONPATH", "")]), "MPLBACKEND": "Agg"}
GUARD = "a script that calls it must do so under `if __name__ == \"__main__\":` (or use the default thread executor)"


@pytest.mark.parametrize("solver", ["ipopt", "kleg-ipm", "ceres", "nlopt-slsqp"])
def test_the_thread_pool_gives_the_sequential_table(solver):
    """Ipopt solves take turns under its lock; the others run at once."""
    if solver not in kleg.list()["solvers"]:
        pytest.fail(f"{solver} is not built")
    grid = {"robot.mass": [10.0, 11.0, 12.0], "solver.max_iterations": [1, 500]}
    sequential = kleg.sweep(TROT, grid, executor="sequential", solver=solver)
    threads = kleg.sweep(TROT, grid, solver=solver, workers=3)  # the default executor
    pandas.testing.assert_frame_equal(threads[SAME], sequential[SAME])
    assert (sequential["solver.max_iterations"] == 1).sum() == 3


def run_script(tmp_path, body, guarded):
    code = textwrap.dedent(body).strip()
    if guarded:
        code = 'if __name__ == "__main__":\n' + textwrap.indent(code, "    ")
    script = tmp_path / "script.py"
    script.write_text("import kleg\n" + code + "\n")
    return subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=120,
                          cwd=tmp_path, env=ENV)


SWEEP = f"""
table = kleg.sweep({TROT!r}, {{"robot.mass": [10, 12]}}, executor=EXECUTOR, workers=2)
print(table["status"].tolist())
"""


@pytest.mark.parametrize("executor", ["process", "dask"])
def test_a_script_starting_processes_without_the_guard_is_refused(executor, tmp_path):
    run = run_script(tmp_path, SWEEP.replace("EXECUTOR", repr(executor)), guarded=False)
    assert run.returncode != 0
    assert f"RuntimeError: kleg.sweep with executor={executor!r} called at line 2 of " in run.stderr, run.stderr
    assert GUARD in run.stderr
    guarded = run_script(tmp_path, SWEEP.replace("EXECUTOR", repr(executor)), guarded=True)
    assert guarded.returncode == 0, guarded.stderr
    assert guarded.stdout.strip() == "['converged', 'converged']"


def test_a_call_from_a_function_the_script_calls_unguarded_is_refused(tmp_path):
    body = "def main():\n" + textwrap.indent(SWEEP.replace("EXECUTOR", "'process'"), "    ") + "\nmain()"
    run = run_script(tmp_path, body, guarded=False)
    assert run.returncode != 0 and GUARD in run.stderr, run.stderr


def test_a_sweep_while_a_child_imports_the_script_is_refused(tmp_path):
    """What a worker process does with the main script: runs it as __mp_main__."""
    script = tmp_path / "child.py"
    script.write_text(f"import kleg\nkleg.sweep({TROT!r}, {{'robot.mass': [10]}}, executor='sequential')\n")
    run = subprocess.run([sys.executable, "-c", f"import runpy; runpy.run_path({str(script)!r}, "
                                                "run_name='__mp_main__')"],
                         capture_output=True, text=True, timeout=120, cwd=tmp_path, env=ENV)
    assert run.returncode != 0
    assert "kleg.sweep with executor='sequential' started again in a child process: " + GUARD in run.stderr


def test_the_default_thread_executor_needs_no_guard(tmp_path):
    run = run_script(tmp_path, SWEEP.replace(", executor=EXECUTOR", ""), guarded=False)
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == "['converged', 'converged']"


def readme_python_snippet():
    with open(os.path.join(ROOT, "README.md"), encoding="utf-8") as file:
        readme = file.read()
    section = readme.split("\n## Python\n", 1)[1].split("\n## ", 1)[0]
    return re.search(r"```python\n(.*?)```", section, re.S).group(1)


def test_the_readme_snippet_runs_as_a_script(tmp_path):
    """Saved as a file and run from the source tree's root, as written."""
    work = tmp_path / "root"
    work.mkdir()
    os.symlink(os.path.join(ROOT, "examples"), work / "examples")
    script = tmp_path / "snippet.py"
    script.write_text(readme_python_snippet())
    run = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=120, cwd=work,
                         env=ENV)
    assert run.returncode == 0, run.stderr
    assert run.stdout.startswith("converged ")
    table = pandas.read_csv(work / "sweep" / "sweep.csv", index_col="point")
    assert len(table) == 6 and set(table["status"]) == {"converged"}
    assert (work / "com.png").exists() and (work / "out" / "solution.json").exists()


def test_the_readme_snippet_runs_as_a_notebook_cell(tmp_path):
    """A notebook's kernel runs a cell in a __main__ with no file to re-import:
    here the snippet is fed to the interpreter on standard input, whose
    __main__ has no __file__ either."""
    os.symlink(os.path.join(ROOT, "examples"), tmp_path / "examples")
    run = subprocess.run([sys.executable, "-"], input=readme_python_snippet(), capture_output=True, text=True,
                         timeout=120, cwd=tmp_path, env=ENV)
    assert run.returncode == 0, run.stderr
    assert run.stdout.startswith("converged ")
    table = pandas.read_csv(tmp_path / "sweep" / "sweep.csv", index_col="point")
    assert len(table) == 6 and set(table["status"]) == {"converged"}
