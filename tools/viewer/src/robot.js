// One plan in the scene: its body box, legs (or the robot's links, when the
// plan is in joint space), feet and contact-force arrows, which move with the
// time, and its CoM path, reference and footholds, which stay.
import * as THREE from 'three';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';
import { legColor } from './plan_data.js';

const FORCE_COLOR = '#d62728';
export const FORCE_LENGTH_PER_WEIGHT = 0.6; // [m] arrow length of a force equal to the robot's weight
const REFERENCE_COLOR = '#555555';
const DASH = 0.03; // [m] of the reference's dashes
const GAP = 0.02; // [m] between them

// Shared by every robot; every solid uses the Lambert material and every
// line the basic one, so that the page compiles few shader programs.
const FOOT = new THREE.SphereGeometry(0.02, 14, 10);
const SHAFT = new THREE.CylinderGeometry(0.006, 0.006, 1, 8).translate(0, 0.5, 0);
const HEAD = new THREE.ConeGeometry(0.018, 1, 12).translate(0, -0.5, 0);
// A leg: a tube 1 m long from the origin up y, stretched from hip to foot. A
// mesh, not a line: WebGL draws lines 1 px wide whatever is asked.
export const LEG_RADIUS = 0.008; // [m]
const LEG = new THREE.CylinderGeometry(LEG_RADIUS, LEG_RADIUS, 1, 8, 1, true).translate(0, 0.5, 0);
// Footholds lie flat on the ground: a software renderer's time goes by the
// triangle, and flat shapes take a tenth of those of solids.
const DISC = new THREE.CircleGeometry(0.018, 20);
const RING = new THREE.RingGeometry(0.022, 0.03, 28);
const UP = new THREE.Vector3(0, 1, 0);

/// Turns and places `object`, whose shape runs up its y axis, to run along
/// `direction` from `origin`.
function pointAlong(object, origin, direction) {
  object.position.copy(origin);
  object.quaternion.setFromUnitVectors(UP, direction);
}

/// A contact force: a shaft and a head along the force from the foot.
export class ForceArrow {
  constructor(color = FORCE_COLOR) {
    const material = new THREE.MeshLambertMaterial({ color });
    this.shaft = new THREE.Mesh(SHAFT, material);
    this.head = new THREE.Mesh(HEAD, material);
    this.group = new THREE.Group();
    this.group.add(this.shaft, this.head);
    this.direction = new THREE.Vector3();
  }

  /// Along `force` from `origin`, `length` long; none when too short to see.
  set(origin, force, length) {
    this.group.visible = length > 1e-3;
    if (!this.group.visible) return;
    pointAlong(this.group, origin, this.direction.copy(force).normalize());
    const head = Math.min(0.045, 0.4 * length);
    this.shaft.scale.set(1, length - head, 1);
    this.head.position.y = length;
    this.head.scale.set(1, head, 1);
  }
}

export function line(points, material) {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(points, 3));
  return new THREE.Line(geometry, material);
}

function knotsAsFloat32(values) {
  return Float32Array.from(values);
}

/// A dashed polyline as segments: DASH drawn, GAP left out, along its length.
function dashes(points) {
  const count = points.length / 3;
  const along = new Float64Array(count); // arc length at each point
  for (let i = 1; i < count; ++i)
    along[i] =
      along[i - 1] +
      Math.hypot(points[3 * i] - points[3 * i - 3], points[3 * i + 1] - points[3 * i - 2], points[3 * i + 2] - points[3 * i - 1]);
  const out = [];
  let i = 0; // the segment [i, i + 1] holding the arc length asked for
  const at = (length) => {
    while (i + 2 < count && along[i + 1] < length) ++i;
    const span = along[i + 1] - along[i];
    const s = span > 0 ? Math.min(Math.max((length - along[i]) / span, 0), 1) : 0;
    for (let c = 0; c < 3; ++c) out.push(points[3 * i + c] + s * (points[3 * i + 3 + c] - points[3 * i + c]));
  };
  // Each dash is one straight segment: short enough for the curves drawn.
  for (let start = 0; start < along[count - 1]; start += DASH + GAP) {
    at(start);
    at(Math.min(start + DASH, along[count - 1]));
  }
  return new Float32Array(out);
}

export class Robot {
  /// `opacity` of the body: lower when plans overlay, so that each shows through.
  constructor(plan, color, opacity = 0.85) {
    this.plan = plan;
    this.group = new THREE.Group();
    this.moving = new THREE.Group(); // what follows the time; the legend hides the whole group
    this.group.add(this.moving);
    this.attitude = [[0, 0, 0], [0, 0, 0]]; // (roll, pitch, yaw) at the knots before and after the time
    this.euler = new THREE.Euler(0, 0, 0, 'ZYX');
    this.buildPaths(color);
    this.buildFootholds();
    this.buildBody(color, opacity);
    this.buildLegs();
  }

  buildPaths(color) {
    const plan = this.plan;
    this.group.add(line(knotsAsFloat32(plan.com), new THREE.LineBasicMaterial({ color })));
    if (plan.referenceCom) {
      const reference = new THREE.LineSegments(new THREE.BufferGeometry(), new THREE.LineBasicMaterial({ color: REFERENCE_COLOR }));
      reference.geometry.setAttribute('position', new THREE.BufferAttribute(dashes(plan.referenceCom), 3));
      this.group.add(reference);
    }
  }

