// The kleg viewer: the plans inlined in the page (the JSON element
// #kleg-plans, an array of {path, solution, robot?}) shown in 3D with a
// timeline; a plan in joint space with its robot's files (robot) shows the
// robot's links too, and a plan with its simulation (simulation) the
// simulated robot over it.
// What a plan names (legs, scenario, solver, paths) reaches the page as text
// (text nodes, textContent), never as markup.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { PlanData, PLAN_COLORS, legColor, planLabels } from './plan_data.js';
import { buildTerrain, gridKey, terrainKey } from './terrain.js';
import { LEG_RADIUS, Robot } from './robot.js';
import { GaitDiagram } from './gait_diagram.js';
import { RobotModel } from './robot_model.js';
import { MEASURED_FORCE_COLOR, SIMULATION_COLOR, Simulation, SimulationData } from './simulation.js';

const SPEEDS = [0.1, 0.25, 0.5, 1, 2];
const SMOOTH_FRAME_MS = 1000 / 45; // playing slower than this lowers the resolution
const LOWEST_RESOLUTION = 0.35; // share of the full pixel ratio it goes down to
const SETTLING_MS = 400; // [ms] not timed after playing starts or the resolution changes
const CONTROLS_MS = 100; // [ms] between two updates of the slider and the clock while playing

/// Whether WebGL draws in software (no GPU): multisampling there costs more than it shows.
function softwareRenderer(renderer) {
  const gl = renderer.getContext();
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = info ? String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL)) : '';
  return /swiftshader|llvmpipe|software/i.test(name);
}

/// The renderer: multisampled on a GPU. The context is made without first
/// (making one is slow in software) and made again with it on a GPU.
function makeRenderer(canvas) {
  const plain = new THREE.WebGLRenderer({ canvas, antialias: false });
  if (softwareRenderer(plain)) return plain;
  plain.dispose();
  plain.forceContextLoss();
  const fresh = canvas.cloneNode();
  canvas.replaceWith(fresh);
  return new THREE.WebGLRenderer({ canvas: fresh, antialias: true });
}

function fail(message) {
  const box = document.getElementById('message');
  box.textContent = `kleg viewer: ${message}`;
  box.hidden = false;
  throw new Error(message);
}

function motionBounds(plans, simulations) {
  const box = new THREE.Box3();
  const point = new THREE.Vector3();
  for (const simulation of simulations)
    if (simulation) for (let i = 0; i <= simulation.data.n; ++i) box.expandByPoint(point.fromArray(simulation.data.com, 3 * i));
  for (const plan of plans) {
    for (let i = 0; i <= plan.n; ++i) box.expandByPoint(point.fromArray(plan.com, 3 * i));
    for (let j = 0; j < plan.feet.length; j += 3) box.expandByPoint(point.fromArray(plan.feet, j));
  }
  return box;
}

class Viewer {
  constructor(entries) {
    this.plans = entries.map(({ solution, path }) => new PlanData(solution, path));
    this.labels = planLabels(entries);
    this.start = Math.min(...this.plans.map((p) => p.start));
    this.end = Math.max(...this.plans.map((p) => p.end));
    this.time = this.start;
    this.playing = false;
    this.speed = 1;
    this.frames = 0; // frames drawn, for the page's frame rate
    this.dirty = true;

    this.renderer = makeRenderer(document.getElementById('scene'));
    const canvas = this.renderer.domElement;
    this.fullRatio = Math.min(window.devicePixelRatio, 2);
    this.renderer.setPixelRatio(this.fullRatio);
    this.frameMs = 0; // the average time between two frames while playing
    this.framesTimed = 0; // frames in that average, since the resolution last changed
    this.settledAt = 0; // when the frames start to count [ms]
    this.controlsShown = 0; // when the slider and the clock were last updated [ms]
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color('#f3f4f6');
    this.scene.add(new THREE.HemisphereLight('#ffffff', '#8a8a7a', 2.2));
    const sun = new THREE.DirectionalLight('#ffffff', 1.6);
    sun.position.set(-2, -3, 5);
    this.scene.add(sun);

    // A plan's simulation, when the page holds one (null otherwise).
    this.simulations = entries.map(({ simulation }, j) =>
      simulation && this.plans[j].q ? new Simulation(new SimulationData(simulation, this.plans[j])) : null);
    const bounds = motionBounds(this.plans, this.simulations);
    this.scene.add(buildTerrain(this.plans[0].terrain, bounds));
    const opacity = this.plans.length > 1 ? 0.6 : 0.85;
    this.robots = this.plans.map((plan, j) => new Robot(plan, PLAN_COLORS[j % PLAN_COLORS.length], opacity));
    for (const robot of this.robots) this.scene.add(robot.group);
    for (const simulation of this.simulations) if (simulation) this.scene.add(simulation.group);

    this.camera = new THREE.PerspectiveCamera(45, 1, 0.01, 200);
    this.camera.up.set(0, 0, 1);
    const center = bounds.getCenter(new THREE.Vector3());
    const size = Math.max(bounds.getSize(new THREE.Vector3()).length(), 1.2);
    this.camera.position.set(center.x - 0.35 * size, center.y - 1.1 * size, center.z + 0.6 * size);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.target.copy(center);
    this.controls.update();
    this.controls.addEventListener('change', () => (this.dirty = true));

    this.buildLegend();
    this.buildTimeline();
    this.modelsLoaded = this.loadModels(entries);
    window.addEventListener('resize', () => this.resize());
    this.resize();
    this.setTime(this.start);
  }

