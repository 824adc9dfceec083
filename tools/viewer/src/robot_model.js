// The robot of a plan in joint space: its URDF and mesh files, inlined in the
// page gzip-compressed and base64'd, parsed here (urdf-loader, three.js'
// STL, COLLADA and OBJ loaders) without reaching any file, and posed at every
// time by the plan's joints.base and joints.q. Links whose mesh files the
// page does not hold are drawn as simple shapes: a box for the root link,
// a capsule from a link's origin to each of its child joints, a sphere for
// a link without children (a foot).
import * as THREE from 'three';
import URDFLoader from 'urdf-loader';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import { ColladaLoader } from 'three/examples/jsm/loaders/ColladaLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';

const SHAPE_RADIUS = 0.018; // [m] of a capsule, and of a foot's sphere
const SHAPE_MIN_BOX = 0.04; // [m] the root link's box at least this wide in each direction

/// The bytes of an inlined file: base64 of gzip, inflated by the browser's DecompressionStream.
async function inflate(base64) {
  const text = atob(base64);
  const bytes = new Uint8Array(text.length);
  for (let i = 0; i < text.length; ++i) bytes[i] = text.charCodeAt(i);
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream('gzip'));
  return new Response(stream).arrayBuffer();
}

/// A mesh file as an object of three.js, by its extension.
function parseMesh(name, bytes) {
  const extension = name.toLowerCase().split('.').pop();
  if (extension === 'stl') {
    // The URDF's <material> is applied by the loader's callback below.
    return new THREE.Mesh(new STLLoader().parse(bytes), null);
  }
  const text = new TextDecoder().decode(bytes);
  if (extension === 'dae') {
    const collada = new ColladaLoader().parse(text, '');
    if (!collada) throw new Error('not COLLADA');
    // An exporter's lights and cameras are not the robot's: the scene has its own.
    const extras = [];
    collada.scene.traverse((object) => (object.isLight || object.isCamera) && extras.push(object));
    for (const object of extras) object.removeFromParent();
    return collada.scene;
  }
  if (extension === 'obj') return new OBJLoader().parse(text);
  throw new Error('not STL, COLLADA or OBJ');
}

/// The robot's files parsed: the URDF's text, each mesh as an object to
/// clone, and the files the page cannot draw [{name, problem}].
async function parseFiles(files) {
  const urdf = new TextDecoder().decode(await inflate(files.urdf.gzip));
  const meshes = new Map();
  const missing = [...(files.missing ?? [])];
  for (const mesh of files.meshes ?? []) {
    try {
      meshes.set(mesh.name, parseMesh(mesh.name, await inflate(mesh.gzip)));
    } catch (error) {
      missing.push({ name: mesh.name, problem: `cannot be read: ${error.message}` });
    }
  }
  return { urdf, meshes, missing };
}

/// Simple shapes for a link without its meshes, in the link's frame.
function linkShapes(link, isRoot, material) {
  const children = link.children.filter((child) => child.isURDFJoint);
  const group = new THREE.Group();
  group.name = 'shape';
  if (children.length === 0) {
    group.add(new THREE.Mesh(new THREE.SphereGeometry(SHAPE_RADIUS, 14, 10), material));
    return group;
  }
  if (isRoot) {
    const box = new THREE.Box3().setFromPoints([new THREE.Vector3(), ...children.map((joint) => joint.position)]);
    const size = box.getSize(new THREE.Vector3()).max(new THREE.Vector3(SHAPE_MIN_BOX, SHAPE_MIN_BOX, SHAPE_MIN_BOX));
    const shape = new THREE.Mesh(new THREE.BoxGeometry(size.x, size.y, size.z), material);
    box.getCenter(shape.position);
    group.add(shape);
    return group;
  }
  const up = new THREE.Vector3(0, 1, 0);
  for (const joint of children) {
    const length = joint.position.length();
    if (length < 1e-6) continue;
    const capsule = new THREE.Mesh(new THREE.CapsuleGeometry(SHAPE_RADIUS, length, 4, 10), material);
    capsule.position.copy(joint.position).multiplyScalar(0.5);
    capsule.quaternion.setFromUnitVectors(up, joint.position.clone().divideScalar(length));
    group.add(capsule);
  }
  return group;
}

export class RobotModel {
  /// `files`: the page's robot entry {urdf, meshes, missing}; `plan` its PlanData.
  static async load(files, plan, color) {
    return RobotModel.build(await RobotModel.parse(files), plan, color);
  }