  /// Optimized footholds as filled discs, desired ones as rings, in the leg's
  /// colour: one mesh of them all, which stays. Instancing draws far slower
  /// than one plain mesh in a software renderer.
  buildFootholds() {
    const footholds = this.plan.footholds;
    if (!footholds.length) return;
    const color = new THREE.Color();
    const placed = (shape, [x, y, z]) => {
      const geometry = shape.clone().translate(x, y, z);
      const colors = new Float32Array(3 * geometry.attributes.position.count);
      for (let v = 0; v < colors.length; v += 3) color.toArray(colors, v);
      geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
      return geometry;
    };
    const parts = [];
    for (const foothold of footholds) {
      color.set(legColor(foothold.leg));
      const [x, y, z] = foothold.position;
      parts.push(placed(DISC, [x, y, z + 0.006]));
      const [dx, dy, dz] = foothold.desired ?? foothold.position;
      parts.push(placed(RING, [dx, dy, dz + 0.005]));
    }
    this.group.add(new THREE.Mesh(mergeGeometries(parts), new THREE.MeshLambertMaterial({ vertexColors: true })));
    for (const part of parts) part.dispose();
  }

  buildBody(color, opacity) {
    const [hx, hy, hz] = this.plan.bodyHalf;
    const box = new THREE.BoxGeometry(2 * hx, 2 * hy, 2 * hz);
    this.body = new THREE.Mesh(box, new THREE.MeshLambertMaterial({ color, transparent: true, opacity }));
    this.body.add(new THREE.LineSegments(new THREE.EdgesGeometry(box), new THREE.LineBasicMaterial({ color: '#222' })));
    // The heading: a stripe on the front half of the top.
    const nose = new THREE.Mesh(
      new THREE.BoxGeometry(hx, 0.3 * hy, 0.002),
      new THREE.MeshLambertMaterial({ color: '#f4f1de' }),
    );
    nose.position.set(0.5 * hx, 0, hz + 0.001);
    this.body.add(nose);
    this.moving.add(this.body);
    this.com = new THREE.Mesh(new THREE.SphereGeometry(0.015, 12, 8), new THREE.MeshLambertMaterial({ color: '#111' }));
    this.moving.add(this.com);
  }

  buildLegs() {
    const k = this.plan.k;
    this.feet = [];
    this.arrows = [];
    this.legs = []; // a tube a leg, from its hip to its foot
    this.legGroup = new THREE.Group();
    this.moving.add(this.legGroup);
    for (let leg = 0; leg < k; ++leg) {
      const material = new THREE.MeshLambertMaterial({ color: legColor(leg) });
      const tube = new THREE.Mesh(LEG, material);
      this.legs.push(tube);
      this.legGroup.add(tube);
      const foot = new THREE.Mesh(FOOT, material);
      this.feet.push(foot);
      const arrow = new ForceArrow();
      this.arrows.push(arrow);
      this.moving.add(foot, arrow.group);
    }
    this.hip = new THREE.Vector3();
    this.footPoint = new THREE.Vector3();
    this.forceVector = new THREE.Vector3();
    this.legVector = new THREE.Vector3();
  }

  /// The robot's links (a RobotModel), drawn instead of the body and the
  /// legs while shown; the feet, forces, CoM and paths stay either way.
  attachModel(model) {
    this.model = model;
    this.moving.add(model.group);
    this.showModel(true);
  }

  showModel(shown) {
    if (!this.model) return;
    this.model.group.visible = shown;
    this.body.visible = !shown;
    this.legGroup.visible = !shown;
    this.model.setTime(this.time ?? this.plan.start);
  }

  /// Stretches a leg's tube from `hip` to `foot`; none when they meet.
  placeLeg(leg, hip, foot) {
    const tube = this.legs[leg];
    const length = this.legVector.subVectors(foot, hip).length();
    tube.visible = length > 1e-6;
    if (!tube.visible) return;
    pointAlong(tube, hip, this.legVector.divideScalar(length));
    tube.scale.set(1, length, 1);
  }

  /// Poses everything that moves at time t: the knots (CoM, attitude) and the
  /// feet are interpolated, the forces and contacts are the interval's.
  setTime(t) {
    this.time = t;
    if (this.model?.group.visible) this.model.setTime(t);
    const plan = this.plan;
    const [i, s] = plan.locate(t);
    const k = plan.k;
    const c = plan.com;
    this.body.position.set(
      c[3 * i] + s * (c[3 * i + 3] - c[3 * i]),
      c[3 * i + 1] + s * (c[3 * i + 4] - c[3 * i + 1]),
      c[3 * i + 2] + s * (c[3 * i + 5] - c[3 * i + 2]),
    );
    const a = plan.attitude(i, this.attitude[0]);
    const b = plan.attitude(i + 1, this.attitude[1]);
    this.euler.set(a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2]), 'ZYX');
    this.body.quaternion.setFromEuler(this.euler);
    this.body.updateMatrixWorld();
    this.com.position.copy(this.body.position);
    // Feet are at the knots: blend towards the next knot's.
    for (let leg = 0; leg < k; ++leg) {
      const at = (i * k + leg) * 3;
      const to = at + k * 3;
      const f = plan.feet;
      this.footPoint.set(
        f[at] + s * (f[to] - f[at]),
        f[at + 1] + s * (f[to + 1] - f[at + 1]),
        f[at + 2] + s * (f[to + 2] - f[at + 2]),
      );
      this.hip.fromArray(plan.hips[leg]).applyMatrix4(this.body.matrixWorld);
      this.placeLeg(leg, this.hip, this.footPoint);
      const onGround = plan.contact[i * k + leg] === 1;
      this.feet[leg].position.copy(this.footPoint);
      this.feet[leg].scale.setScalar(onGround ? 1 : 0.6);
      const arrow = this.arrows[leg];
      this.forceVector.fromArray(plan.force, at);
      const length = (this.forceVector.length() / plan.weight) * FORCE_LENGTH_PER_WEIGHT;
      arrow.set(this.footPoint, this.forceVector, onGround ? length : 0);
    }
  }
}
