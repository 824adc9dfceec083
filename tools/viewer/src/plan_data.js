// One solution.json as the viewer uses it: the knots and intervals as flat
// arrays, and what the page derives once (the body's size, the hips, the
// heading), so that a frame only interpolates.

export const LEG_COLORS = ['#1b9e77', '#d95f02', '#7570b3', '#e7298a', '#66a61e', '#e6ab02', '#a6761d', '#666666'];
export const PLAN_COLORS = ['#4a6fa5', '#c8553d', '#2a9d8f', '#8d6a9f', '#b08d57', '#5c677d'];

const BODY_FILL = 0.7; // the body's footprint: this share of the nominal feet's box, as in the figures
const BODY_MIN_HALF = 0.04; // [m] half extent of a body whose feet share one point

export function legColor(leg) {
  if (leg < LEG_COLORS.length) return LEG_COLORS[leg];
  const hue = (leg * 0.137) % 1; // beyond eight legs: spread hues
  return `hsl(${Math.round(hue * 360)}, 65%, 45%)`;
}

/// The label of each plan in the legend: solver and model when they tell the
/// plans apart, else the file path.
export function planLabels(entries) {
  const short = entries.map(({ solution: s }) => `${s.scenario ?? 'plan'} · ${s.solver ?? '?'} · ${s.model ?? '?'}`);
  const unique = new Set(short).size === short.length;
  return entries.map((entry, j) => (unique ? short[j] : entry.path));
}

/// In the rising times `time`, the index at or before t and the fraction
/// towards the next one, clamped to the span ([0, 0] with a single time).
export function locateIn(time, t) {
  const n = time.length - 1;
  if (n < 1 || t <= time[0]) return [0, 0];
  if (t >= time[n]) return [n - 1, 1];
  let lo = 0;
  let hi = n;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (time[mid] <= t) lo = mid;
    else hi = mid;
  }
  return [lo, (t - time[lo]) / (time[lo + 1] - time[lo])];
}

export function flat(rows, width) {
  const out = new Float64Array(rows.length * width);
  rows.forEach((row, i) => {
    for (let c = 0; c < width; ++c) out[i * width + c] = row[c];
  });
  return out;
}

function require(solution, key, path) {
  if (solution[key] === undefined || solution[key] === null) throw new Error(`${path}: ${key}: missing`);
  return solution[key];
}

/// Each foot at the knots 0..N as [(N + 1) K 3]: `swing` where the leg is in
/// the air (knot N included), else its foothold, the interval's `foot` (knot
/// N: the last interval's), as the figures draw it. A solution written
/// before `swing` existed has its air feet in `foot` alone.
function knotFeet(swing, foot, n, k, path) {
  if (swing === null) swing = Array.from({ length: n + 1 }, () => new Array(k).fill(null));
  if (!Array.isArray(swing) || swing.length !== n + 1)
    throw new Error(`${path}: swing: expected ${n + 1} knots, found ${Array.isArray(swing) ? swing.length : 'none'}`);
  const feet = new Float64Array((n + 1) * k * 3);
  for (let i = 0; i <= n; ++i) {
    if (!Array.isArray(swing[i]) || swing[i].length !== k)
      throw new Error(`${path}: swing[${i}]: expected ${k} legs`);
    for (let leg = 0; leg < k; ++leg) {
      const air = swing[i][leg];
      if (air !== null && !(Array.isArray(air) && air.length === 3 && air.every(Number.isFinite)))
        throw new Error(`${path}: swing[${i}][${leg}]: expected null or [x, y, z]`);
      const from = (Math.min(i, n - 1) * k + leg) * 3;
      for (let c = 0; c < 3; ++c) feet[(i * k + leg) * 3 + c] = air === null ? foot[from + c] : air[c];
    }
  }
  return feet;
}

