// A plan's simulation (kleg simulate) over the plan: the simulated robot's
// links posed by its base pose and joint angles, drawn translucent in one
// colour, its CoM path, and the contact forces MuJoCo measured as arrows from
// its foot frames. It follows the plan's time: rows at the plan's knots,
// interpolated between them, held at the last row after a fall.
import * as THREE from 'three';
import { flat, locateIn } from './plan_data.js';
import { FORCE_LENGTH_PER_WEIGHT, ForceArrow, line } from './robot.js';

export const SIMULATION_COLOR = '#f08a24';
export const MEASURED_FORCE_COLOR = '#7e22ce';
const SIMULATION_OPACITY = 0.45;

/// The simulation's rows as the robot model reads a trajectory.
export class SimulationData {
  constructor(simulation, plan) {
    this.summary = simulation;
    this.time = Float64Array.from(simulation.time);
    this.n = this.time.length - 1;
    this.k = plan.k;
    this.jointNames = plan.jointNames;
    this.base = flat(simulation.base, 7);
    this.q = flat(simulation.q, plan.jointNames.length);
    this.com = flat(simulation.com, 3);
    this.force = new Float64Array(this.time.length * plan.k * 3);
    simulation.force.forEach((row, i) =>
      row.forEach((f, leg) => this.force.set(f, (i * plan.k + leg) * 3)));
    this.frames = simulation.frames;
    this.weight = plan.weight;
  }

  get start() { return this.time[0]; }
  get end() { return this.time[this.n]; }

  locate(t) {
    return locateIn(this.time, t);
  }

  /// What the legend says of the run: the controller and how it ended.
  get outcome() {
    const s = this.summary;
    const controller = s.controller === 'whole_body_qp' ? 'whole-body QP' : s.controller === 'joint_pd' ? 'joint PD' : s.controller;
    if (s.fell) {
      const when = Number.isFinite(s.fall_time) ? ` at t = ${s.fall_time.toFixed(2)} s` : '';
      return `simulated (${controller}): fell${when}${s.fall_reason ? ` (${s.fall_reason})` : ''}`;
    }
    const error = Number.isFinite(s.com_error_max) ? `, CoM within ${(100 * s.com_error_max).toFixed(1)} cm of the plan` : '';
    return `simulated (${controller}): ran to the end${error}`;
  }
}

export class Simulation {
  constructor(data) {
    this.data = data;
    this.group = new THREE.Group();
    this.group.name = 'simulation';
    this.group.add(line(Float32Array.from(data.com), new THREE.LineBasicMaterial({ color: SIMULATION_COLOR })));
    this.comMarker = new THREE.Mesh(
      new THREE.SphereGeometry(0.015, 12, 8),
      new THREE.MeshLambertMaterial({ color: SIMULATION_COLOR }),
    );
    this.group.add(this.comMarker);
    this.arrows = [];
    this.model = null;
    this.foot = new THREE.Vector3();
    this.forceVector = new THREE.Vector3();
    this.time = data.start;
  }

  /// The simulated robot's links: a model of the plan's URDF posed by the
  /// simulation, and an arrow at each foot frame the URDF has.
  attachModel(model) {
    this.model = model;
    model.tint(SIMULATION_COLOR, SIMULATION_OPACITY);
    model.group.name = 'simulated robot';
    this.group.add(model.group);
    const probe = new THREE.Vector3();
    this.arrows = this.data.frames.map((frame) => {
      if (!model.framePosition(frame, probe)) return null;
      const arrow = new ForceArrow(MEASURED_FORCE_COLOR);
      this.group.add(arrow.group);
      return arrow;
    });
    this.setTime(this.time);
  }

  /// Poses the robot, its CoM and the measured forces at time t.
  setTime(t) {
    this.time = t;
    const data = this.data;
    const [i, s] = data.locate(t);
    const j = Math.min(i + 1, data.n);
    const c = data.com;
    this.comMarker.position.set(
      c[3 * i] + s * (c[3 * j] - c[3 * i]),
      c[3 * i + 1] + s * (c[3 * j + 1] - c[3 * i + 1]),
      c[3 * i + 2] + s * (c[3 * j + 2] - c[3 * i + 2]),
    );
    if (!this.model) return;
    this.model.setTime(t);
    const f = data.force;
    this.arrows.forEach((arrow, leg) => {
      if (!arrow) return;
      const a = (i * data.k + leg) * 3;
      const b = (j * data.k + leg) * 3;
      this.forceVector.set(f[a] + s * (f[b] - f[a]), f[a + 1] + s * (f[b + 1] - f[a + 1]), f[a + 2] + s * (f[b + 2] - f[a + 2]));
      this.model.framePosition(data.frames[leg], this.foot);
      arrow.set(this.foot, this.forceVector, (this.forceVector.length() / data.weight) * FORCE_LENGTH_PER_WEIGHT);
    });
  }

  /// The arrows drawn now, for the page's tests.
  get arrowsShown() {
    return this.arrows.filter((arrow) => arrow?.group.visible).length;
  }
}