  buildLegend() {
    const legend = document.getElementById('legend');
    this.plans.forEach((plan, j) => {
      const simulation = this.simulations[j];
      const row = document.createElement('label');
      row.className = 'plan';
      const toggle = document.createElement('input');
      toggle.type = 'checkbox';
      toggle.checked = true;
      toggle.addEventListener('change', () => this.showPlan(j, toggle.checked));
      const swatch = document.createElement('span');
      swatch.className = 'swatch';
      swatch.style.background = PLAN_COLORS[j % PLAN_COLORS.length];
      const status = plan.solution.status ? ` (${plan.solution.status})` : '';
      row.append(toggle, swatch, document.createTextNode(this.labels[j] + status));
      legend.append(row);
      if (simulation) legend.append(this.simulationRow(j, simulation));
    });
    const widest = this.plans.reduce((a, b) => (b.k > a.k ? b : a));
    legend.append(
      keyRow('legs', widest.legs.map((name, leg) => ({ colors: [legColor(leg)], text: String(name) }))),
      keyRow('terrain', terrainKey(this.plans[0].terrain)),
    );
    const scale = document.createElement('div');
    scale.className = 'scale';
    scale.textContent = gridKey();
    const keys = document.createElement('div');
    keys.className = 'keys';
    keys.textContent =
      'red arrows: contact forces (weight = 0.6 m) · discs: footholds, rings: desired · dashed: CoM reference';
    legend.append(scale, keys);
    if (this.simulations.some(Boolean)) {
      const measured = document.createElement('div');
      measured.className = 'keys';
      const swatch = document.createElement('span');
      swatch.className = 'swatch';
      swatch.style.background = MEASURED_FORCE_COLOR;
      measured.append(swatch, document.createTextNode('arrows: contact forces measured in the simulation (same scale)'));
      legend.append(measured);
    }
  }

  /// The legend's row of plan j's simulation: its toggle, colour and outcome.
  simulationRow(j, simulation) {
    const row = document.createElement('label');
    row.className = 'simulation';
    const toggle = document.createElement('input');
    toggle.type = 'checkbox';
    toggle.checked = true;
    toggle.id = `show-simulation-${j}`;
    toggle.addEventListener('change', () => this.showSimulation(j, toggle.checked));
    const swatch = document.createElement('span');
    swatch.className = 'swatch';
    swatch.style.background = SIMULATION_COLOR;
    row.append(toggle, swatch, document.createTextNode(simulation.data.outcome));
    return row;
  }

  showSimulation(j, visible) {
    this.simulations[j].group.visible = visible;
    this.dirty = true;
  }

