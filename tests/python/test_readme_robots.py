"""The README's table of the robots read from their URDF is what
tools/docs/refresh_readme.py makes of the current code: one row per URDF
example, each row (the solve, the verdict, the worst joint of each check,
with its value, limit and time) the row a plan made now gives."""

import os
import pathlib
import re
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools" / "docs"))
import refresh_readme  # noqa: E402


def readme_part(name):
    text = (ROOT / "README.md").read_text()
    found = re.search(rf"<!-- refresh_readme: {name} -->\n(.*?)<!-- /refresh_readme -->", text, re.S)
    assert found, f"README.md has no generated part '{name}'"
    return found.group(1)


def stated_rows():
    """The table's rows by file name."""
    rows = {}
    for line in readme_part("robots").splitlines():
        cell = re.match(r"\| `([^`]+\.yaml)` \|", line)
        if cell:
            rows[cell.group(1)] = line
    return rows


def test_the_table_has_a_row_for_every_urdf_example_and_no_other():
    examples = {os.path.basename(path) for path in refresh_readme.urdf_examples()}
    assert len(examples) >= 6
    assert set(stated_rows()) == examples


@pytest.mark.parametrize("scenario", refresh_readme.urdf_examples())
def test_each_row_is_what_a_plan_gives_now(scenario, tmp_path):
    row, doc = refresh_readme.robot_row(os.environ["KLEG_BINARY"], scenario, str(tmp_path / "out"), ["--no-plots"])
    assert doc["converged"]
    assert stated_rows()[os.path.basename(scenario)] == row


def test_the_verdict_names_each_exceeded_limit():
    checks = {"position": {"exceeded": False, "limit": 1.0}, "velocity": {"exceeded": True, "limit": 7.5},
              "torque": {"exceeded": True, "limit": 80.0}}
    assert refresh_readme.verdict(checks) == "**exceeded: speed, torque**"
    checks["velocity"]["exceeded"] = checks["torque"]["exceeded"] = False
    assert refresh_readme.verdict(checks) == "within limits"


def test_a_position_cell_gives_the_margin_to_the_nearer_bound():
    check = {"joint": "RR_calf_joint", "value": -1.358, "limit": -0.838, "time": 2.38, "exceeded": False}
    assert refresh_readme.check_cell(check, "position") == \
        "RR_calf_joint -1.358 rad, 0.520 from its bound -0.838 (t = 2.38 s)"
    check.update(value=-0.8, exceeded=True)
    assert "0.038 past its bound" in refresh_readme.check_cell(check, "position")
