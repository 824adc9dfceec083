// One plan in the scene: its body box, legs, feet and contact-force arrows,
// which move with the time, and its CoM path, reference and footholds, which
// stay.
import * as THREE from 'three';
import { legColor } from './plan_data.js';

const FORCE_COLOR = '#d62728';
const FORCE_LENGTH_PER_WEIGHT = 0.6; // [m] arrow length of a force equal to the robot's weight
const REFERENCE_COLOR = '#555555';

function line(points, material) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(points, 3));
  return new THREE.Line(geometry, material);
}

function knotsAsFloat32(values) {
  return Float32Array.from(values);
}

export class Robot {
  constructor(plan, color) {
    this.plan = plan;
    this.group = new THREE.Group();
    this.moving = new THREE.Group(); // what follows the time; the legend hides the whole group
    this.group.add(this.moving);
    this.attitude = [0, 0, 0];
    this.euler = new THREE.Euler(0, 0, 0, 'ZYX');
    this.buildPaths(color);
    this.buildFootholds();
    this.buildBody(color);
    this.buildLegs();
  }

  buildPaths(color) {
    const plan = this.plan;
    this.group.add(line(knotsAsFloat32(plan.com), new THREE.LineBasicMaterial({ color })));
    if (plan.referenceCom) {
      const reference = line(
        knotsAsFloat32(plan.referenceCom),
        new THREE.LineDashedMaterial({ color: REFERENCE_COLOR, dashSize: 0.03, gapSize: 0.02 }),
      );
      reference.computeLineDistances();
      this.group.add(reference);
    }
  }

  /// Optimized footholds as filled discs, desired ones as rings, in the leg's colour.
  buildFootholds() {
    const footholds = this.plan.footholds;
    if (!footholds.length) return;
    const filled = new THREE.InstancedMesh(
      new THREE.CylinderGeometry(0.018, 0.018, 0.006, 20).rotateX(Math.PI / 2),
      new THREE.MeshLambertMaterial(),
      footholds.length,
    );
    const rings = new THREE.InstancedMesh(
      new THREE.TorusGeometry(0.026, 0.004, 6, 28),
      new THREE.MeshBasicMaterial(),
      footholds.length,
    );
    const matrix = new THREE.Matrix4();
    const color = new THREE.Color();
    footholds.forEach((foothold, j) => {
      color.set(legColor(foothold.leg));
      const [x, y, z] = foothold.position;
      filled.setMatrixAt(j, matrix.makeTranslation(x, y, z + 0.003));
      filled.setColorAt(j, color);
      const [dx, dy, dz] = foothold.desired ?? foothold.position;
      rings.setMatrixAt(j, matrix.makeTranslation(dx, dy, dz + 0.004));
      rings.setColorAt(j, color);
    });
    this.group.add(filled, rings);
  }

  buildBody(color) {
    const [hx, hy, hz] = this.plan.bodyHalf;
    const box = new THREE.BoxGeometry(2 * hx, 2 * hy, 2 * hz);
    this.body = new THREE.Mesh(box, new THREE.MeshLambertMaterial({ color, transparent: true, opacity: 0.85 }));
    this.body.add(new THREE.LineSegments(new THREE.EdgesGeometry(box), new THREE.LineBasicMaterial({ color: '#222' })));
    // The heading: a stripe on the front half of the top.
    const nose = new THREE.Mesh(
      new THREE.BoxGeometry(hx, 0.3 * hy, 0.002),
      new THREE.MeshBasicMaterial({ color: '#f4f1de' }),
    );
    nose.position.set(0.5 * hx, 0, hz + 0.001);
    this.body.add(nose);
    this.moving.add(this.body);
    this.com = new THREE.Mesh(new THREE.SphereGeometry(0.015, 12, 8), new THREE.MeshBasicMaterial({ color: '#111' }));
    this.moving.add(this.com);
  }