  /// The robots of the plans in joint space, parsed from the page's files
  /// (asynchronously: they are inflated by the browser); then the legend's
  /// toggle between them and the centroidal drawing, and what could not be drawn.
  async loadModels(entries) {
    const notes = [];
    const say = (j, text) => notes.push(this.plans.length > 1 ? `${this.labels[j]}: ${text}` : text);
    await Promise.all(
      entries.map(async ({ robot: files }, j) => {
        if (!files || !this.plans[j].q) return;
        if (files.problem) return say(j, `${files.problem}: the centroidal plan is drawn alone`);
        try {
          const parsed = await RobotModel.parse(files);
          const model = RobotModel.build(parsed, this.plans[j], PLAN_COLORS[j % PLAN_COLORS.length]);
          this.robots[j].attachModel(model);
          if (model.note) say(j, model.note);
          const simulation = this.simulations[j];
          if (simulation) simulation.attachModel(RobotModel.build(parsed, simulation.data, SIMULATION_COLOR));
        } catch (error) {
          say(j, `the robot cannot be drawn (${error.message}): the centroidal plan is drawn alone`);
        }
      }),
    );
    const legend = document.getElementById('legend');
    if (this.robots.some((robot) => robot.model)) {
      const row = document.createElement('label');
      row.className = 'model';
      const toggle = document.createElement('input');
      toggle.type = 'checkbox';
      toggle.checked = true;
      toggle.id = 'show-model';
      toggle.addEventListener('change', () => this.showModels(toggle.checked));
      row.append(toggle, document.createTextNode('robot: the links posed by the joint plan (else the centroidal body and legs; feet, forces and CoM in both)'));
      legend.append(row);
    }
    for (const text of notes) {
      console.warn(`kleg viewer: ${text}`);
      const note = document.createElement('div');
      note.className = 'note';
      note.textContent = text;
      legend.append(note);
    }
    this.setTime(this.time);
  }

  showModels(shown) {
    for (const robot of this.robots) robot.showModel(shown);
    this.dirty = true;
  }

  showPlan(j, visible) {
    this.robots[j].group.visible = visible;
    this.dirty = true;
  }

  buildTimeline() {
    this.playButton = document.getElementById('play');
    this.slider = document.getElementById('time');
    this.clock = document.getElementById('clock');
    const speed = document.getElementById('speed');
    for (const s of SPEEDS) speed.add(new Option(`${s}×`, String(s), s === 1, s === 1));
    speed.addEventListener('change', () => (this.speed = Number(speed.value)));
    this.slider.min = String(this.start);
    this.slider.max = String(this.end);
    this.slider.step = 'any';
    this.slider.addEventListener('input', () => {
      const t = Number(this.slider.value); // before pause() shows the time it stopped at
      this.pause();
      this.setTime(t);
    });
    this.playButton.addEventListener('click', () => (this.playing ? this.pause() : this.play()));
    window.addEventListener('keydown', (event) => {
      // A focused button or list takes the space bar itself.
      if (event.code !== 'Space' || event.target instanceof HTMLSelectElement || event.target instanceof HTMLButtonElement)
        return;
      event.preventDefault();
      this.playing ? this.pause() : this.play();
    });
    this.gait = new GaitDiagram(document.getElementById('gait'), document.getElementById('cursor'), this.plans, this.start, this.end, (t) => {
      this.pause();
      this.setTime(t);
    });
  }

  play() {
    if (this.time >= this.end) this.time = this.start;
    this.playing = true;
    this.framesTimed = 0;
    this.playButton.textContent = '❚❚';
    this.last = performance.now();
    this.settledAt = this.last + SETTLING_MS;
  }

  pause() {
    this.playing = false;
    this.playButton.textContent = '▶';
    this.setResolution(this.fullRatio); // a still picture is drawn sharp
    this.setTime(this.time); // and its controls show the time exactly
  }

  setResolution(ratio) {
    if (ratio === this.renderer.getPixelRatio()) return;
    this.renderer.setPixelRatio(ratio);
    this.resize();
  }

  /// On a slow machine playing draws fewer pixels, down to LOWEST_RESOLUTION,
  /// rather than fewer frames. The frames of the first SETTLING_MS after
  /// playing starts or the resolution changes are slow anyway: they do not count.
  adaptResolution(now, elapsedMs) {
    if (now < this.settledAt) return;
    this.frameMs = this.framesTimed ? 0.8 * this.frameMs + 0.2 * elapsedMs : elapsedMs;
    const ratio = this.renderer.getPixelRatio();
    if (++this.framesTimed >= 4 && this.frameMs > SMOOTH_FRAME_MS && ratio > LOWEST_RESOLUTION * this.fullRatio + 1e-9) {
      this.setResolution(Math.max(0.75 * ratio, LOWEST_RESOLUTION * this.fullRatio));
      this.framesTimed = 0;
      this.settledAt = now + SETTLING_MS;
    }
  }

