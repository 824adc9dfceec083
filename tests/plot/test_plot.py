"""Tests for the plotting package tools/plot/kleg_figures and its entry
tools/plot/kleg_plot.py.

Synthetic plans are built from the discrete centroidal dynamics of
docs/model.md (explicit Euler, the torque (S - c) x F), so that the figures see
physically shaped data: a quadruped trot over a heightmap with a gap and
no-go regions, and a one-legged hop with flight phases and no optional keys.

Run: /usr/bin/python3 -m unittest discover -s tests/plot -v
"""

import json
import math
import os
import re
import struct
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
PLOT_DIR = os.path.join(HERE, "..", "..", "tools", "plot")
SCRIPT = os.path.join(PLOT_DIR, "kleg_plot.py")
PYTHON = sys.executable
EXAMPLES = os.path.join(HERE, "..", "..", "examples")
KLEG = os.environ.get("KLEG_BINARY") or os.path.join(HERE, "..", "..", "build", "bin", "kleg")

FIGURES = ("com.png", "momentum.png", "forces.png", "feet.png",
           "top_view.png", "side_view.png")
WIDTH, HEIGHT = 1200, 800
GRAVITY = 9.81


# ---- synthetic plans -------------------------------------------------------

def min_jerk(tau):
    tau = np.clip(tau, 0.0, 1.0)
    return 10 * tau**3 - 15 * tau**4 + 6 * tau**5


def contact_schedule(phases, k, dt):
    """phases: list of (duration, set of legs in contact) -> [N][K] bools."""
    rows = []
    for duration, legs in phases:
        for _ in range(int(round(duration / dt))):
            rows.append([leg in legs for leg in range(k)])
    return np.array(rows, bool)


def runs(mask):
    padded = np.concatenate(([False], mask, [False]))
    edges = np.flatnonzero(padded[1:] != padded[:-1])
    return list(zip(edges[0::2], edges[1::2] - 1))


def integrate(com0, lin_mom, contact, footholds_at, mass, dt, share=None):
    """Given l at every knot, integrate (5) for c, get the forces from (6)
    (split over the legs in contact, by share if given) and k from (7)."""
    n, k = contact.shape
    g = np.array([0.0, 0.0, -GRAVITY])
    com = np.zeros((n + 1, 3))
    com[0] = com0
    for i in range(n):
        com[i + 1] = com[i] + dt / mass * lin_mom[i]
    force = np.zeros((n, k, 3))
    ang = np.zeros((n + 1, 3))
    for i in range(n):
        total = (lin_mom[i + 1] - lin_mom[i]) / dt - mass * g
        legs = np.flatnonzero(contact[i])
        weights = np.ones(len(legs)) if share is None else share(i, legs)
        torque = np.zeros(3)
        for leg, w in zip(legs, weights / weights.sum()):
            force[i, leg] = w * total
            torque += np.cross(footholds_at(i, leg) - com[i], force[i, leg])
        ang[i + 1] = ang[i] + dt * torque
    return com, force, ang


def swing_path(p0, p1, s, clearance):
    p = p0 + (p1 - p0) * min_jerk(s)
    p[2] += clearance * math.sin(math.pi * s)
    return p


def feet_array(contact, holds, dt, clearance):
    """Foothold in stance; a smooth arc between footholds in swing."""
    n, k = contact.shape
    foot = np.zeros((n, k, 3))
    for leg in range(k):
        mine = [h for h in holds if h["leg"] == leg]
        for i in range(n):
            before = [h for h in mine if h["first_interval"] <= i]
            after = [h for h in mine if h["first_interval"] > i]
            cur = before[-1] if before else after[0]
            if contact[i, leg] or not after or not before:
                foot[i, leg] = cur["position"]
                continue
            nxt = after[0]
            a, b = cur["last_interval"] + 1, nxt["first_interval"]
            s = (i - a + 0.5) / (b - a)
            foot[i, leg] = swing_path(np.array(cur["position"]),
                                      np.array(nxt["position"]), s, clearance)
    return foot


def terrain_grid(xs, ys, height, allowed):
    """A terrain object on the 80 x 50 grid solution.json has."""
    return {"x": xs.tolist(), "y": ys.tolist(), "height": height.tolist(), "foothold_allowed": allowed.tolist()}


def terrain_block():
    xs = np.linspace(-0.7, 1.7, 80)
    ys = np.linspace(-0.6, 0.9, 50)
    X, Y = np.meshgrid(xs, ys)
    step = 0.06 / (1 + np.exp(-(X - 0.62) / 0.02))
    bumps = 0.012 * np.sin(4.0 * X) * np.cos(5.0 * Y)
    return {
        "type": "heightmap",
        "samples": terrain_grid(xs, ys, step + bumps, ~((X >= 0.30) & (X <= 0.36))),
        "gaps": [[0.30, 0.36]],
        "no_go": [{"circle": [0.55, 0.55, 0.13]},
                  {"polygon": [[1.05, -0.55], [1.35, -0.45], [1.25, -0.25],
                               [1.0, -0.3]]}],
    }


def flat_terrain(com):
    """Level ground around a CoM path, as kleg writes it for flat terrain."""
    xs = np.linspace(com[:, 0].min() - 0.5, com[:, 0].max() + 0.5, 80)
    ys = np.linspace(com[:, 1].min() - 0.5, com[:, 1].max() + 0.5, 50)
    return {"type": "flat", "samples": terrain_grid(xs, ys, np.zeros((50, 80)), np.ones((50, 80), bool)),
            "gaps": [], "no_go": []}


def height_at(terrain, x, y):
    s = terrain["samples"]
    xs, ys, h = np.array(s["x"]), np.array(s["y"]), np.array(s["height"])
    i = np.clip(np.searchsorted(xs, x) - 1, 0, len(xs) - 2)
    j = np.clip(np.searchsorted(ys, y) - 1, 0, len(ys) - 2)
    fx = (x - xs[i]) / (xs[i + 1] - xs[i])
    fy = (y - ys[j]) / (ys[j + 1] - ys[j])
    return float((1 - fy) * ((1 - fx) * h[j, i] + fx * h[j, i + 1])
                 + fy * ((1 - fx) * h[j + 1, i] + fx * h[j + 1, i + 1]))


def swing_of(foot, contact):
    """`swing` as kleg writes it: the foot of each leg in the air at each
    knot (knot N as the last interval), None in contact."""
    rows = [min(i, len(contact) - 1) for i in range(len(contact) + 1)]
    return [[None if contact[r][leg] else list(map(float, foot[r][leg])) for leg in range(contact.shape[1])]
            for r in rows]


def base_solution(name, legs, dt, mass, t, com, lin, ang, contact, force, foot,
                  holds):
    n = contact.shape[0]
    return {
        "scenario": name, "solver": "ipopt", "status": "converged",
        "iterations": 42, "solve_seconds": 0.12, "setup_seconds": 0.01,
        "objective": 1.0, "max_violation": 1e-9,
        "objective_terms": {"lin_mom": 0.5, "ang_mom": 0.2, "force": 0.2,
                            "foothold": 0.1},
        "dt": dt, "mass": mass, "gravity": [0.0, 0.0, -GRAVITY],
        "friction": 0.7, "legs": legs,
        "time": t.tolist(), "com": com.tolist(), "lin_mom": lin.tolist(),
        "ang_mom": ang.tolist(), "contact": contact.tolist(),
        "force": force.tolist(), "foot": foot.tolist(), "footholds": holds,
        "external_force": np.zeros((n, 3)).tolist(),
        "swing": swing_of(foot, contact),
        # The rest of what solution.schema.json requires.
        "model": "centroidal", "converged": True, "message": "Ipopt: optimal solution found",
        "violations": [], "resimulation_error": 1e-9, "max_normal_force": None,
        "problem": {"variables": 1, "constraints": 1, "jacobian_nonzeros": 1, "hessian_nonzeros": 1},
        "reference": {"com": com.tolist(), "lin_mom": lin.tolist(), "ang_mom": np.zeros((n + 1, 3)).tolist(),
                      "yaw": [0.0] * (n + 1)},
        "terrain": flat_terrain(np.asarray(com)),
    }


QUADRUPED = (["LF", "RF", "LH", "RH"],
             [[0.35, 0.2, -0.45], [0.35, -0.2, -0.45],
              [-0.35, 0.2, -0.45], [-0.35, -0.2, -0.45]])
HEXAPOD = (["L1", "R1", "L2", "R2", "L3", "R3"],
           [[0.3, 0.22, -0.45], [0.3, -0.22, -0.45], [0.0, 0.28, -0.45],
            [0.0, -0.28, -0.45], [-0.3, 0.22, -0.45], [-0.3, -0.22, -0.45]])


