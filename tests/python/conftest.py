"""What the tests of tests/python share."""

import os

import pytest

import kleg

MPC = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "quadruped_mpc.yaml")


@pytest.fixture(scope="session")
def mpc_start():
    """quadruped_mpc (180 intervals of 0.02 s, 4 legs), its whole plan, the
    plan's start state and the feet down at its start."""
    scenario = kleg.Scenario.load(MPC)
    whole = kleg.plan(scenario)
    state = kleg.BodyState(com=whole.com[0].tolist(), lin_mom=whole.lin_mom[0].tolist())
    stance = {leg: whole.foot[0][leg].tolist() for leg in range(scenario.leg_count) if whole.contact[0][leg]}
    return scenario, whole, state, stance
