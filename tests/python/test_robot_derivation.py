"""A URDF robot's mass, CoM and composite inertia as kleg derives them
(docs/robots.md) equal Pinocchio's own computation, done here through its
Python binding and not through kleg's code path."""

import json
import os
import pathlib

import numpy as np
import pinocchio as pin
import pytest

import kleg

# example-robot-data's robots, in the cmeel prefix Pinocchio's binding is installed in.
ROBOTS = pathlib.Path(pin.__file__).parents[4] / "share" / "example-robot-data" / "robots"


def scenario_text(urdf, stand, legs):
    legs_yaml = "\n".join(f"    - {{name: {name}, frame: {frame}}}" for name, frame in legs)
    return (f"robot:\n  urdf: {urdf}\n  stand: {stand}\n  legs:\n{legs_yaml}\n"
            "task: {start: [0, 0], goal: [0.05, 0]}\n"
            "gait: {dt: 0.05, phases: [{type: stance, duration: 0.5}]}\n")


def derived(tmp_path, monkeypatch, urdf, stand, legs):
    """kleg's derivation of the robot, as its cache file holds it."""
    cache = tmp_path / "cache"
    monkeypatch.setenv("XDG_CACHE_HOME", str(cache))
    scenario = tmp_path / "robot.yaml"
    scenario.write_text(scenario_text(urdf, stand, legs))
    loaded = kleg.Scenario.load(str(scenario))
    assert loaded.legs == [name for name, _ in legs]
    files = list((cache / "kleg" / "robots").glob("*.json"))
    assert len(files) == 1
    return json.loads(files[0].read_text())


def pinocchio_reference(urdf, q_legs):
    """m, c_s and I_b about c_s in the base frame, base at the identity."""
    model = pin.buildModelFromUrdf(urdf, pin.JointModelFreeFlyer())
    data = model.createData()
    q = pin.neutral(model)
    for name, angle in q_legs.items():
        q[model.joints[model.getJointId(name)].idx_q] = angle
    mass = sum(inertia.mass for inertia in model.inertias)
    com = pin.centerOfMass(model, data, q)
    M = pin.crba(model, data, q)
    # M's base block is the composite inertia about the base origin in the
    # base frame: move its rotational part to the CoM (parallel axes).
    about_origin = M[3:6, 3:6]
    inertia = about_origin - mass * (com.dot(com) * np.eye(3) - np.outer(com, com))
    return mass, com, inertia


def check(doc, reference):
    mass, com, inertia = reference
    assert doc["mass"] == pytest.approx(mass, rel=1e-12)
    np.testing.assert_allclose(doc["com"], com, rtol=0, atol=1e-12)
    np.testing.assert_allclose(np.array(doc["inertia"]), inertia, rtol=0, atol=1e-10)


def test_go2_from_its_srdf_standing(tmp_path, monkeypatch):
    robots = str(ROBOTS)
    urdf = os.path.join(robots, "go2_description", "urdf", "go2.urdf")
    srdf = os.path.join(robots, "go2_description", "srdf", "go2.srdf")
    legs = [("LF", "FL_foot"), ("RF", "FR_foot"), ("LH", "RL_foot"), ("RH", "RR_foot")]
    doc = derived(tmp_path, monkeypatch, urdf, f"{{srdf: {srdf}, config: standing}}", legs)
    model = pin.buildModelFromUrdf(urdf, pin.JointModelFreeFlyer())
    pin.loadReferenceConfigurations(model, srdf, False)
    standing = model.referenceConfigurations["standing"]
    q_legs = {model.names[j]: standing[model.joints[j].idx_q] for j in range(2, model.njoints)}
    check(doc, pinocchio_reference(urdf, q_legs))


def test_solo12_from_joint_angles(tmp_path, monkeypatch):
    urdf = os.path.join(str(ROBOTS), "solo_description", "robots", "solo12.urdf")
    q_legs = {}
    for side in ("FL", "FR", "HL", "HR"):
        front = side[0] == "F"
        q_legs.update({f"{side}_HAA": 0.0, f"{side}_HFE": 0.8 if front else -0.8, f"{side}_KFE": -1.6 if front else 1.6})
    stand = "{" + ", ".join(f"{name}: {angle}" for name, angle in q_legs.items()) + "}"
    legs = [("LF", "FL_FOOT"), ("RF", "FR_FOOT"), ("LH", "HL_FOOT"), ("RH", "HR_FOOT")]
    doc = derived(tmp_path, monkeypatch, urdf, stand, legs)
    check(doc, pinocchio_reference(urdf, q_legs))


EXAMPLES = pathlib.Path(__file__).parents[2] / "examples"


def test_a_urdf_robots_plan_comes_with_its_joints_as_arrays(tmp_path, monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "cache"))
    scenario = kleg.Scenario.load(str(EXAMPLES / "go2_trot.yaml"))
    assert scenario.legs == ["LF", "RF", "LH", "RH"]
    solution = kleg.plan(scenario)
    assert solution.converged
    assert solution.robot["mass"] == pytest.approx(solution.mass)
    joints = solution.joints
    n = len(solution.time) - 1
    names = joints["names"]
    assert len(names) == 12 and names[:3] == ["FL_hip_joint", "FL_thigh_joint", "FL_calf_joint"]
    for key, rows in (("q", n + 1), ("dq", n + 1), ("ddq", n + 1), ("tau", n)):
        assert isinstance(joints[key], np.ndarray) and joints[key].shape == (rows, 12), key
    assert joints["base"].shape == (n + 1, 7)
    assert np.all(joints["ik_residual"] < 1e-6)
    # every angle within its URDF limits
    assert np.all(joints["q"] >= joints["lower"] - 1e-9) and np.all(joints["q"] <= joints["upper"] + 1e-9)
    # the stance legs hold the body up: each calf joint works against gravity on average
    assert np.mean(np.abs(joints["tau"][:, 2::3])) > 0.5
    saved = solution.save(str(tmp_path / "out"))
    assert any(path.endswith("joints.csv") for path in saved)
    assert hand_written_robot_has_no_joints()


def hand_written_robot_has_no_joints():
    solution = kleg.plan(kleg.Scenario.load(str(EXAMPLES / "quadruped_trot.yaml")))
    return solution.robot is None and solution.joints is None