  setTime(t) {
    this.time = Math.min(Math.max(t, this.start), this.end);
    for (const robot of this.robots) robot.setTime(this.time);
    for (const simulation of this.simulations) simulation?.setTime(this.time);
    // While playing, the slider and the clock follow a few times a second:
    // redrawing them every frame costs a software renderer frames.
    const now = performance.now();
    if (!this.playing || now - this.controlsShown >= CONTROLS_MS) {
      this.slider.value = String(this.time);
      this.clock.textContent = `t = ${this.time.toFixed(2)} s / ${this.end.toFixed(2)} s`;
      this.controlsShown = now;
    }
    this.gait.setTime(this.time);
    this.dirty = true;
  }

  resize() {
    const canvas = this.renderer.domElement;
    const width = canvas.clientWidth;
    const height = canvas.clientHeight;
    if (!width || !height) return;
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / Math.max(height, 1);
    this.camera.updateProjectionMatrix();
    this.gait.resize();
    this.dirty = true;
  }

  frame(now) {
    if (this.playing) {
      this.adaptResolution(now, now - this.last);
      const elapsed = Math.min((now - this.last) / 1000, 0.1);
      this.last = now;
      let t = this.time + elapsed * this.speed;
      if (t > this.end) t = this.start + (t - this.end);
      this.setTime(t);
    }
    if (this.dirty) {
      this.renderer.render(this.scene, this.camera);
      this.dirty = false;
      ++this.frames;
    }
  }

  /// A point of the world on the screen, in CSS pixels {x, y}.
  onScreen(point) {
    const rect = this.renderer.domElement.getBoundingClientRect();
    const p = point.clone().project(this.camera);
    return { x: rect.left + ((p.x + 1) / 2) * rect.width, y: rect.top + ((1 - p.y) / 2) * rect.height };
  }

  /// The body's box on the screen in CSS pixels {x, y, width, height}, for the page's tests.
  bodyOnScreen(j) {
    const body = this.robots[j].body;
    const [hx, hy, hz] = this.robots[j].plan.bodyHalf;
    const corner = new THREE.Vector3();
    let x0 = Infinity;
    let y0 = Infinity;
    let x1 = -Infinity;
    let y1 = -Infinity;
    for (const sx of [-1, 1])
      for (const sy of [-1, 1])
        for (const sz of [-1, 1]) {
          const { x, y } = this.onScreen(corner.set(sx * hx, sy * hy, sz * hz).applyMatrix4(body.matrixWorld));
          (x0 = Math.min(x0, x)), (y0 = Math.min(y0, y)), (x1 = Math.max(x1, x)), (y1 = Math.max(y1, y));
        }
    return { x: x0, y: y0, width: x1 - x0, height: y1 - y0 };
  }

  /// Each leg's tube on the screen: its ends and its width (the tube's
  /// diameter seen at its middle, across the line of sight).
  legsOnScreen(j) {
    return this.robots[j].legs.map((tube) => {
      tube.updateMatrixWorld();
      const from = new THREE.Vector3(0, 0, 0).applyMatrix4(tube.matrixWorld);
      const to = new THREE.Vector3(0, 1, 0).applyMatrix4(tube.matrixWorld);
      const middle = from.clone().lerp(to, 0.5);
      const sight = middle.clone().sub(this.camera.position);
      const across = new THREE.Vector3().crossVectors(sight, to.clone().sub(from)).normalize();
      const a = this.onScreen(middle.clone().addScaledVector(across, LEG_RADIUS));
      const b = this.onScreen(middle.clone().addScaledVector(across, -LEG_RADIUS));
      return { from: this.onScreen(from), to: this.onScreen(to), width: Math.hypot(a.x - b.x, a.y - b.y) };
    });
  }
}

/// A row of the legend: an item a colour (or a shade between two), named as text.
function keyRow(className, items) {
  const row = document.createElement('div');
  row.className = className;
  for (const { colors, text } of items) {
    const item = document.createElement('span');
    const swatch = document.createElement('span');
    swatch.className = 'swatch';
    swatch.style.background = colors.length > 1 ? `linear-gradient(to right, ${colors.join(', ')})` : colors[0];
    item.append(swatch, document.createTextNode(text));
    row.append(item);
  }
  return row;
}

/// The time the URL's fragment asks for (`#t=1.2`, seconds), or null when it
/// asks none; a fragment that is not one is ignored with a warning.
function fragmentTime(hash) {
  if (!hash || hash === '#') return null;
  const match = /^#t=([^&]*)$/.exec(hash);
  let text = '';
  try {
    text = match ? decodeURIComponent(match[1]).trim() : '';
  } catch {
    // a malformed escape: not a time either
  }
  const t = text === '' ? NaN : Number(text);
  if (Number.isFinite(t)) return t;
  console.warn(`kleg viewer: the fragment ${JSON.stringify(hash)} is not #t=SECONDS: ignored`);
  return null;
}

