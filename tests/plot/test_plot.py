"""Tests for tools/plot/kleg_plot.py.

Synthetic plans are built from the discrete centroidal dynamics of
docs/model.md (explicit Euler, the torque (S - c) x F), so that the figures see
physically shaped data: a quadruped trot over a heightmap with a gap and
no-go regions, and a one-legged hop with flight phases and no optional keys.

Run: /usr/bin/python3 -m unittest discover -s tests/plot -v
"""

import json
import math
import os
import struct
import subprocess
import sys
import tempfile
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "..", "tools", "plot", "kleg_plot.py")
PYTHON = sys.executable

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


def terrain_block():
    xs = np.linspace(-0.7, 1.7, 49)
    ys = np.linspace(-0.6, 0.9, 31)
    X, Y = np.meshgrid(xs, ys)
    step = 0.06 / (1 + np.exp(-(X - 0.62) / 0.02))
    bumps = 0.012 * np.sin(4.0 * X) * np.cos(5.0 * Y)
    return {
        "type": "heightmap",
        "samples": {"x": xs.tolist(), "y": ys.tolist(),
                    "height": (step + bumps).tolist()},
        "gaps": [[0.30, 0.36]],
        "no_go": [{"circle": [0.55, 0.55, 0.13]},
                  {"polygon": [[1.05, -0.55], [1.35, -0.45], [1.25, -0.25],
                               [1.0, -0.3]]}],
    }


def height_at(terrain, x, y):
    s = terrain["samples"]
    xs, ys, h = np.array(s["x"]), np.array(s["y"]), np.array(s["height"])
    i = np.clip(np.searchsorted(xs, x) - 1, 0, len(xs) - 2)
    j = np.clip(np.searchsorted(ys, y) - 1, 0, len(ys) - 2)
    fx = (x - xs[i]) / (xs[i + 1] - xs[i])
    fy = (y - ys[j]) / (ys[j + 1] - ys[j])
    return float((1 - fy) * ((1 - fx) * h[j, i] + fx * h[j, i + 1])
                 + fy * ((1 - fx) * h[j + 1, i] + fx * h[j + 1, i + 1]))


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

    def test_inconsistent_n(self):
        doc = make_hop()
        doc["contact"] = doc["contact"][:-1]
        self.expect_failure(json.dumps(doc), "contact")

    def test_inconsistent_k(self):
        doc = make_trot(40)
        doc["legs"] = doc["legs"][:3]
        self.expect_failure(json.dumps(doc), "contact")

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


if __name__ == "__main__":
    unittest.main()