def make_trot(n_target=40, with_terrain=True, robot=QUADRUPED):
    """Alternating gait (the trot for four legs, the tripod for six) from
    (0, 0) to (1, 0.25) over a step, N = n_target."""
    legs, nominal = robot[0], np.array(robot[1])
    k = len(legs)
    group_a = {leg for leg in range(k) if (leg // 2 + leg % 2) % 2 == 0}
    group_b = set(range(k)) - group_a
    mass, height = 30.0, 0.45
    settle, swing, stance = 0.2, 0.3, 0.1
    cycle_time = 2 * (swing + stance)
    cycles = max(1, round((n_target * 0.05 - 2 * settle) / cycle_time))
    total = 2 * settle + cycles * cycle_time
    dt = total / n_target
    every = set(range(k))
    phases = [(settle, every)]
    for _ in range(cycles):
        phases += [(swing, group_a), (stance, every),
                   (swing, group_b), (stance, every)]
    phases.append((settle, every))
    contact = contact_schedule(phases, k, dt)
    n = contact.shape[0]
    t = dt * np.arange(n + 1)
    terrain = terrain_block() if with_terrain else None
    h = (lambda x, y: height_at(terrain, x, y)) if terrain else (lambda x, y: 0.0)
    start, goal = np.array([0.0, 0.0]), np.array([1.0, 0.25])
    yaw = math.atan2(*(goal - start)[::-1])
    rot = np.array([[math.cos(yaw), -math.sin(yaw), 0],
                    [math.sin(yaw), math.cos(yaw), 0], [0, 0, 1]])
    s = min_jerk(t / total)
    ref_xy = start + np.outer(s, goal - start)
    ref_z = np.array([h(x, y) for x, y in ref_xy]) + height
    ref_com = np.column_stack([ref_xy, ref_z])
    lin_ref = np.zeros((n + 1, 3))
    lin_ref[:-1] = mass * np.diff(ref_com, axis=0) / dt
    holds = []
    for leg in range(k):
        for a, b in runs(contact[:, leg]):
            tm = (a + b + 1) * dt / 2
            c = ref_com[min(n, int(round(tm / dt)))]
            desired = c + rot @ nominal[leg]
            desired[2] = h(desired[0], desired[1])
            pos = desired + np.array([0.025 * math.sin(3 * a + leg),
                                      0.02 * math.cos(2 * a + leg), 0.0])
            pos[2] = h(pos[0], pos[1])
            holds.append({"leg": leg, "first_interval": int(a),
                          "last_interval": int(b), "position": pos.tolist(),
                          "desired": desired.tolist()})
    at = {(hd["leg"], i): np.array(hd["position"]) for hd in holds
          for i in range(hd["first_interval"], hd["last_interval"] + 1)}
    wobble = np.sin(np.pi * t / total) ** 2
    lin = lin_ref + np.column_stack([0.6 * wobble, -0.8 * wobble,
                                     0.3 * np.sin(4 * np.pi * t / total)])
    lin[0] = lin[-1] = 0.0
    com, force, ang = integrate(ref_com[0], lin, contact,
                                lambda i, leg: at[(leg, i)], mass, dt,
                                share=lambda i, legs: 1.0 + 0.15 * np.cos(legs + i / 3))
    foot = feet_array(contact, holds, dt, clearance=0.08)
    name = "quadruped_trot" if k == 4 else f"{k}_legs_alternating"
    doc = base_solution(name, legs, dt, mass, t, com, lin, ang,
                        contact, force, foot, holds)
    doc["max_normal_force"] = 500.0
    doc["reference"] = {"com": ref_com.tolist(), "lin_mom": lin_ref.tolist(),
                        "ang_mom": np.zeros((n + 1, 3)).tolist(),
                        "yaw": [yaw] * (n + 1)}
    if terrain:
        doc["terrain"] = terrain
    return doc


def make_hop():
    """One leg hopping forward: stance, flight, stance, flight, stance."""
    mass, dt, height = 5.0, 0.02, 0.5
    t_stance, t_flight = 0.24, 0.16
    phases = [(t_stance, {0}), (t_flight, set()), (t_stance, {0}),
              (t_flight, set()), (t_stance, {0})]
    contact = contact_schedule(phases, 1, dt)
    n = contact.shape[0]
    t = dt * np.arange(n + 1)
    vz = GRAVITY * t_flight / 2          # take-off speed [m/s]
    vx = 0.6                             # forward speed in flight [m/s]
    stance_runs = runs(contact[:, 0])
    lin = np.zeros((n + 1, 3))
    for i in range(n):
        j = next((r for r, (a, b) in enumerate(stance_runs) if a <= i <= b), None)
        if j is None:
            lin[i + 1] = lin[i] + dt * mass * np.array([0, 0, -GRAVITY])
            continue
        a, b = stance_runs[j]
        tau = (i - a + 1) / (b - a + 1)
        v_in = np.array([vx, 0.0, -vz]) if j > 0 else np.zeros(3)
        v_out = np.array([vx, 0.0, vz]) if j < len(stance_runs) - 1 else np.zeros(3)
        lin[i + 1] = mass * (v_in + (v_out - v_in) * min_jerk(tau))
    # place each foothold under the CoM in the middle of its stance
    com0 = np.array([0.0, 0.0, height])
    com, _, _ = integrate(com0, lin, contact, lambda i, leg: np.zeros(3), mass, dt)
    holds = []
    for a, b in stance_runs:
        mid = com[(a + b + 1) // 2]
        pos = [float(mid[0]), 0.0, 0.0]
        holds.append({"leg": 0, "first_interval": int(a), "last_interval": int(b),
                      "position": pos, "desired": [pos[0] - 0.02, 0.0, 0.0]})
    at = {i: np.array(hd["position"]) for hd in holds
          for i in range(hd["first_interval"], hd["last_interval"] + 1)}
    com, force, ang = integrate(com0, lin, contact, lambda i, leg: at[i], mass, dt)
    foot = feet_array(contact, holds, dt, clearance=0.06)
    return base_solution("hopper", ["foot"], dt, mass, t, com, lin, ang, contact,
                         force, foot, holds)


def make_layout(n_knots=41, legs=4):
    """A layout shaped like the assembled NLP: per-knot state blocks, force
    and foothold blocks, dynamics rows touching c, l, k, F and S."""
    variables, constraints, rows, cols = [], [], [], []
    offset = 0
    for name in ("com", "lin_mom", "ang_mom"):
        variables.append({"name": name, "offset": offset, "size": 3 * n_knots})
        offset += 3 * n_knots
    force_at = {}
    for leg in range(legs):
        size = 3 * (n_knots - 1) // 2 // 3 * 3
        variables.append({"name": f"force_{leg}", "offset": offset, "size": size})
        force_at[leg] = offset
        offset += size
    holds = offset
    for leg in range(legs):
        for p in range(4):
            variables.append({"name": f"foothold_{leg}_{p}", "offset": offset,
                              "size": 3})
            offset += 3
    n = offset
    row = 0
    for name, block, other in (("dyn_com", 0, 1), ("dyn_lin_mom", 1, None),
                               ("dyn_ang_mom", 2, None)):
        constraints.append({"name": name, "offset": row, "size": 3 * (n_knots - 1)})
        for i in range(n_knots - 1):
            for a in range(3):
                r = row + 3 * i + a
                base = block * 3 * n_knots
                rows += [r, r]
                cols += [base + 3 * i + a, base + 3 * (i + 1) + a]
                if other is not None:
                    rows.append(r)
                    cols.append(other * 3 * n_knots + 3 * i + a)
                if block >= 1:
                    for leg in range(legs):
                        if (i // 5 + leg) % 2 == 0 and 3 * (i // 2) + a < variables[3 + leg]["size"]:
                            rows.append(r)
                            cols.append(force_at[leg] + 3 * (i // 2) + a)
                if block == 2:
                    for b in range(3):
                        rows.append(r)
                        cols.append(b + 3 * i)
                        rows.append(r)
                        cols.append(holds + 3 * ((i // 10) % (4 * legs)) + b)
        row += 3 * (n_knots - 1)
    constraints.append({"name": "friction", "offset": row, "size": 4 * 60})
    for j in range(4 * 60):
        leg = j // 60
        for a in range(3):
            rows.append(row + j)
            cols.append(force_at[leg] + 3 * ((j % 60) // 4 % 20) + a)
    row += 4 * 60
    constraints.append({"name": "terrain", "offset": row, "size": 4 * legs})
    for j in range(4 * legs):
        for a in range(3):
            rows.append(row + j)
            cols.append(holds + 3 * j + a)
    row += 4 * legs
    return {"variables": variables, "constraints": constraints,
            "jacobian": {"rows": rows, "cols": cols},
            "variable_count": n, "constraint_count": row}


# ---- file checks -----------------------------------------------------------

def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    if head[:8] != b"\x89PNG\r\n\x1a\n" or head[12:16] != b"IHDR":
        raise AssertionError(f"{path} is not a PNG")
    return struct.unpack(">II", head[16:24])


def gif_frames(path):
    """Counts image descriptors in a GIF (GIF89a) stream."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:6] != b"GIF89a":
        raise AssertionError(f"{path} is not a GIF89a file")
    flags = data[10]
    pos = 13 + (3 * 2 ** ((flags & 7) + 1) if flags & 0x80 else 0)

    def skip_sub_blocks(p):
        while data[p]:
            p += data[p] + 1
        return p + 1

    frames = 0
    while pos < len(data):
        tag = data[pos]
        if tag == 0x3B:
            break
        if tag == 0x21:
            pos = skip_sub_blocks(pos + 2)
        elif tag == 0x2C:
            frames += 1
            local = data[pos + 9]
            pos += 10 + (3 * 2 ** ((local & 7) + 1) if local & 0x80 else 0)
            pos = skip_sub_blocks(pos + 1)
        else:
            raise AssertionError(f"{path}: bad GIF block 0x{tag:02x}")
    return frames


def write_json(folder, name, doc):
    path = os.path.join(folder, name)
    with open(path, "w", encoding="utf-8") as f:
        json.dump(doc, f)
    return path


def run_script(*args, env=None):
    return subprocess.run([PYTHON, SCRIPT, *args], capture_output=True, text=True,
                          env=env, timeout=120)


class PlotTestCase(unittest.TestCase):

    def setUp(self):
        self._tmp = tempfile.TemporaryDirectory(prefix="kleg_plot_test_")
        self.tmp = self._tmp.name

    def tearDown(self):
        self._tmp.cleanup()

    def assertGoodPng(self, path, size=(WIDTH, HEIGHT)):
        import matplotlib.image
        self.assertTrue(os.path.isfile(path), f"{path} missing")
        self.assertEqual(png_size(path), size, path)
        self.assertGreater(os.path.getsize(path), 20_000, f"{path} is nearly empty")
        pixels = matplotlib.image.imread(path)[:, :, :3]
        self.assertGreater(float(pixels.std()), 0.05, f"{path} looks blank")
        # not just a frame: a fair share of the pixels is not white
        self.assertGreater(float((pixels.mean(axis=2) < 0.9).mean()), 0.01, path)

    def assertNoTempFiles(self, folder):
        leftovers = [f for f in os.listdir(folder) if f.startswith(".")]
        self.assertEqual(leftovers, [], f"temporary files left in {folder}")


class SolutionFigures(PlotTestCase):

    def plot(self, doc, *extra):
        src = write_json(self.tmp, "solution.json", doc)
        out = os.path.join(self.tmp, "plots")
        result = run_script(src, "--out", out, *extra)
        self.assertEqual(result.returncode, 0, result.stderr)
        return out, result

    def test_trot_with_terrain(self):
        out, result = self.plot(make_trot(40))
        for name in FIGURES:
            self.assertGoodPng(os.path.join(out, name))
            self.assertIn(os.path.join(out, name), result.stdout.splitlines())
        gif = os.path.join(out, "plan.gif")
        self.assertTrue(os.path.isfile(gif))
        self.assertGreater(gif_frames(gif), 1)
        self.assertNoTempFiles(out)

    def test_hop_with_flight_and_no_optional_keys(self):
        doc = make_hop()
        self.assertFalse(np.asarray(doc["contact"]).any(axis=1).all(),
                         "the hop must have flight intervals")
        out, _ = self.plot(doc)
        for name in FIGURES:
            self.assertGoodPng(os.path.join(out, name))
        self.assertGreater(gif_frames(os.path.join(out, "plan.gif")), 1)

    def test_hexapod_tripod(self):
        out, _ = self.plot(make_trot(60, robot=HEXAPOD), "--no-animation")
        for name in FIGURES:
            self.assertGoodPng(os.path.join(out, name))

    def test_terrain_file_no_animation_in_one_process(self):
        doc = make_trot(40, with_terrain=False)
        terrain = write_json(self.tmp, "terrain.json", {"terrain": terrain_block()})
        out, result = self.plot(doc, "--terrain", terrain, "--no-animation",
                                "--jobs", "1")
        for name in FIGURES:
            self.assertGoodPng(os.path.join(out, name))
        self.assertFalse(os.path.exists(os.path.join(out, "plan.gif")))
        self.assertNotIn("plan.gif", result.stdout)

    def test_synthetic_plans_obey_the_dynamics(self):
        for doc in (make_trot(40), make_hop()):
            dt, m = doc["dt"], doc["mass"]
            c, l = np.array(doc["com"]), np.array(doc["lin_mom"])
            f = np.array(doc["force"])
            g = np.array(doc["gravity"])
            self.assertLess(np.abs(c[1:] - c[:-1] - dt / m * l[:-1]).max(), 1e-9)
            residual = l[1:] - l[:-1] - dt * (f.sum(axis=1) + m * g)
            self.assertLess(np.abs(residual).max(), 1e-9)
            k = np.array(doc["ang_mom"])
            feet = np.array(doc["foot"])   # the foothold on contact intervals
            torque = np.cross(feet - c[:-1, None, :], f).sum(axis=1)
            self.assertLess(np.abs(k[1:] - k[:-1] - dt * torque).max(), 1e-9)
            contact = np.array(doc["contact"])
            self.assertTrue((np.abs(f[~contact]) == 0).all())
            self.assertTrue((f[contact][:, 2] > 0).all(), doc["scenario"])


class LayoutFigure(PlotTestCase):

    def test_layout(self):
        src = write_json(self.tmp, "layout.json", make_layout())
        out = os.path.join(self.tmp, "plots")
        result = run_script("--layout", src, "--out", out)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stdout.split(), [os.path.join(out, "layout.png")])
        self.assertGoodPng(os.path.join(out, "layout.png"))

    def test_bad_layout(self):
        doc = make_layout()
        doc["jacobian"]["cols"][5] = doc["variable_count"]
        src = write_json(self.tmp, "layout.json", doc)
        out = os.path.join(self.tmp, "plots")
        result = run_script("--layout", src, "--out", out)
        self.assertEqual(result.returncode, 2)
        self.assertIn("jacobian.cols", result.stderr)
        self.assertFalse(os.path.exists(out))


class MalformedInput(PlotTestCase):

    def expect_failure(self, text, key):
        src = os.path.join(self.tmp, "solution.json")
        with open(src, "w", encoding="utf-8") as f:
            f.write(text)
        out = os.path.join(self.tmp, "plots")
        result = run_script(src, "--out", out)
        self.assertEqual(result.returncode, 2, result.stderr)
        lines = result.stderr.strip().splitlines()
        self.assertEqual(len(lines), 1, result.stderr)
        self.assertIn(src, lines[0])
        if key:
            self.assertIn(f"'{key}", lines[0])
        pngs = [f for f in os.listdir(out) if f.endswith(".png")] \
            if os.path.isdir(out) else []
        self.assertEqual(pngs, [])
        return lines[0]

    def test_not_json(self):
        line = self.expect_failure('{"scenario": "x", "com": [1, 2,', None)
        self.assertIn("not valid JSON", line)

    def test_missing_com(self):
        doc = make_trot(40)
        del doc["com"]
        self.expect_failure(json.dumps(doc), "com")

    def test_force_wrong_shape(self):
        doc = make_trot(40)
        doc["force"][7][2] = [1.0, 2.0]
        line = self.expect_failure(json.dumps(doc), "force")
        self.assertIn("force[7][2]", line)

    def test_durations_that_do_not_fill_the_time_axis(self):
        doc = make_trot(40)
        phases = 4
        doc["durations"] = [doc["time"][-1] / phases] * (phases - 1) + [0.01]
        doc["written_durations"] = [doc["time"][-1] / phases] * phases
        self.expect_failure(json.dumps(doc), "durations")

    def test_inconsistent_n(self):
        doc = make_hop()
        doc["contact"] = doc["contact"][:-1]
        self.expect_failure(json.dumps(doc), "contact")

    def test_inconsistent_k(self):
        doc = make_trot(40)
        doc["legs"] = doc["legs"][:3]
        self.expect_failure(json.dumps(doc), "contact")

    def test_keys_only_the_schema_checks(self):
        doc = make_hop()
        del doc["problem"]
        line = self.expect_failure(json.dumps(doc), "problem")
        self.assertIn("key 'problem': missing", line)
        doc = make_hop()
        doc["violations"] = [{"block": "dynamics"}]
        self.expect_failure(json.dumps(doc), "violations[0]")
        doc = make_hop()
        doc["status"] = "fine"
        self.expect_failure(json.dumps(doc), "status")
        doc = make_hop()
        doc["notes"] = "by hand"
        line = self.expect_failure(json.dumps(doc), "notes")
        self.assertIn("key 'notes': not a key the schema knows", line)

    def test_bad_terrain_block(self):
        doc = make_trot(40)
        doc["terrain"]["samples"]["height"][3] = doc["terrain"]["samples"]["height"][3][:-1]
        self.expect_failure(json.dumps(doc), "terrain.samples.height")


class MissingMatplotlib(PlotTestCase):

    def test_exit_status_3(self):
        fake = os.path.join(self.tmp, "fake")
        os.makedirs(os.path.join(fake, "matplotlib"))
        with open(os.path.join(fake, "matplotlib", "__init__.py"), "w") as f:
            f.write("raise ImportError('No module named matplotlib')\n")
        src = write_json(self.tmp, "solution.json", make_hop())
        env = dict(os.environ, PYTHONPATH=fake)
        out = os.path.join(self.tmp, "plots")
        result = run_script(src, "--out", out, env=env)
        self.assertEqual(result.returncode, 3)
        self.assertEqual(result.stderr.strip(),
                         "kleg: plots skipped: matplotlib is not installed "
                         "(apt-get install python3-matplotlib)")
        self.assertFalse(os.path.exists(out))


# ---- the package's own functions, on real and synthetic plans ---------------

sys.path.insert(0, os.path.abspath(PLOT_DIR))
from kleg_figures import (animation, cli, geometry, inputs, models, mpc,  # noqa: E402
                          orientation, output, side_view, timeline, top_view)
from kleg_figures.plan import Plan  # noqa: E402

output.import_matplotlib()


class Capture:
    """A writer that keeps the figures instead of saving them."""

    def __init__(self):
        self.figures = {}
        self.written = []

    def save(self, fig, name):
        fig.canvas.draw()
        self.figures[name] = fig


def draw(figure, doc):
    capture = Capture()
    figure(Plan(doc, doc.get("terrain")), capture)
    return capture.figures


_real = {}


def real_plan(example, *extra):
    """solution.json and trajectory.csv of `kleg plan` on an example (run
    once per example and kept for the other tests)."""
    if (example, extra) not in _real:
        out = tempfile.mkdtemp(prefix=f"kleg_plot_real_{example}_")
        result = subprocess.run([KLEG, "plan", os.path.join(EXAMPLES, example + ".yaml"),
                                 "--out", os.path.join(out, "plan"), "--no-plots", "--quiet",
                                 *extra], capture_output=True, text=True, timeout=300)
        if result.returncode != 0:
            raise AssertionError(f"kleg plan {example}: {result.stdout}{result.stderr}")
        with open(os.path.join(out, "plan", "solution.json"), encoding="utf-8") as f:
            _real[(example, extra)] = (json.load(f), os.path.join(out, "plan"))
    doc, folder = _real[(example, extra)]
    return json.loads(json.dumps(doc)), folder


class FigureDefects(unittest.TestCase):
    """Each test draws one figure and checks the artist that used to be wrong."""

    def test_friction_band_covers_every_contact_interval(self):
        plan = Plan(make_trot(40), None)
        fig = output.new_figure()
        for leg in range(plan.k):
            ax = fig.add_subplot(2, 2, leg + 1)
            side = ax.twinx()
            timeline.plot_leg_force(ax, side, plan, leg, False)
            bands = [c for c in side.collections if c.get_gid() == "friction"]
            spans = [(p.vertices[:, 0].min(), p.vertices[:, 0].max())
                     for c in bands for p in c.get_paths()]
            runs_ = plan.contact_runs(leg)
            self.assertEqual(len(spans), len(runs_))
            for (a, b), (x0, x1) in zip(runs_, sorted(spans)):
                self.assertAlmostEqual(x0, plan.t[a], places=9)
                self.assertAlmostEqual(x1, plan.t[b + 1], places=9)   # through lift-off

    def test_feet_legend_leaves_the_data_clear(self):
        fig = draw(timeline.figure_feet, make_trot(40))["feet.png"]
        self.assertTrue(all(ax.get_legend() is None for ax in fig.axes))
        self.assertEqual(len(fig.legends), 1)
        box = fig.legends[0].get_window_extent()
        for ax in fig.axes:
            self.assertFalse(box.overlaps(ax.get_window_extent()), "legend over a panel")

    def test_heading_arrows_are_under_the_path_and_stop_before_the_goal(self):
        doc = make_trot(40)
        fig = draw(top_view.figure_top_view, doc)["top_view.png"]
        ax = fig.axes[0]
        from matplotlib.quiver import Quiver
        quiver = next(c for c in ax.collections if isinstance(c, Quiver))
        path = next(line for line in ax.lines if line.get_label() == "CoM path")
        self.assertLess(quiver.get_zorder(), path.get_zorder())
        end = np.array(doc["com"][-1][:2])
        start = np.array(doc["com"][0][:2])
        forward = (end - start) / np.linalg.norm(end - start)
        tips = quiver.XY + np.column_stack([quiver.U, quiver.V])
        self.assertGreaterEqual(len(tips), 3)
        self.assertTrue(((tips - end) @ forward < 0).all(), "an arrow reaches past the goal")
        span = np.ptp(ax.get_xlim())
        self.assertLess(np.hypot(quiver.U, quiver.V).max(), 0.05 * span)

    def test_level_ground_has_no_colourbar(self):
        doc = make_trot(40)
        flat = doc["terrain"]
        flat["samples"]["height"] = np.zeros_like(flat["samples"]["height"]).tolist()
        flat["type"] = "flat"
        bars = [ax for ax in draw(top_view.figure_top_view, doc)["top_view.png"].axes
                if ax.get_ylabel() == "terrain height [m]"]
        self.assertEqual(bars, [])
        bars = [ax for ax in draw(top_view.figure_top_view, make_trot(40))["top_view.png"].axes
                if ax.get_ylabel() == "terrain height [m]"]
        self.assertEqual(len(bars), 1)

    def test_side_view_is_at_true_scale_for_every_plan(self):
        for doc in (make_trot(40), make_hop(), real_plan("hopper_hop")[0]):
            ax = draw(side_view.figure_side_view, doc)["side_view.png"].axes[0]
            self.assertEqual(ax.get_aspect(), 1.0, doc["scenario"])
            self.assertIn("true scale", ax.get_ylabel())
            # the limits themselves are 1:1 on the axes' box: nothing is stretched
            box = ax.get_window_extent()
            per_m_x = box.width / np.ptp(ax.get_xlim())
            per_m_z = box.height / np.ptp(ax.get_ylim())
            self.assertAlmostEqual(per_m_x / per_m_z, 1.0, delta=0.02)

    def test_stairs_have_vertical_risers(self):
        doc, _ = real_plan("stairs")
        ax = draw(side_view.figure_side_view, doc)["side_view.png"].axes[0]
        ground = next(line for line in ax.lines if line.get_gid() == "ground")
        x, z = (np.asarray(v, float) for v in ground.get_data())
        dx, dz = np.diff(x), np.diff(z)
        risers = (dx == 0) & (np.abs(dz) > 0.03)
        self.assertEqual(risers.sum(), 3)                       # three 7 cm steps
        self.assertTrue(np.allclose(dz[risers], 0.07, atol=1e-6))
        ramps = (dx > 0) & (np.abs(dz) > 1e-6)
        self.assertFalse(ramps.any(), "a riser drawn as a ramp")

    def test_snapshots_are_labelled_with_their_time(self):
        doc = make_trot(40)
        plan = Plan(doc, doc.get("terrain"))
        for name, figure in (("side_view.png", side_view.figure_side_view),
                             ("top_view.png", top_view.figure_top_view)):
            ax = draw(figure, doc)[name].axes[0]
            labels = [t.get_text() for t in ax.texts
                      if t.get_gid() == "snapshot_time" and t.get_visible()]
            bodies = [p for p in ax.patches if p.get_gid() == "body"]
            self.assertGreaterEqual(len(labels), 2, name)
            self.assertEqual(len(labels), len(bodies), name)     # every body has its time
            self.assertEqual(labels, sorted(set(labels), key=labels.index), name)
            self.assertEqual(labels[0], f"t = {plan.t[0]:.2f} s", name)

    def test_animation_is_large_with_a_leg_legend_and_a_force_scale(self):
        doc = make_trot(40)
        plan = Plan(doc, doc.get("terrain"))
        fig = output.new_figure(animation.GIF_SIZE, animation.GIF_DPI)
        side, top = fig.subplots(1, 2)
        scene = animation.AnimationScene(plan, side, top)
        self.assertGreaterEqual(fig.canvas.get_width_height()[0], 960)
        names = [t.get_text() for t in scene.legend.get_texts()]
        for leg in doc["legs"]:
            self.assertIn(leg, names)
        self.assertTrue(any(t.get_gid() == "force_scale" for t in side.texts))
        out = os.path.join(tempfile.mkdtemp(prefix="kleg_plot_gif_"), "plots")
        result = run_script(write_json(os.path.dirname(out), "s.json", doc), "--out", out,
                            "--only", "plan")
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(out, "plan.gif"), "rb") as f:
            width, height = struct.unpack("<HH", f.read(10)[6:10])
        self.assertGreaterEqual(width, 960)
        self.assertGreater(height, 0.4 * width)


class GapFigures(unittest.TestCase):
    """The gap of gap_wide.yaml, where no foot may stand, in the top view, the
    side view and both views of plan.gif."""

    def gap_extent(self, ax):
        """The x extent of the artist drawn as the gap, and its lowest z (the
        top view's band spans the axes in y)."""
        fig = ax.figure
        fig.canvas.draw()
        bands = [a for a in list(ax.patches) + list(ax.collections) if a.get_gid() == "gap"]
        self.assertEqual(len(bands), 1, "one gap, one band")
        band = bands[0]
        if hasattr(band, "get_paths"):                           # fill_between, data coordinates
            xz = np.concatenate([p.vertices for p in band.get_paths()])
            return xz[:, 0].min(), xz[:, 0].max(), xz[:, 1].min()
        box = band.get_window_extent(fig.canvas.get_renderer())
        (x0, z0), (x1, _) = ax.transData.inverted().transform([[box.x0, box.y0], [box.x1, box.y1]])
        return x0, x1, z0

    def check_side(self, ax, gap):
        x0, x1, z0 = self.gap_extent(ax)
        self.assertAlmostEqual(x0, gap[0], delta=0.005)
        self.assertAlmostEqual(x1, gap[1], delta=0.005)
        self.assertLessEqual(z0, ax.get_ylim()[0] + 1e-9)     # the band drops below the view
        ground = next(line for line in ax.lines if line.get_gid() == "ground")
        x, z = (np.asarray(v, float) for v in ground.get_data())
        inside = (x > gap[0] + 0.01) & (x < gap[1] - 0.01)
        self.assertTrue(inside.any() and np.isnan(z[inside]).all(), "the ground line crosses the gap")
        self.assertTrue(np.isfinite(z[(x < gap[0] - 0.01) | (x > gap[1] + 0.01)]).all())

    def check_top(self, ax, gap):
        x0, x1, _ = self.gap_extent(ax)
        self.assertAlmostEqual(x0, gap[0], delta=0.005)
        self.assertAlmostEqual(x1, gap[1], delta=0.005)

    def test_every_view_of_the_ground_shows_the_gap(self):
        doc, _ = real_plan("gap_wide")
        gaps = doc["terrain"]["gaps"]
        self.assertEqual(len(gaps), 1)
        self.assertAlmostEqual(gaps[0][0], 0.70, delta=0.01)
        self.assertAlmostEqual(gaps[0][1], 1.15, delta=0.01)
        self.check_top(draw(top_view.figure_top_view, doc)["top_view.png"].axes[0], gaps[0])
        self.check_side(draw(side_view.figure_side_view, doc)["side_view.png"].axes[0], gaps[0])
        plan = Plan(doc, doc.get("terrain"))
        fig = output.new_figure(animation.GIF_SIZE, animation.GIF_DPI)
        side, top = fig.subplots(1, 2)
        animation.AnimationScene(plan, side, top)
        self.check_side(side, gaps[0])
        self.check_top(top, gaps[0])


class StoneFigures(unittest.TestCase):
    """The stepping stones of stones_trot.yaml in the top view: each stone's
    outline, in the legend once, and no gap band across the view."""

    def test_the_top_view_draws_every_stone(self):
        doc, _ = real_plan("stones_trot")
        stones = doc["terrain"]["stones"]
        self.assertEqual(len(stones), 10)
        self.assertEqual(doc["terrain"]["gaps"], [])
        ax = draw(top_view.figure_top_view, doc)["top_view.png"].axes[0]
        drawn = [p for p in ax.patches if p.get_gid() == "stone"]
        self.assertEqual(len(drawn), len(stones))
        circles = [s["circle"] for s in stones if "circle" in s]
        centres = sorted(tuple(np.round(p.center, 6)) for p in drawn if hasattr(p, "center"))
        self.assertEqual(centres, sorted((round(x, 6), round(y, 6)) for x, y, _ in circles))
        labels = [p.get_label() for p in drawn]
        self.assertEqual(labels.count("stepping stone"), 1)
        self.assertFalse([a for a in list(ax.patches) + list(ax.collections) if a.get_gid() == "gap"])


def with_orientation(doc, roll=0.0, pitch=0.0, yaw=None, model="rigid_body"):
    """A real solution with the keys of the rigid-body model added."""
    n = len(doc["time"]) - 1
    ref_yaw = np.asarray(doc["reference"]["yaw"], float)
    t = np.asarray(doc["time"], float)
    wave = np.sin(2 * np.pi * t / t[-1])
    orientation = np.column_stack([roll + 0.02 * wave, pitch - 0.03 * wave,
                                   (ref_yaw if yaw is None else np.full(n + 1, yaw))])
    doc["model"] = model
    doc["orientation"] = orientation.tolist()
    doc["objective_terms"]["orientation"] = 0.25
    return doc


class BodyAndOrientation(PlotTestCase):

    def test_body_box_turns_with_the_orientation_else_the_reference_yaw(self):
        def long_edge_angle(outline):
            edges = np.diff(np.vstack([outline, outline[:1]]), axis=0)
            e = edges[np.argmax(np.hypot(edges[:, 0], edges[:, 1]))]
            return math.atan2(e[1], e[0]) % math.pi
        doc, _ = real_plan("quadruped_trot")
        plan = Plan(with_orientation(doc, pitch=0.2, yaw=0.6), None)
        self.assertAlmostEqual(long_edge_angle(geometry.body_outline(plan, 0, (0, 1))), 0.6, places=6)
        plan = Plan(with_orientation(doc, pitch=0.2, yaw=0.0), None)
        side = geometry.body_outline(plan, 0, (0, 2))
        pitch = plan.orientation[0, 1]
        # pitch turns the body's x axis to (cos θ, 0, -sin θ): that edge's slope in x-z
        self.assertAlmostEqual(long_edge_angle(side), (-pitch) % math.pi, delta=0.02)
        trot = make_trot(40)                  # no orientation: the reference yaw
        plan = Plan(trot, None)
        self.assertAlmostEqual(long_edge_angle(geometry.body_outline(plan, 5, (0, 1))),
                               trot["reference"]["yaw"][5] % math.pi, places=6)
        bodies = [p for p in draw(top_view.figure_top_view, trot)["top_view.png"].axes[0].patches
                  if p.get_gid() == "body"]
        apart = geometry.spread_snapshots(plan, lambda i: geometry.body_outline(plan, i, (0, 1)))
        self.assertGreaterEqual(len(apart), 2)
        self.assertEqual(len(bodies), len(apart))
        for body, i in zip(bodies, apart):
            np.testing.assert_allclose(body.get_xy()[:-1], geometry.body_outline(plan, i, (0, 1)))

    def test_orientation_figure_only_with_orientation(self):
        doc, _ = real_plan("quadruped_trot")
        out, _ = self._plot(doc)
        self.assertFalse(os.path.exists(os.path.join(out, "orientation.png")))
        out, result = self._plot(with_orientation(doc))
        self.assertGoodPng(os.path.join(out, "orientation.png"))
        self.assertIn(os.path.join(out, "orientation.png"), result.stdout.splitlines())

    def test_orientation_figure_shows_the_references_and_the_slope_under_the_com(self):
        doc, _ = real_plan("quadruped_trot")
        grade = 0.2                            # the ground rises 20 % along x
        samples = doc["terrain"]["samples"]
        samples["height"] = [[grade * x for x in samples["x"]] for _ in samples["y"]]
        doc["terrain"]["type"] = "slope"
        fig = draw(orientation.figure_orientation, with_orientation(doc))["orientation.png"]
        roll_ax, pitch_ax, yaw_ax = fig.axes
        def line(ax, label):
            return next(np.asarray(l.get_ydata(), float) for l in ax.lines if l.get_label() == label)
        self.assertTrue(np.allclose(line(pitch_ax, "ground under the CoM"),
                                    -math.degrees(math.atan(grade)), atol=1e-6))
        self.assertTrue(np.allclose(line(roll_ax, "ground under the CoM"), 0.0, atol=1e-6))
        self.assertTrue(np.allclose(line(roll_ax, "reference"), 0.0))
        self.assertTrue(np.allclose(line(yaw_ax, "reference"),
                                    np.degrees(doc["reference"]["yaw"])))
        self.assertTrue(np.allclose(line(pitch_ax, "optimized"),
                                    np.degrees(np.asarray(doc["orientation"])[:, 1])))

    def test_bad_orientation_is_refused(self):
        doc, _ = real_plan("quadruped_trot")
        doc = with_orientation(doc)
        doc["orientation"] = doc["orientation"][:-1]
        src = write_json(self.tmp, "solution.json", doc)
        result = run_script(src, "--out", os.path.join(self.tmp, "p"))
        self.assertEqual(result.returncode, 2)
        self.assertIn("'orientation'", result.stderr)
        doc["orientation"] = [[0.0, 0.0]] * len(doc["time"])
        result = run_script(write_json(self.tmp, "solution.json", doc), "--out",
                            os.path.join(self.tmp, "p"))
        self.assertEqual(result.returncode, 2)
        self.assertIn("orientation[0]", result.stderr)

    def _plot(self, doc):
        out = os.path.join(self.tmp, f"plots{len(os.listdir(self.tmp))}")
        result = run_script(write_json(self.tmp, "solution.json", doc), "--out", out,
                            "--no-animation")
        self.assertEqual(result.returncode, 0, result.stderr)
        return out, result


class ModelComparison(PlotTestCase):

    def models(self):
        doc, _ = real_plan("quadruped_trot")
        point = json.loads(json.dumps(doc))
        point["model"] = "point_mass"
        point["ang_mom"] = np.zeros((len(doc["time"]), 3)).tolist()
        centroidal = json.loads(json.dumps(doc))
        centroidal["model"] = "centroidal"
        rigid = with_orientation(json.loads(json.dumps(doc)))
        return [write_json(self.tmp, f"{name}.json", d) for name, d in
                (("point_mass", point), ("centroidal", centroidal), ("rigid_body", rigid))]

    def test_models_figure(self):
        paths = self.models()
        out = os.path.join(self.tmp, "cmp")
        result = run_script("models", "--out", out, "--labels",
                            "point_mass,centroidal,rigid_body", *paths)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stdout.split(), [os.path.join(out, "models.png")])
        self.assertGoodPng(os.path.join(out, "models.png"), size=(1400, 800))
        plans = [Plan(inputs.load_json(p), None) for p in paths]
        capture = Capture()
        models.figure_models(plans, ["point_mass", "centroidal", "rigid_body"], capture)
        fig = capture.figures["models.png"]
        self.assertEqual([t.get_text() for t in fig.legends[0].get_texts()],
                         ["point_mass", "centroidal", "rigid_body"])
        bars = fig.axes[-1]
        self.assertIn("orientation", [t.get_text() for t in bars.get_yticklabels()])
        self.assertEqual(len(fig.axes), 10)          # 3 x 3 panels and the terms

    def test_labels_must_match_the_solutions(self):
        paths = self.models()
        result = run_script("models", "--out", os.path.join(self.tmp, "cmp"),
                            "--labels", "point_mass,centroidal", *paths)
        self.assertEqual(result.returncode, 2)
        self.assertIn("--labels", result.stderr)


class OptimizedDurations(PlotTestCase):
    """A plan whose phase durations were optimized is drawn on its own times."""

    def test_gait_diagram_and_time_axes_follow_the_optimized_times(self):
        doc, _ = real_plan("quadruped_trot_timed")
        t = np.asarray(doc["time"])
        steps = np.diff(t)
        self.assertGreater(np.ptp(steps), 1e-3, "the optimized steps must differ")
        self.assertAlmostEqual(t[-1], sum(doc["durations"]), places=6)
        fig = draw(timeline.figure_forces, doc)["forces.png"]
        gait = next(ax for ax in fig.axes if ax.get_title(loc="left").startswith("Contact schedule"))
        self.assertEqual(gait.get_xlim(), (t[0], t[-1]))
        plan = Plan(doc, None)
        bars = [c for c in gait.collections if c.get_gid() != "written_phase_ends"]
        for leg, bar in enumerate(bars):
            starts = sorted(p.vertices[:, 0].min() for p in bar.get_paths())
            self.assertEqual(len(starts), len(plan.contact_runs(leg)))
            for (a, _), x0 in zip(plan.contact_runs(leg), starts):
                self.assertAlmostEqual(x0, t[a], places=9)
        ticks = [c for c in gait.collections if c.get_gid() == "written_phase_ends"]
        self.assertEqual(len(ticks), 1)
        written = np.cumsum(doc["written_durations"])[:-1]
        drawn = sorted(seg[0][0] for seg in ticks[0].get_segments())
        np.testing.assert_allclose(drawn, written, atol=1e-9)
        for name in ("com.png", "momentum.png", "feet.png"):
            fig = draw({"com.png": timeline.figure_com, "momentum.png": timeline.figure_momentum,
                        "feet.png": timeline.figure_feet}[name], doc)[name]
            for ax in fig.axes:
                self.assertEqual(ax.get_xlim(), (t[0], t[-1]), name)

    def test_the_script_draws_every_figure_of_a_timed_plan(self):
        _, folder = real_plan("quadruped_trot_timed")
        out = os.path.join(self.tmp, "plots")
        result = run_script(os.path.join(folder, "solution.json"), "--out", out, "--no-animation")
        self.assertEqual(result.returncode, 0, result.stderr)
        for name in FIGURES:
            self.assertGoodPng(os.path.join(out, name))


class ReadmePlotsTable(unittest.TestCase):
    """README.md's "## Plots" table has a row for every figure kleg plan draws."""

    def test_every_figure_has_its_row(self):
        with open(os.path.join(HERE, "..", "..", "README.md"), encoding="utf-8") as f:
            text = f.read()
        section = text[text.index("## Plots"):]
        section = section[:section.index("\n## ", 1)]
        rows = set(re.findall(r"^\| `([a-z_]+)\.(?:png|gif)` \|", section, re.M))
        drawn = {name for name in cli.FIGURE_NAMES}
        self.assertEqual(rows, drawn)


class FigureSelection(PlotTestCase):

    def test_only_draws_the_named_figures(self):
        src = write_json(self.tmp, "solution.json", make_hop())
        lay = write_json(self.tmp, "layout.json", make_layout())
        out = os.path.join(self.tmp, "plots")
        result = run_script(src, "--layout", lay, "--out", out, "--only", "com,layout")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(sorted(os.listdir(out)), ["com.png", "layout.png"])

    def test_unknown_figure_is_refused_with_the_names(self):
        src = write_json(self.tmp, "solution.json", make_hop())
        result = run_script(src, "--out", os.path.join(self.tmp, "p"), "--only", "com,nope")
        self.assertEqual(result.returncode, 2)
        for name in cli.FIGURE_NAMES:
            self.assertIn(name, result.stderr)

    def test_progress_names_each_figure_and_the_total(self):
        src = write_json(self.tmp, "solution.json", make_hop())
        out = os.path.join(self.tmp, "plots")
        result = run_script(src, "--out", out, "--progress", "--no-animation")
        self.assertEqual(result.returncode, 0, result.stderr)
        lines = result.stdout.splitlines()
        for name in FIGURES:
            self.assertTrue(any(line.split()[:2] == ["drew", name] and line.endswith(" s")
                                for line in lines), f"{name}: {lines}")
        self.assertRegex(lines[-1], r"^figures: 6 drawn in \d+\.\d\d s$")

    def test_figure_names_are_documented(self):
        with open(os.path.join(HERE, "..", "..", "docs", "outputs.md"), encoding="utf-8") as f:
            doc = f.read()
        for name in cli.FIGURE_NAMES:
            self.assertTrue(f"`{name}`" in doc, f"`{name}` is not in docs/outputs.md")


class TrajectoryCsv(unittest.TestCase):

    def test_numpy_reads_it_with_units_and_nan(self):
        for example in ("quadruped_trot", "hopper_hop", "biped_walk"):
            doc, folder = real_plan(example)
            path = os.path.join(folder, "trajectory.csv")
            data = np.loadtxt(path, delimiter=",", skiprows=1)
            with open(path, encoding="utf-8") as f:
                header = f.readline().strip().split(",")
            n, k = len(doc["time"]) - 1, len(doc["legs"])
            self.assertEqual(data.shape, (n + 1, 10 + 7 * k), example)
            self.assertEqual(header[:4], ["t [s]", "com_x [m]", "com_y [m]", "com_z [m]"])
            self.assertIn("lin_mom_x [kg m/s]", header)
            self.assertIn("ang_mom_z [kg m^2/s]", header)
            self.assertTrue(np.allclose(data[:, 1:4], doc["com"]))
            contact = np.asarray(doc["contact"], bool)
            force = np.asarray(doc["force"], float)
            for leg, name in enumerate(doc["legs"]):
                col = header.index(f"{name}_contact")
                self.assertEqual(header[col + 1:col + 7],
                                 [f"{name}_force_{a} [N]" for a in "xyz"] +
                                 [f"{name}_foot_{a} [m]" for a in "xyz"])
                f = data[:n, col + 1:col + 4]
                self.assertTrue(np.isnan(f[~contact[:, leg]]).all(), "swing force not nan")
                self.assertTrue(np.allclose(f[contact[:, leg]], force[contact[:, leg], leg]))
                self.assertTrue(np.isnan(data[n, col:col + 4]).all(), "final knot's forces")
                feet = data[:, col + 4:col + 7]
                self.assertTrue(np.isfinite(feet).all(), "a foot missing")
                self.assertTrue(np.allclose(feet[:n], np.asarray(doc["foot"])[:, leg]))
                self.assertTrue(np.allclose(feet[n], doc["foot"][-1][leg]))


class MpcFigures(PlotTestCase):
    """The figures of kleg mpc from mpc.csv and mpc.json."""

    def write_run(self, ticks=50):
        t = np.arange(ticks) * 0.02
        planned = np.stack([0.02 * np.arange(ticks), np.zeros(ticks), np.full(ticks, 0.45)], axis=1)
        closed = planned + np.stack([np.zeros(ticks), 0.001 * np.arange(ticks), np.zeros(ticks)], axis=1)
        open_loop = planned + np.stack([np.zeros(ticks), 0.01 * np.arange(ticks), np.zeros(ticks)], axis=1)
        push = np.where((t >= 0.4) & (t < 0.6), 150.0, 0.0)
        folder = os.path.join(self.tmp, "run")
        os.makedirs(folder)
        header = ["time", "solve_seconds", "setup_seconds", "iterations", "status",
                  "com_x", "com_y", "com_z", "planned_com_x", "planned_com_y", "planned_com_z",
                  "open_loop_com_x", "open_loop_com_y", "open_loop_com_z", "push_x", "push_y", "push_z"]
        with open(os.path.join(folder, "mpc.csv"), "w", encoding="utf-8") as f:
            f.write(",".join(header) + "\n")
            for k in range(ticks):
                values = [t[k], 0.001 + 1e-5 * k, 2e-4, 4, "converged", *closed[k], *planned[k],
                          *open_loop[k], 0.0, push[k], 0.0]
                f.write(",".join(str(v) for v in values) + "\n")
        summary = {"scenario": "test", "solver": "kleg-ipm", "horizon": 0.6, "rate": 50.0,
                   "tick_seconds": 0.02, "solve_seconds": {"median": 0.00125, "p99": 0.0015},
                   "final_position_error": 0.049, "open_loop": {"final_position_error": 0.49}}
        write_json(folder, "mpc.json", summary)
        return folder, t, planned, closed, open_loop

    def test_the_figures_are_written(self):
        folder, *_ = self.write_run()
        out = os.path.join(self.tmp, "fig")
        result = run_script("mpc", folder, "--out", out)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stdout.split(), [os.path.join(out, "mpc_tracking.png"),
                                                 os.path.join(out, "mpc_top_view.png")])
        for name in ("mpc_tracking.png", "mpc_top_view.png"):
            self.assertGoodPng(os.path.join(out, name))

    def test_the_artists_show_the_run(self):
        folder, t, planned, closed, open_loop = self.write_run()
        columns, summary = inputs.load_mpc(folder)
        capture = Capture()
        mpc.figure_mpc_tracking(columns, summary, capture)
        mpc.figure_mpc_top_view(columns, summary, capture)
        error_ax, time_ax = capture.figures["mpc_tracking.png"].axes
        error = error_ax.get_lines()[0]
        np.testing.assert_allclose(error.get_xdata(), t)
        np.testing.assert_allclose(error.get_ydata(), 100.0 * np.linalg.norm(closed - planned, axis=1))
        self.assertEqual(len(error_ax.patches), 1)  # the push, shaded once
        deadline = [line for line in time_ax.get_lines() if line.get_label().startswith("deadline")]
        self.assertEqual(len(deadline), 1)
        np.testing.assert_allclose(deadline[0].get_ydata(), [20.0, 20.0])
        np.testing.assert_allclose(time_ax.get_lines()[0].get_ydata(), 1e3 * columns["solve_seconds"])
        top = capture.figures["mpc_top_view.png"].axes[0]
        lines = {line.get_label().split(" (")[0]: line for line in top.get_lines()}
        for label, path in (("first plan", planned), ("open-loop replay", open_loop), ("closed loop", closed)):
            np.testing.assert_allclose(lines[label].get_xdata(), path[:, 0])
            np.testing.assert_allclose(lines[label].get_ydata(), path[:, 1])
        self.assertIn("0.49 m off", lines["open-loop replay"].get_label())

    def test_a_missing_column_is_refused(self):
        folder, *_ = self.write_run()
        path = os.path.join(folder, "mpc.csv")
        with open(path, encoding="utf-8") as f:
            text = f.read().replace("open_loop_com_x", "something_else", 1)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        out = os.path.join(self.tmp, "fig")
        result = run_script("mpc", folder, "--out", out)
        self.assertEqual(result.returncode, 2)
        self.assertIn("open_loop_com_x", result.stderr)
        self.assertFalse(os.path.exists(out))        # refused before anything is made

    def test_a_bad_solution_of_the_models_form_makes_nothing(self):
        good = write_json(self.tmp, "good.json", make_hop())
        bad = write_json(self.tmp, "bad.json", {"scenario": "hop"})
        out = os.path.join(self.tmp, "fig")
        result = run_script("models", "--out", out, "--labels", "a,b", good, bad)
        self.assertEqual(result.returncode, 2)
        self.assertIn("bad.json", result.stderr)
        self.assertFalse(os.path.exists(out))


if __name__ == "__main__":
    unittest.main()


# ---- the checks of artists.py, and the figure defects they catch -------------

from kleg_figures import artists  # noqa: E402
from matplotlib.colors import to_hex  # noqa: E402


def example_names():
    return sorted(name[:-5] for name in os.listdir(EXAMPLES) if name.endswith(".yaml"))


def example_plan(example):
    """real_plan of an example, with the plugin its header names loaded from
    the build the kleg binary is in."""
    with open(os.path.join(EXAMPLES, example + ".yaml"), encoding="utf-8") as f:
        named = re.search(r"--plugin build/plugins/(\S+)", f.read())
    if named is None:
        return real_plan(example)
    build = os.path.dirname(os.path.dirname(os.path.abspath(KLEG)))
    return real_plan(example, "--plugin", os.path.join(build, "plugins", named.group(1)))


def rotation_matrix(roll, pitch, yaw):
    """Rz(yaw) Ry(pitch) Rx(roll), as docs/model.md writes the base's attitude."""
    cr, sr, cp, sp, cy, sy = (f(a) for a in (roll, pitch, yaw) for f in (math.cos, math.sin))
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def turned(doc, angle):
    """The plan turned by angle about the vertical through the origin (the
    terrain is left out: give it one of its own)."""
    r = rotation_matrix(0.0, 0.0, angle)
    out = json.loads(json.dumps(doc))
    out.pop("terrain", None)
    for key in ("com", "lin_mom", "ang_mom", "force", "foot", "external_force"):
        out[key] = (np.asarray(doc[key]) @ r.T).tolist()
    for key in ("com", "lin_mom", "ang_mom"):
        out["reference"][key] = (np.asarray(doc["reference"][key]) @ r.T).tolist()
    out["reference"]["yaw"] = (np.asarray(doc["reference"]["yaw"]) + angle).tolist()
    for fh in out["footholds"]:
        for key in ("position", "desired"):
            fh[key] = (r @ np.asarray(fh[key])).tolist()
    return out


def arc_length(xy):
    return np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))))


def labelled(artists_):
    return [getattr(a, "get_text", lambda: "a legend")() for a in artists_]


class ArtistChecks(unittest.TestCase):
    """artists.py finds what it looks for (so that a clean figure means something)."""

    def draw_case(self, clean):
        fig = output.new_figure()
        ax = fig.add_subplot(1, 1, 1)
        ax.plot([0, 1], [0, 1], color="C0", label="diagonal")
        ax.plot([0, 1], [0.5, 0.5], color="C1", ls="--", label="level" if clean else None)
        ax.text(0.2, 0.9, "one label")
        ax.text(0.2 if not clean else 0.7, 0.9, "another label")
        ax.text(-0.6 if not clean else 0.4, 0.1, "by the edge", transform=ax.transAxes)
        legend = ax.legend(loc="center" if not clean else "upper left",
                           bbox_to_anchor=None if not clean else (1.0, 1.0))
        fig.canvas.draw()
        return fig, ax, legend

    def test_the_checks_find_overlaps_covered_data_and_unlisted_lines(self):
        fig, ax, legend = self.draw_case(clean=False)
        self.assertEqual([sorted(labelled(pair)) for pair in artists.overlapping_texts(fig)],
                         [["another label", "one label"]])
        self.assertEqual(labelled(artists.texts_outside(fig)), ["by the edge"])
        covered = {line.get_label() for _, line, _ in artists.legends_over_lines(fig)}
        self.assertIn("diagonal", covered)
        self.assertEqual([line.get_color() for line in artists.unlisted_lines(ax, legend)], ["C1"])

    def test_a_clean_figure_passes(self):
        fig, ax, legend = self.draw_case(clean=True)
        self.assertEqual(artists.overlapping_texts(fig), [])
        self.assertEqual(artists.texts_outside(fig), [])
        self.assertEqual(artists.legends_over_lines(fig), [])
        self.assertEqual(artists.unlisted_lines(ax, legend), [])


def expected_hips(doc, i):
    """[K][3] the hips at knot i as docs/outputs.md defines them: the nominal
    feet (stance feet about the CoM in the heading's frame, averaged per leg)
    shrunk by 0.7, on the underside of a body 0.25 of its half length high."""
    com, foot, contact = (np.asarray(doc[k], float) for k in ("com", "foot", "contact"))
    contact = contact.astype(bool)
    if doc.get("orientation") is not None:
        attitude = np.asarray(doc["orientation"], float)
    else:
        attitude = np.column_stack([np.zeros((len(com), 2)), doc["reference"]["yaw"]])
    nominal = []
    for leg in range(foot.shape[1]):
        on = np.flatnonzero(contact[:, leg])
        yaw = attitude[on, 2]
        rel = foot[on, leg, :2] - com[on, :2]
        nominal.append([np.mean(np.cos(yaw) * rel[:, 0] + np.sin(yaw) * rel[:, 1]),
                        np.mean(-np.sin(yaw) * rel[:, 0] + np.cos(yaw) * rel[:, 1])])
    nominal = np.asarray(nominal)
    half_x = max(0.7 * np.abs(nominal[:, 0]).max(), 0.04)
    offsets = np.column_stack([0.7 * nominal, np.full(len(nominal), -max(0.04, 0.25 * half_x))])
    return com[i] + offsets @ rotation_matrix(*attitude[i]).T


class SideViewAlongThePath(unittest.TestCase):

    def test_a_walk_along_y_spreads_over_its_length_on_the_ground_it_crosses(self):
        doc = turned(make_trot(40, with_terrain=False), math.pi / 2)
        xs, ys = np.linspace(-1.0, 1.0, 41), np.linspace(-0.8, 1.8, 53)
        step = np.where(ys[:, None] > 0.5, 0.06, 0.0) + 0.0 * xs[None, :]
        doc["terrain"] = {"type": "heightmap",
                          "samples": {"x": xs.tolist(), "y": ys.tolist(), "height": step.tolist()}}
        ax = draw(side_view.figure_side_view, doc)["side_view.png"].axes[0]
        ref = np.asarray(doc["reference"]["com"])
        self.assertLess(np.ptp(ref[:, 0]), 0.3)                      # x hardly changes
        length = arc_length(ref[:, :2])[-1]
        com = next(line for line in ax.lines if line.get_label() == "CoM")
        self.assertAlmostEqual(np.ptp(com.get_xdata()), length, delta=0.05 * length)
        self.assertIn("along the reference path", ax.get_xlabel())
        # the profile is the terrain under the path, not under x
        ground = next(line for line in ax.lines if line.get_gid() == "ground")
        s, z = (np.asarray(v, float) for v in ground.get_data())
        along = arc_length(ref[:, :2])
        inside = (s > 0.02) & (s < along[-1] - 0.02)
        x_at = np.interp(s[inside], along, ref[:, 0])
        y_at = np.interp(s[inside], along, ref[:, 1])
        expected = [height_at(doc["terrain"], x, y) for x, y in zip(x_at, y_at)]
        np.testing.assert_allclose(z[inside], expected, atol=1e-9)
        self.assertAlmostEqual(np.ptp(z[inside]), 0.06, delta=1e-9)  # the step is crossed

    def test_the_turning_walk_keeps_its_y_motion(self):
        doc, _ = example_plan("quadruped_turn_walk")
        ax = draw(side_view.figure_side_view, doc)["side_view.png"].axes[0]
        ref = np.asarray(doc["reference"]["com"])
        length = arc_length(ref[:, :2])[-1]
        self.assertGreater(length, 1.2 * np.ptp(ref[:, 0]))            # it does go along y
        com = next(line for line in ax.lines if line.get_label() == "CoM")
        self.assertAlmostEqual(np.ptp(com.get_xdata()), length, delta=0.05 * length)

    def test_a_plan_that_stays_in_place_is_seen_along_x(self):
        doc = make_hop()
        for key in ("com",):
            doc[key] = [[0.3, 0.1, c[2]] for c in doc[key]]
        doc.pop("reference", None)
        ax = draw(side_view.figure_side_view, doc)["side_view.png"].axes[0]
        self.assertEqual(ax.get_xlabel(), "x [m]")
        com = next(line for line in ax.lines if line.get_label() == "CoM")
        np.testing.assert_allclose(com.get_xdata(), 0.3)

    def test_legs_start_at_the_hips(self):
        for doc in (example_plan("biped_turn")[0], example_plan("hexapod_slope")[0], make_trot(40)):
            plan = Plan(doc, doc.get("terrain"))
            ax = draw(side_view.figure_side_view, doc)["side_view.png"].axes[0]
            times = [t.get_text() for t in ax.texts if t.get_gid() == "snapshot_time"]
            knots = [i for i in range(plan.n) if f"t = {plan.t[i]:.2f} s" in times]
            self.assertEqual(len(knots), len(times), doc["scenario"])
            path = geometry.SidePath(plan)
            com, contact = np.asarray(doc["com"], float), np.asarray(doc["contact"], bool)
            expected = []
            for i in knots:
                hip = expected_hips(doc, i)
                expected += [tuple(path.view(hip[leg])) for leg in np.flatnonzero(contact[i])]
            starts = [(line.get_xdata()[0], line.get_ydata()[0])
                      for line in ax.lines if line.get_gid() == "leg"]
            self.assertEqual(len(starts), len(expected), doc["scenario"])
            np.testing.assert_allclose(sorted(starts), sorted(expected), atol=1e-9)
            centres = [tuple(path.view(com[i])) for i in knots]
            for start in starts:       # not the CoM: the hips sit below and beside it
                self.assertGreater(min(math.dist(start, c) for c in centres), 0.02, doc["scenario"])


class CleanFigures(unittest.TestCase):
    """No text over another, no legend over data, nothing cut by the edge."""

    def assertClean(self, fig, what):
        self.assertEqual([labelled(pair) for pair in artists.overlapping_texts(fig)], [], what)
        self.assertEqual([(line.get_label(), count) for _, line, count
                          in artists.legends_over_lines(fig)], [], what)
        self.assertEqual(labelled(artists.texts_outside(fig)), [], what)

    def test_the_views_of_every_example_and_of_the_synthetic_plans(self):
        plans = [(name, example_plan(name)[0]) for name in example_names()]
        plans += [("trot", make_trot(40)), ("hexapod", make_trot(60, robot=HEXAPOD)),
                  ("hop", make_hop())]
        self.assertGreaterEqual(len(plans), 25)
        for name, doc in plans:
            for figure, png in ((side_view.figure_side_view, "side_view.png"),
                                (top_view.figure_top_view, "top_view.png")):
                fig = draw(figure, doc)[png]
                self.assertClean(fig, f"{name} {png}")
                ax = fig.axes[0]
                labels = [t for t in ax.texts if t.get_gid() == "snapshot_time"]
                self.assertTrue(all(t.get_visible() for t in labels), f"{name} {png}")
                bodies = [p for p in ax.patches if p.get_gid() == "body"]
                self.assertEqual(len(labels), len(bodies), f"{name} {png}: a body without its time")
                if png == "top_view.png":
                    legend = fig.axes[1].get_legend()
                    unlisted = artists.unlisted_lines(ax, legend)
                    self.assertEqual([line.get_gid() or line.get_label() for line in unlisted], [],
                                     f"{name} {png}: lines the legend does not show")

    def test_the_figures_over_time(self):
        plans = [(name, example_plan(name)[0]) for name in
                 ("quadruped_trot", "octopod_alternating", "gap_flight", "hopper_hop",
                  "quadruped_turn")]
        plans += [("trot", make_trot(40)), ("hop", make_hop())]
        for name, doc in plans:
            for figure in (timeline.figure_com, timeline.figure_momentum,
                           timeline.figure_forces, timeline.figure_feet):
                for png, fig in draw(figure, doc).items():
                    self.assertClean(fig, f"{name} {png}")


    def test_com_and_orientation_of_every_example(self):
        # a long tick label (quadruped_push's c_y: −0.0075) once pushed its axis
        # label out of the figure; a roll over the whole panel left the
        # legend no clear corner (quadruped_turn_walk)
        for name in example_names():
            doc = example_plan(name)[0]
            figures = [timeline.figure_com]
            if doc.get("orientation") is not None:
                figures.append(orientation.figure_orientation)
            for figure in figures:
                for png, fig in draw(figure, doc).items():
                    self.assertClean(fig, f"{name} {png}")
                    fig.clf()


class TimelineDefects(unittest.TestCase):

    def test_forces_legend_clears_the_titles_and_f_xy_have_their_own_scale(self):
        for doc in (example_plan("quadruped_trot")[0], example_plan("octopod_alternating")[0]):
            fig = draw(timeline.figure_forces, doc)["forces.png"]
            box = fig.legends[0].get_window_extent()
            for ax in fig.axes:
                self.assertFalse(artists.overlap(box, ax.get_window_extent()), doc["scenario"])
            force = np.asarray(doc["force"])
            tangential = np.abs(force[:, :, :2]).max()
            self.assertLess(tangential, 0.2 * force[:, :, 2].max())     # lost at the f_z scale
            sides = [ax for ax in fig.axes if any(p.get_gid() == "fx" for p in ax.patches)]
            self.assertEqual(len(sides), len(doc["legs"]))
            for ax in sides:
                self.assertTrue(any(p.get_gid() == "fy" for p in ax.patches))
                self.assertFalse(any(p.get_gid() == "fz" for p in ax.patches))
                lo, hi = ax.get_ylim()
                self.assertLessEqual(hi - lo, 3.0 * tangential, doc["scenario"])
                self.assertGreaterEqual(hi, tangential)
                self.assertLessEqual(lo, -tangential)

    def test_feet_shade_the_gap_in_x_and_where_a_foot_crosses_it(self):
        doc, _ = example_plan("gap_wide")
        (x0, x1), = doc["terrain"]["gaps"]
        fig = draw(timeline.figure_feet, doc)["feet.png"]
        names = [t.get_text() for t in fig.legends[0].get_texts()]
        self.assertIn("gap in x (no foothold)", names)
        self.assertIn("foot over a gap or no-go region", names)
        x_panels = [ax for ax in fig.axes if ax.get_subplotspec().rowspan.start == 0]
        self.assertEqual(len(x_panels), len(doc["legs"]))
        for ax in x_panels:
            bands = [p for p in ax.patches if p.get_gid() == "gap"]
            self.assertEqual(len(bands), 1)
            y = ax.transData.inverted().transform(bands[0].get_window_extent())[:, 1]
            self.assertAlmostEqual(y.min(), x0, delta=1e-6)
            self.assertAlmostEqual(y.max(), x1, delta=1e-6)
        foot, t = np.asarray(doc["foot"]), np.asarray(doc["time"])
        z_panels = [ax for ax in fig.axes if ax.get_subplotspec().rowspan.start == 2]
        crossed = 0
        for leg, ax in enumerate(z_panels):
            over = (foot[:, leg, 0] >= x0) & (foot[:, leg, 0] <= x1)
            spans = sorted(ax.transData.inverted().transform(p.get_window_extent())[:, 0].tolist()
                           for p in ax.patches if p.get_gid() == "over_gap")
            self.assertEqual([(round(a, 6), round(b, 6)) for a, b in spans],
                             [(round(t[a], 6), round(t[b + 1], 6)) for a, b in runs(over)])
            crossed += bool(spans)
        self.assertEqual(crossed, len(doc["legs"]))                  # every foot crosses it

    def test_momentum_shades_the_flights_as_com_does(self):
        doc = make_hop()
        flights = [(doc["time"][a], doc["time"][b + 1])
                   for a, b in runs(~np.asarray(doc["contact"]).any(axis=1))]
        self.assertGreaterEqual(len(flights), 2)
        for figure, png, panels in ((timeline.figure_com, "com.png", 3),
                                    (timeline.figure_momentum, "momentum.png", 6)):
            fig = draw(figure, doc)[png]
            self.assertEqual(len(fig.axes), panels)
            for ax in fig.axes:
                spans = sorted(tuple(np.round(ax.transData.inverted().transform(
                    p.get_window_extent())[:, 0], 6)) for p in ax.patches
                    if to_hex(p.get_facecolor()) == output.FLIGHT_COLOR)
                self.assertEqual(spans, [tuple(np.round(f, 6)) for f in flights], png)


class ContactPhaseBands(unittest.TestCase):

    def test_com_and_momentum_band_every_other_contact_phase(self):
        """A trot switches its contact set every phase: the figures over time
        band every other phase, from switch to switch, and say so in a legend."""
        doc, _ = example_plan("quadruped_trot")
        contact = np.asarray(doc["contact"])
        t = doc["time"]
        switches = [0] + [i for i in range(1, len(contact)) if (contact[i] != contact[i - 1]).any()]
        ends = switches[1:] + [len(contact)]
        phases = [(t[a], t[b]) for a, b in zip(switches, ends)]
        self.assertGreaterEqual(len(phases), 6)
        for figure, png in ((timeline.figure_com, "com.png"), (timeline.figure_momentum, "momentum.png")):
            fig = draw(figure, doc)[png]
            for ax in fig.axes:
                bands = sorted((round(path.vertices[:, 0].min(), 6), round(path.vertices[:, 0].max(), 6))
                               for c in ax.collections
                               if to_hex(c.get_facecolor()[0]) == to_hex(output.PHASE_BAND_COLOR)
                               for path in c.get_paths())
                self.assertEqual(bands, [tuple(np.round(p, 6)) for p in phases[1::2]], png)
                # The bands span the axes' height without widening the data's limits.
                values = np.concatenate([line.get_ydata() for line in ax.get_lines()])
                self.assertLessEqual(ax.dataLim.y1, values.max() + 1e-9, png)
                self.assertGreaterEqual(ax.dataLim.y0, values.min() - 1e-9, png)
            legends = fig.legends + [ax.get_legend() for ax in fig.axes if ax.get_legend()]
            labels = [text.get_text() for legend in legends for text in legend.get_texts()]
            self.assertIn("contact phases (alternate bands)", labels, png)


class TerrainAtItsResolution(unittest.TestCase):

    def test_stairs_keep_sharp_edges_in_the_top_view(self):
        doc, _ = example_plan("stairs")
        ax = draw(top_view.figure_top_view, doc)["top_view.png"].axes[0]
        self.assertEqual([im for im in ax.images], [])                  # no blended image
        mesh = next(c for c in ax.collections if c.get_gid() == "terrain")
        samples = doc["terrain"]["samples"]
        h = np.asarray(samples["height"])
        np.testing.assert_array_equal(np.asarray(mesh.get_array()).reshape(h.shape), h)
        # one cell per sample, its edges half way to the neighbours
        corners = mesh.get_coordinates()
        xs = np.asarray(samples["x"])
        np.testing.assert_allclose(corners[0, 1:-1, 0], 0.5 * (xs[:-1] + xs[1:]), atol=1e-12)
        self.assertEqual(corners.shape[:2], (h.shape[0] + 1, h.shape[1] + 1))
        from matplotlib.contour import ContourSet
        self.assertFalse(any(isinstance(c, ContourSet) for c in ax.collections))