export class PlanData {
  constructor(solution, path) {
    this.path = path;
    this.solution = solution;
    this.legs = require(solution, 'legs', path);
    this.time = Float64Array.from(require(solution, 'time', path));
    this.k = this.legs.length;
    this.n = this.time.length - 1;
    if (this.n < 1) throw new Error(`${path}: time: needs at least two knots`);
    this.com = flat(require(solution, 'com', path), 3);
    const foot = require(solution, 'foot', path);
    const force = require(solution, 'force', path);
    const contact = require(solution, 'contact', path);
    for (const [key, value] of [['foot', foot], ['force', force], ['contact', contact]])
      if (value.length !== this.n) throw new Error(`${path}: ${key}: expected ${this.n} intervals, found ${value.length}`);
    this.foot = new Float64Array(this.n * this.k * 3);
    this.force = new Float64Array(this.n * this.k * 3);
    this.contact = new Uint8Array(this.n * this.k);
    for (let i = 0; i < this.n; ++i)
      for (let leg = 0; leg < this.k; ++leg) {
        for (let c = 0; c < 3; ++c) {
          this.foot[(i * this.k + leg) * 3 + c] = foot[i][leg][c];
          this.force[(i * this.k + leg) * 3 + c] = force[i][leg][c];
        }
        this.contact[i * this.k + leg] = contact[i][leg] ? 1 : 0;
      }
    const reference = solution.reference ?? {};
    this.referenceCom = reference.com ? flat(reference.com, 3) : null;
    this.orientation = solution.orientation ? flat(solution.orientation, 3) : null;
    this.referenceYaw = reference.yaw ? Float64Array.from(reference.yaw) : null;
    // The plan in joint space: the joints' angles and the base's pose
    // (position, quaternion x y z w) at each knot, which pose the robot's links.
    const joints = solution.joints ?? null;
    this.jointNames = joints ? joints.names : null;
    this.q = joints ? flat(joints.q, joints.names.length) : null;
    this.base = joints ? flat(joints.base, 7) : null;
    this.feet = knotFeet(solution.swing ?? null, this.foot, this.n, this.k, path);
    this.footholds = solution.footholds ?? [];
    this.terrain = solution.terrain ?? null;
    this.mass = Number(solution.mass ?? 1);
    const g = solution.gravity ?? [0, 0, -9.81];
    this.weight = this.mass * Math.hypot(g[0], g[1], g[2]);
    this.deriveBody();
  }

  get start() { return this.time[0]; }
  get end() { return this.time[this.n]; }

  /// (roll, pitch, yaw) at knot i: the planned orientation, else level at the reference yaw.
  attitude(i, out) {
    if (this.orientation) {
      out[0] = this.orientation[3 * i];
      out[1] = this.orientation[3 * i + 1];
      out[2] = this.orientation[3 * i + 2];
    } else {
      out[0] = 0;
      out[1] = 0;
      out[2] = this.referenceYaw ? this.referenceYaw[i] : 0;
    }
    return out;
  }

  /// The nominal feet in the body frame (the stance feet about the CoM, turned
  /// by the heading, averaged per leg), the body's half extents from them, and
  /// the hips: the nominal feet shrunk to the body's footprint, under it.
  deriveBody() {
    const nominal = [];
    const attitude = [0, 0, 0];
    let hx = 0;
    let hy = 0;
    for (let leg = 0; leg < this.k; ++leg) {
      let sx = 0;
      let sy = 0;
      let count = 0;
      for (let i = 0; i < this.n; ++i) {
        if (!this.contact[i * this.k + leg]) continue;
        const yaw = this.attitude(i, attitude)[2];
        const rx = this.foot[(i * this.k + leg) * 3] - this.com[3 * i];
        const ry = this.foot[(i * this.k + leg) * 3 + 1] - this.com[3 * i + 1];
        sx += Math.cos(yaw) * rx + Math.sin(yaw) * ry;
        sy += -Math.sin(yaw) * rx + Math.cos(yaw) * ry;
        ++count;
      }
      const p = count ? [sx / count, sy / count] : [0, 0];
      nominal.push(p);
      if (count) {
        hx = Math.max(hx, Math.abs(p[0]));
        hy = Math.max(hy, Math.abs(p[1]));
      }
    }
    hx = Math.max(BODY_FILL * hx, BODY_MIN_HALF);
    hy = Math.max(BODY_FILL * hy, BODY_MIN_HALF);
    const hz = Math.max(BODY_MIN_HALF, 0.25 * hx);
    this.bodyHalf = [hx, hy, hz];
    this.hips = nominal.map(([x, y]) => [BODY_FILL * x, BODY_FILL * y, -hz]);
  }

  /// The knot at or before time t and the fraction towards the next one.
  locate(t) {
    return locateIn(this.time, t);
  }

  /// The contact runs of each leg, [first interval, last interval] pairs.
  contactRuns(leg) {
    const runs = [];
    let first = -1;
    for (let i = 0; i <= this.n; ++i) {
      const on = i < this.n && this.contact[i * this.k + leg];
      if (on && first < 0) first = i;
      if (!on && first >= 0) {
        runs.push([first, i - 1]);
        first = -1;
      }
    }
    return runs;
  }
}