  /// The robot's files parsed once, for one or more models of it (build).
  static parse(files) {
    return parseFiles(files);
  }

  /// A model from parsed files, posed by `plan` (a PlanData, or anything with
  /// its time, n, locate, base, q and jointNames).
  static build(parsed, plan, color) {
    const { urdf, meshes } = parsed;
    const missing = [...parsed.missing];
    const absent = new Set(missing.map((m) => m.name));
    const loader = new URDFLoader();
    // package:// paths come back as written: the names the page holds them by.
    loader.packages = (name) => `package://${name}`;
    loader.loadMeshCb = (path, manager, material, done) => {
      const mesh = meshes.get(path);
      if (!mesh) {
        if (!absent.has(path)) missing.push({ name: path, problem: 'not in the page' });
        absent.add(path);
        return done(null);
      }
      const copy = mesh.clone();
      if (copy.isMesh && copy.material === null) copy.material = material;
      done(copy);
    };
    return new RobotModel(loader.parse(urdf), plan, missing, color);
  }

  constructor(robot, plan, missing, color) {
    this.robot = robot;
    this.plan = plan;
    this.missing = missing;
    this.group = new THREE.Group();
    this.group.name = 'robot model';
    this.group.add(robot);
    // A visual left empty is one whose mesh the page does not hold.
    const material = new THREE.MeshLambertMaterial({ color });
    this.shapes = 0;
    for (const link of Object.values(robot.links)) {
      const visuals = link.children.filter((child) => child.isURDFVisual);
      if (visuals.length && visuals.every((visual) => visual.children.length === 0)) {
        link.add(linkShapes(link, link === robot, material));
        ++this.shapes;
      }
    }
    // The plan's joints by name; a name the URDF lacks is left out, and said.
    const names = plan.jointNames;
    this.joints = [];
    const unknown = [];
    names.forEach((name, column) => {
      const joint = robot.joints[name];
      if (joint) this.joints.push({ joint, column });
      else unknown.push(name);
    });
    if (unknown.length)
      console.warn(`kleg viewer: ${unknown.length} joints of the plan are not in the URDF (the first: ${unknown[0]})`);
    this.from = new THREE.Quaternion();
    this.to = new THREE.Quaternion();
  }

  /// What the page cannot draw of the robot, in one line; empty when it draws all.
  get note() {
    if (!this.missing.length) return '';
    const [first] = this.missing;
    const count = this.missing.length;
    return `${count} mesh file${count === 1 ? '' : 's'} cannot be drawn (the first: ${first.name}: ${first.problem}): those links are drawn as simple shapes`;
  }

  /// Poses the robot at time t: the base pose and the joint angles between two knots.
  setTime(t) {
    const plan = this.plan;
    const [i, s] = plan.locate(t);
    const j = Math.min(i + 1, plan.n);
    const base = plan.base;
    const a = 7 * i;
    const b = 7 * j;
    this.robot.position.set(
      base[a] + s * (base[b] - base[a]),
      base[a + 1] + s * (base[b + 1] - base[a + 1]),
      base[a + 2] + s * (base[b + 2] - base[a + 2]),
    );
    this.from.set(base[a + 3], base[a + 4], base[a + 5], base[a + 6]).normalize();
    this.to.set(base[b + 3], base[b + 4], base[b + 5], base[b + 6]).normalize();
    this.robot.quaternion.slerpQuaternions(this.from, this.to, s);
    const q = plan.q;
    const nj = plan.jointNames.length;
    for (const { joint, column } of this.joints) {
      const from = q[i * nj + column];
      joint.setJointValue(from + s * (q[j * nj + column] - from));
    }
  }

  /// Every mesh drawn in one translucent colour, so that the model reads as
  /// another robot over a plan's (a simulation's).
  tint(color, opacity) {
    const material = new THREE.MeshLambertMaterial({ color, transparent: true, opacity, depthWrite: false });
    this.robot.traverse((object) => {
      if (object.isMesh) object.material = material;
    });
  }

  /// The world position of the link or frame `name` into `out`; null when the URDF has none.
  framePosition(name, out) {
    const frame = this.robot.links[name] ?? this.robot.frames?.[name];
    if (!frame) return null;
    return frame.getWorldPosition(out);
  }

  /// The objects of the robot that `test` holds for (meshes: those of the files and the simple shapes).
  count(test) {
    let count = 0;
    this.robot.traverse((object) => test(object) && ++count);
    return count;
  }
}