/// Shows the time of the URL's fragment, paused, within the plan's span.
function goToFragment(viewer) {
  const t = fragmentTime(window.location.hash);
  if (t === null) return;
  viewer.pause();
  viewer.setTime(t);
}

function start() {
  let entries;
  try {
    entries = JSON.parse(document.getElementById('kleg-plans').textContent);
  } catch (error) {
    fail(`the plans inlined in this page cannot be read: ${error.message}`);
  }
  if (!Array.isArray(entries) || entries.length === 0) fail('this page holds no plan');
  const viewer = new Viewer(entries);
  goToFragment(viewer);
  window.addEventListener('hashchange', () => goToFragment(viewer));
  const loop = (now) => {
    viewer.frame(now);
    requestAnimationFrame(loop);
  };
  viewer.frame(performance.now());
  // Milliseconds from the start of loading to the first frame drawn.
  const loaded = performance.now();
  window.klegViewer = {
    loadMilliseconds: loaded,
    get frames() { return viewer.frames; },
    get time() { return viewer.time; },
    get start() { return viewer.start; },
    get end() { return viewer.end; },
    get robots() { return viewer.robots.length; },
    /// Resolves once the robots' links are parsed and posed (at once without any).
    modelsLoaded: viewer.modelsLoaded,
    /// Of plan j's robot: the meshes drawn, their world box {min, max} and the
    /// base's position, for the page's tests; null without a robot.
    model: (j) => {
      const model = viewer.robots[j].model;
      if (!model) return null;
      model.group.updateMatrixWorld(true);
      const box = new THREE.Box3().setFromObject(model.robot);
      return {
        meshes: model.count((object) => object.isMesh),
        fileMeshes: model.count((object) => object.isMesh && object.parent.name !== 'shape'),
        lights: model.count((object) => object.isLight || object.isCamera),
        shapes: model.shapes,
        visible: model.group.visible,
        box: { min: box.min.toArray(), max: box.max.toArray() },
        base: model.robot.position.toArray(),
      };
    },
    /// Of plan j's simulation: whether it is shown, the simulated base's
    /// position, its meshes' world box, the measured-force arrows drawn and
    /// the rows the page holds, for the page's tests; null without one.
    simulation: (j) => {
      const simulation = viewer.simulations[j];
      if (!simulation) return null;
      const shown = { visible: simulation.group.visible, rows: simulation.data.n + 1, model: Boolean(simulation.model) };
      if (!simulation.model) return shown;
      const { robot } = simulation.model;
      robot.updateMatrixWorld(true);
      const box = new THREE.Box3().setFromObject(robot);
      return {
        ...shown,
        meshes: simulation.model.count((object) => object.isMesh),
        translucent: simulation.model.count((object) => object.isMesh && object.material.transparent && object.material.opacity < 1),
        base: robot.position.toArray(),
        box: { min: box.min.toArray(), max: box.max.toArray() },
        arrows: simulation.arrowsShown,
      };
    },
    showSimulation: (j, visible) => viewer.showSimulation(j, visible),
    get resolution() { return viewer.renderer.getPixelRatio() / viewer.fullRatio; },
    play: () => viewer.play(),
    pause: () => viewer.pause(),
    setTime: (t) => viewer.setTime(t),
    showPlan: (j, visible) => viewer.showPlan(j, visible),
    bodyOnScreen: (j) => viewer.bodyOnScreen(j),
    /// Where plan j's feet are drawn now, [K][3] in the world, for the page's tests.
    feet: (j) => viewer.robots[j].feet.map((foot) => foot.getWorldPosition(new THREE.Vector3()).toArray()),
    /// Each leg's tube on the screen in CSS pixels: its ends {x, y} and its
    /// width at its middle, for the page's tests.
    legsOnScreen: (j) => viewer.legsOnScreen(j),
    showLegs: (j, visible) => {
      viewer.robots[j].legGroup.visible = visible;
      viewer.dirty = true;
    },
    /// The spacing of the ground's grid lines as drawn [m].
    get gridStep() { return viewer.scene.getObjectByName('ground').material.uniforms.step.value; },
    /// The ground mesh's vertices as [x, y, z, x, y, z, …], for the page's tests.
    groundVertices: () => Array.from(viewer.scene.getObjectByName('ground').geometry.attributes.position.array),
  };
  requestAnimationFrame(loop);
}

start();
