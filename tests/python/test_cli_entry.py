"""The wheel's kleg command (kleg/_cli.py) as far as it runs without the
wheel: the variables it hands the binary, and the line when the binary is
missing (tests/python/wheel_test.sh runs it installed)."""

import sys

import kleg._cli as cli


def test_the_binary_draws_and_sweeps_with_this_python_unless_told_otherwise():
    env = cli.environment({"PATH": "/bin"})
    assert env["PATH"] == "/bin"
    assert env["KLEG_PYTHON"] == sys.executable and env["KLEG_SWEEP_PYTHON"] == sys.executable
    assert env["KLEG_PLOT_SCRIPT"] == str(cli.PLOT_ENTRY)
    chosen = cli.environment({"KLEG_PYTHON": "/opt/python", "KLEG_PLOT_SCRIPT": "/opt/plot.py"})
    assert chosen["KLEG_PYTHON"] == "/opt/python" and chosen["KLEG_PLOT_SCRIPT"] == "/opt/plot.py"


def test_a_package_without_its_binary_says_so(monkeypatch, tmp_path, capsys):
    monkeypatch.setattr(cli, "BINARY", tmp_path / "bin" / "kleg")
    assert cli.main() == 2
    assert capsys.readouterr().err == (f"kleg: this install of the kleg package has no kleg binary "
                                       f"({tmp_path}/bin/kleg): reinstall it with pip install .\n")