  buildLegs() {
    const k = this.plan.k;
    const colors = new Float32Array(6 * k);
    const color = new THREE.Color();
    for (let leg = 0; leg < k; ++leg) {
      color.set(legColor(leg));
      colors.set([color.r, color.g, color.b, color.r, color.g, color.b], 6 * leg);
    }
    const geometry = new THREE.BufferGeometry();
    this.legPositions = new THREE.BufferAttribute(new Float32Array(6 * k), 3);
    this.legPositions.setUsage(THREE.DynamicDrawUsage);
    geometry.setAttribute('position', this.legPositions);
    geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
    this.legs = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ vertexColors: true }));
    this.legs.frustumCulled = false;
    this.moving.add(this.legs);
    this.feet = [];
    this.arrows = [];
    const direction = new THREE.Vector3(0, 0, 1);
    for (let leg = 0; leg < k; ++leg) {
      const foot = new THREE.Mesh(
        new THREE.SphereGeometry(0.02, 14, 10),
        new THREE.MeshLambertMaterial({ color: legColor(leg) }),
      );
      this.feet.push(foot);
      this.moving.add(foot);
      const arrow = new THREE.ArrowHelper(direction, new THREE.Vector3(), 0.1, FORCE_COLOR, 0.04, 0.025);
      this.arrows.push(arrow);
      this.moving.add(arrow);
    }
    this.hip = new THREE.Vector3();
    this.footPoint = new THREE.Vector3();
    this.forceVector = new THREE.Vector3();
  }

  /// Poses everything that moves at time t: the knots (CoM, attitude) and the
  /// feet are interpolated, the forces and contacts are the interval's.
  setTime(t) {
    const plan = this.plan;
    const [i, s] = plan.locate(t);
    const k = plan.k;
    const c = plan.com;
    this.body.position.set(
      c[3 * i] + s * (c[3 * i + 3] - c[3 * i]),
      c[3 * i + 1] + s * (c[3 * i + 4] - c[3 * i + 1]),
      c[3 * i + 2] + s * (c[3 * i + 5] - c[3 * i + 2]),
    );
    const a = plan.attitude(i, [0, 0, 0]);
    const b = plan.attitude(i + 1, this.attitude);
    this.euler.set(a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2]), 'ZYX');
    this.body.quaternion.setFromEuler(this.euler);
    this.body.updateMatrixWorld();
    this.com.position.copy(this.body.position);
    // Feet are per interval: blend towards the next interval's.
    const next = Math.min(i + 1, plan.n - 1);
    const positions = this.legPositions.array;
    for (let leg = 0; leg < k; ++leg) {
      const at = (i * k + leg) * 3;
      const to = (next * k + leg) * 3;
      const f = plan.foot;
      this.footPoint.set(
        f[at] + s * (f[to] - f[at]),
        f[at + 1] + s * (f[to + 1] - f[at + 1]),
        f[at + 2] + s * (f[to + 2] - f[at + 2]),
      );
      this.hip.fromArray(plan.hips[leg]).applyMatrix4(this.body.matrixWorld);
      positions.set([this.hip.x, this.hip.y, this.hip.z, this.footPoint.x, this.footPoint.y, this.footPoint.z], 6 * leg);
      const onGround = plan.contact[i * k + leg] === 1;
      this.feet[leg].position.copy(this.footPoint);
      this.feet[leg].scale.setScalar(onGround ? 1 : 0.6);
      const arrow = this.arrows[leg];
      this.forceVector.fromArray(plan.force, at);
      const length = (this.forceVector.length() / plan.weight) * FORCE_LENGTH_PER_WEIGHT;
      arrow.visible = onGround && length > 1e-3;
      if (arrow.visible) {
        arrow.position.copy(this.footPoint);
        arrow.setDirection(this.forceVector.normalize());
        arrow.setLength(length, Math.min(0.04, 0.4 * length), Math.min(0.025, 0.25 * length));
      }
    }
    this.legPositions.needsUpdate = true;
  }
}
