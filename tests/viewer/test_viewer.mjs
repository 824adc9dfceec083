// The viewer page in a real browser: Debian's headless Chromium driven by
// Playwright over pages that `kleg view` writes. It checks that the page
// loads without console errors, draws something, that the robot moves when
// the timeline moves, that an overlay shows two robots, that steps and
// stairs have vertical risers, that a 960-interval plan loads in under
// a second and plays at 30 frames per second or more (both measured by the
// page's own timer, and printed), that the URL's fragment #t= opens it at a
// time, that the legend says what the colours and the grid mean, that the legs
// are drawn several pixels wide, and that names written to run script (in
// a scenario, a folder's path or a solution someone sent) show as text and
// run nothing, the page's Content-Security-Policy refusing what is not its own.
// A Go2 plan in joint space (a solution made here from the trot's, with
// example-robot-data's Go2 standing at every knot) shows the robot's meshes
// where its base is, following the timeline, hidden by the legend's toggle,
// drawn as simple shapes (and said) when its mesh files are nowhere, in
// a page under 10 MB that requests nothing. A Go2 plan simulated by kleg
// simulate shows the simulated robot over it, translucent, at simulate.csv's
// base pose at the knots, moving with the slider, its measured forces drawn,
// hidden by its legend entry.
//
//   KLEG_BINARY=build/bin/kleg KLEG_EXAMPLES_DIR=examples KLEG_ROBOT_PACKAGES=.venv/.../cmeel.prefix/share \
//   KLEG_VIEWER_NODE_MODULES=build/tools/viewer/npm/node_modules node tests/viewer/test_viewer.mjs [NAME_PATTERN [INDEX/COUNT]]
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import crypto from 'node:crypto';
import fs from 'node:fs';
import { createRequire } from 'node:module';
import os from 'node:os';
import path from 'node:path';

const CHROMIUM = process.env.KLEG_CHROMIUM || '/usr/bin/chromium';
const KLEG = process.env.KLEG_BINARY;
const EXAMPLES = process.env.KLEG_EXAMPLES_DIR;
const MODULES = process.env.KLEG_VIEWER_NODE_MODULES;
// Where example-robot-data lies (tools/install-deps.sh puts it in .venv).
const ROBOT_PACKAGES = process.env.KLEG_ROBOT_PACKAGES;
const VIEWPORT = { width: 1280, height: 720 };
const MAX_LOAD_MS = 1000;
const MIN_FPS = 30;

function missing(what) {
  console.error(`test_viewer: ${what} (tools/install-deps.sh installs nodejs, npm and chromium; then rebuild)`);
  process.exit(1);
}

if (!KLEG || !EXAMPLES || !MODULES) missing('KLEG_BINARY, KLEG_EXAMPLES_DIR and KLEG_VIEWER_NODE_MODULES must be set');
const GO2 = path.join(ROBOT_PACKAGES ?? '', 'example-robot-data/robots/go2_description');
if (!ROBOT_PACKAGES || !fs.existsSync(path.join(GO2, 'urdf/go2.urdf')))
  missing(`KLEG_ROBOT_PACKAGES must name the folder holding example-robot-data (${GO2}/urdf/go2.urdf not found)`);
if (!fs.existsSync(CHROMIUM)) missing(`${CHROMIUM} not found`);
let chromium;
try {
  ({ chromium } = createRequire(path.resolve(MODULES, 'index.js'))('playwright-core'));
} catch (error) {
  missing(`playwright-core not found in ${MODULES}: ${error.message}`);
}

const work = fs.mkdtempSync(path.join(os.tmpdir(), 'kleg-viewer-'));

function kleg(...args) {
  return execFileSync(path.resolve(KLEG), args, { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
}

function plan(name, ...overrides) {
  return planExample('quadruped_trot', name, ...overrides);
}

function planExample(example, name, ...overrides) {
  const out = path.join(work, name);
  kleg('plan', path.join(EXAMPLES, `${example}.yaml`), '--out', out, '--no-plots', '--quiet', ...overrides);
  return path.join(out, 'solution.json');
}

function view(page, ...solutions) {
  const out = path.join(work, page);
  kleg('view', ...solutions, '--out', out);
  return out;
}

const tests = [];
const test = (name, body) => tests.push({ name, body });

/// Opens a page (at a URL fragment such as '#t=1'), failing on any console
/// error or uncaught exception; its console warnings and the URLs it
/// requests are kept too.
async function open(browser, file, fragment = '') {
  const page = await browser.newPage({ viewport: VIEWPORT });
  const errors = [];
  const warnings = [];
  page.on('console', (message) => {
    if (message.type() === 'error') errors.push(message.text());
    if (message.type() === 'warning') warnings.push(message.text());
  });
  page.on('pageerror', (error) => errors.push(error.message));
  const requests = [];
  page.on('request', (request) => requests.push(request.url()));
  page.requests = requests;
  await page.goto(`file://${file}${fragment}`);
  await page.waitForFunction(() => window.klegViewer !== undefined, null, { timeout: 10000 });
  page.errors = errors;
  page.warnings = warnings;
  return page;
}

const nextFrames = (page) =>
  page.evaluate(() => new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done))));

/// Runs `measure` over the RGBA pixels of PNG images, decoded by the browser
/// itself in a blank page; returns what it returns.
async function overPixels(browser, pngs, measure) {
  const page = await browser.newPage();
  const result = await page.evaluate(
    async ({ images, body }) => {
      const decoded = [];
      for (const base64 of images) {
        const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
        const image = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
        const context = new OffscreenCanvas(image.width, image.height).getContext('2d');
        context.drawImage(image, 0, 0);
        decoded.push(context.getImageData(0, 0, image.width, image.height));
      }
      return new Function('images', body)(decoded);
    },
    { images: pngs.map((png) => png.toString('base64')), body: `return (${measure.toString()})(images);` },
  );
  await page.close();
  return result;
}

/// How many colours an image has, and the share of its pixels unlike its top-left one.
const colourStats = ([image]) => {
  const rgba = image.data;
  const colors = new Set();
  let unlike = 0;
  for (let p = 0; p < rgba.length; p += 4) {
    colors.add((rgba[p] >> 3) * 1024 + (rgba[p + 1] >> 3) * 32 + (rgba[p + 2] >> 3));
    if (Math.abs(rgba[p] - rgba[0]) + Math.abs(rgba[p + 1] - rgba[1]) + Math.abs(rgba[p + 2] - rgba[2]) > 24) ++unlike;
  }
  return { width: image.width, height: image.height, colors: colors.size, share: unlike / (rgba.length / 4) };
};

/// The share of pixels that differ by more than a little between two images of one size.
const changedShare = ([a, b]) => {
  if (a.data.length !== b.data.length) return -1;
  let changed = 0;
  for (let p = 0; p < a.data.length; p += 4) {
    const d = Math.abs(a.data[p] - b.data[p]) + Math.abs(a.data[p + 1] - b.data[p + 1]) + Math.abs(a.data[p + 2] - b.data[p + 2]);
    if (d > 24) ++changed;
  }
  return changed / (a.data.length / 4);
};

/// The smallest clip holding every box, within the viewport.
function union(...boxes) {
  const x0 = Math.max(0, Math.floor(Math.min(...boxes.map((b) => b.x))) - 4);
  const y0 = Math.max(0, Math.floor(Math.min(...boxes.map((b) => b.y))) - 4);
  const x1 = Math.min(VIEWPORT.width, Math.ceil(Math.max(...boxes.map((b) => b.x + b.width))) + 4);
  const y1 = Math.min(VIEWPORT.height, Math.ceil(Math.max(...boxes.map((b) => b.y + b.height))) + 4);
  assert.ok(x1 - x0 > 8 && y1 - y0 > 8, `the body is off the screen: ${JSON.stringify(boxes)}`);
  return { x: x0, y: y0, width: x1 - x0, height: y1 - y0 };
}

const trot = plan('trot');
const pointMass = plan('point_mass', '--set', 'model=point_mass');
const fine = plan('fine', '--set', 'gait.dt=0.0025');
const single = view('single.html', trot);
const overlay = view('overlay.html', trot, pointMass);
const large = view('large.html', fine);

test('the page loads without console errors and draws the scene', async (browser) => {
  const page = await open(browser, single);
  await nextFrames(page);
  const { width, height, colors, share } = await overPixels(browser, [await page.locator('#scene').screenshot()], colourStats);
  console.log(`  canvas ${width}x${height}: ${colors} colours, ${(100 * share).toFixed(1)}% unlike the corner`);
  assert.ok(colors > 30, `the canvas has ${colors} colours: blank`);
  assert.ok(share > 0.1, `only ${(100 * share).toFixed(1)}% of the canvas differs from its corner: blank`);
  assert.equal(await page.locator('#legend .plan').count(), 1);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the robot moves when the timeline moves', async (browser) => {
  const page = await open(browser, single);
  const { start, end } = await page.evaluate(() => ({ start: klegViewer.start, end: klegViewer.end }));
  const later = start + 0.6 * (end - start);
  const slider = page.locator('#time');
  await slider.fill(String(start));
  await nextFrames(page);
  const before = await page.evaluate(() => klegViewer.bodyOnScreen(0));
  const shot = async (clip) => page.screenshot({ clip });
  await slider.fill(String(later));
  await nextFrames(page);
  const after = await page.evaluate(() => klegViewer.bodyOnScreen(0));
  assert.ok(Math.abs(await page.evaluate(() => klegViewer.time) - later) < 1e-6, 'the slider did not set the time');
  const clip = union(before, after);
  const atLater = await shot(clip);
  await slider.fill(String(start));
  await nextFrames(page);
  const atStart = await shot(clip);
  const share = await overPixels(browser, [atStart, atLater], changedShare);
  console.log(`  body moved by ${(after.x - before.x).toFixed(0)} px; ${(100 * share).toFixed(1)}% of its region changed`);
  assert.ok(share > 0.05, `the body's region changed in ${(100 * share).toFixed(2)}% of its pixels`);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the feet follow swing at the knots, knot N included, and blend between knots', async (browser) => {
  // Optimized swings with no settle at the end: two legs are in the air at knot N.
  const file = plan('swing_end', '--set', 'robot.swing=optimized', '--set', 'gait.pattern.settle=0');
  const solution = JSON.parse(fs.readFileSync(file, 'utf8'));
  const n = solution.time.length - 1;
  // The page holds the numbers to 6 significant digits.
  const footAt = (i) => solution.swing[i].map((air, leg) =>
    (air ?? solution.foot[Math.min(i, n - 1)][leg]).map((v) => Number(v.toPrecision(6))));
  assert.ok(solution.swing[n].some((air) => air !== null), 'no leg in the air at knot N');
  const page = await open(browser, view('swing_end.html', file));
  await page.evaluate(() => klegViewer.pause());
  const near = (shown, expected, what) =>
    shown.forEach((p, leg) => p.forEach((v, c) =>
      assert.ok(Math.abs(v - expected[leg][c]) < 1e-9, `${what}, leg ${leg}: ${p} is not ${expected[leg]}`)));
  const air = [...solution.swing.keys()].filter((i) => solution.swing[i].some((p) => p !== null));
  let checked = 0;
  for (const i of [...air.filter((_, j) => j % 9 === 0), n]) {
    await page.evaluate((t) => klegViewer.setTime(t), solution.time[i]);
    near(await page.evaluate(() => klegViewer.feet(0)), footAt(i), `knot ${i}`);
    ++checked;
  }
  const i = air[Math.floor(air.length / 2)];
  await page.evaluate((t) => klegViewer.setTime(t), 0.5 * (solution.time[i] + solution.time[i + 1]));
  const [a, b] = [footAt(i), footAt(i + 1)];
  near(await page.evaluate(() => klegViewer.feet(0)), a.map((p, leg) => p.map((v, c) => 0.5 * (v + b[leg][c]))),
    `between knots ${i} and ${i + 1}`);
  console.log(`  ${checked} knots and one midpoint: the feet are swing's, in contact the footholds`);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('play, pause, the gait diagram and the mouse work the page', async (browser) => {
  const page = await open(browser, single);
  const time = () => page.evaluate(() => klegViewer.time);
  const { start, end } = await page.evaluate(() => ({ start: klegViewer.start, end: klegViewer.end }));
  await page.click('#play');
  await page.waitForTimeout(400);
  await page.click('#play');
  const paused = await time();
  assert.ok(paused > start, `playing did not move the time from ${start}`);
  await page.waitForTimeout(200);
  assert.equal(await time(), paused, 'the time moved while paused');
  assert.equal(await page.textContent('#play'), '▶');

  // A click in the middle of the gait diagram's time axis goes to the middle of the plan.
  const gait = await page.locator('#gait').boundingBox();
  const label = 64; // the width of the leg names
  await page.mouse.click(gait.x + label + 0.5 * (gait.width - label), gait.y + gait.height / 2);
  const middle = start + 0.5 * (end - start);
  assert.ok(Math.abs((await time()) - middle) < 0.02 * (end - start), `the gait diagram went to ${await time()}, not ${middle}`);
  assert.match(await page.textContent('#clock'), new RegExp(`t = ${middle.toFixed(2)} s`));

  // Dragging orbits the camera, the wheel zooms: the whole picture changes.
  const scene = page.locator('#scene');
  const box = await scene.boundingBox();
  const before = await scene.screenshot();
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 160, box.y + box.height / 2 + 40, { steps: 8 });
  await page.mouse.up();
  await nextFrames(page);
  const orbited = await scene.screenshot();
  await page.mouse.wheel(0, -600);
  await page.waitForTimeout(150);
  await nextFrames(page);
  const zoomed = await scene.screenshot();
  const [turned, closer] = [
    await overPixels(browser, [before, orbited], changedShare),
    await overPixels(browser, [orbited, zoomed], changedShare),
  ];
  console.log(`  orbiting changed ${(100 * turned).toFixed(1)}% of the canvas, zooming ${(100 * closer).toFixed(1)}%`);
  assert.ok(turned > 0.05, 'dragging did not turn the view');
  assert.ok(closer > 0.05, 'the wheel did not zoom');
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('an overlay shows two robots, each one hidden by its legend entry', async (browser) => {
  const page = await open(browser, overlay);
  assert.equal(await page.evaluate(() => klegViewer.robots), 2);
  assert.equal(await page.locator('#legend .plan').count(), 2);
  await page.evaluate(() => klegViewer.setTime(klegViewer.start + 0.5 * (klegViewer.end - klegViewer.start)));
  await nextFrames(page);
  for (const j of [0, 1]) {
    const clip = union(await page.evaluate((k) => klegViewer.bodyOnScreen(k), j));
    const shown = await page.screenshot({ clip });
    const toggle = page.locator('#legend .plan input').nth(j);
    await toggle.uncheck();
    await nextFrames(page);
    const hidden = await page.screenshot({ clip });
    await toggle.check();
    await nextFrames(page);
    const share = await overPixels(browser, [shown, hidden], changedShare);
    console.log(`  robot ${j + 1}: hiding it changes ${(100 * share).toFixed(1)}% of its region`);
    assert.ok(share > 0.05, `robot ${j + 1} is not drawn: hiding it changed ${(100 * share).toFixed(2)}% of its region`);
  }
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the URL fragment #t= opens the page paused at that time, within the plan', async (browser) => {
  const times = JSON.parse(fs.readFileSync(trot, 'utf8')).time;
  const [start, end] = [times[0], times[times.length - 1]];
  const inside = Number((start + 0.4 * (end - start)).toFixed(3));
  const shows = async (page, fragment, time) => {
    const shown = await page.evaluate(() => klegViewer.time);
    assert.ok(Math.abs(shown - time) < 1e-9, `${fragment}: the page shows t = ${shown}, not ${time}`);
    assert.equal(await page.textContent('#clock'), `t = ${time.toFixed(2)} s / ${end.toFixed(2)} s`, fragment);
    assert.equal(Number(await page.inputValue('#time')), shown, `${fragment}: the slider`);
    assert.equal(await page.textContent('#play'), '▶', `${fragment}: not paused`);
  };
  const warnings = (page) => page.warnings.filter((w) => w.includes('fragment')).length;
  // Opened at a fragment: the time in the plan, past its end clamped, none, not a time.
  const opened = [
    { fragment: `#t=${inside}`, time: inside, warns: 0 },
    { fragment: `#t=${end + 5}`, time: end, warns: 0 },
    { fragment: '', time: start, warns: 0 },
    { fragment: '#t=abc', time: start, warns: 1 },
  ];
  for (const { fragment, time, warns } of opened) {
    const page = await open(browser, single, fragment);
    await nextFrames(page);
    await shows(page, fragment, time);
    await page.waitForTimeout(150);
    assert.equal(await page.evaluate(() => klegViewer.time), time, `${fragment}: the time moved`);
    assert.equal(warnings(page), warns, `${fragment}: warnings ${page.warnings}`);
    assert.deepEqual(page.errors, [], fragment);
    await page.close();
  }
  // Changed on an open page, while it plays: a time pauses it there, anything else is ignored with a warning.
  const page = await open(browser, single);
  await page.click('#play');
  const changed = [
    { fragment: `#t=${inside}`, time: inside },
    { fragment: '#t=-3', time: start },
    ...['#t=', '#t=1e999', '#time=1', '#t=1&x=2', '#t=%E0%A4%A', '#t=1.5s'].map((fragment) => ({ fragment, time: start, warns: true })),
  ];
  for (const { fragment, time, warns } of changed) {
    const before = warnings(page);
    await page.evaluate((hash) => (window.location.hash = hash), fragment);
    await page.waitForFunction((hash) => window.location.hash === hash, fragment);
    await nextFrames(page);
    await shows(page, fragment, time);
    assert.equal(warnings(page) - before, warns ? 1 : 0, `${fragment}: warnings ${page.warnings}`);
  }
  assert.deepEqual(page.errors, []);
  console.log(`  ${opened.length + changed.length} fragments; #t=${inside} shows t = ${inside.toFixed(2)} s`);
  await page.close();
});

/// The legend's items of a row (legs or terrain): their text and their swatch's colours.
const legendRow = (page, row) =>
  page.evaluate(
    (selector) =>
      Array.from(document.querySelectorAll(selector), (item) => {
        const style = getComputedStyle(item.querySelector('.swatch'));
        return { text: item.textContent, color: style.backgroundColor, image: style.backgroundImage };
      }),
    `#legend .${row} > span`,
  );

/// Metres as the legend writes them: 2 decimals, and no "-0.00".
const metres = (value) => value.toFixed(2).replace(/^-(0\.00)$/, '$1');

test('the legend says what the terrain colours, the legs and the grid mean', async (browser) => {
  const heights = (solution) => JSON.parse(fs.readFileSync(solution, 'utf8')).terrain.samples.height.flat();
  const gap = planExample('gap', 'gap');
  const heightmap = planExample('heightmap', 'heightmap');
  const noGo = planExample('no_go_field', 'no_go_legend');
  const [lo, hi] = [Math.min(...heights(heightmap)), Math.max(...heights(heightmap))];
  assert.ok(hi - lo > 0.01, 'the heightmap example is level');
  const expected = [
    { file: single, terrain: [`level ground at ${metres(Math.max(...heights(trot)))} m`] },
    { file: view('gap.html', gap), terrain: [/^level ground at/, 'gap: no foothold'] },
    { file: view('heightmap.html', heightmap), terrain: [`ground ${metres(lo)} m to ${metres(hi)} m high`] },
    { file: view('no_go.html', noGo), terrain: [/^(level )?ground/, 'no-go region'] },
  ];
  for (const { file, terrain } of expected) {
    const page = await open(browser, file);
    const items = await legendRow(page, 'terrain');
    const name = path.basename(file);
    console.log(`  ${name}: ${items.map((item) => item.text).join(' · ')}`);
    assert.equal(items.length, terrain.length, `${name}: ${JSON.stringify(items)}`);
    terrain.forEach((text, j) =>
      typeof text === 'string' ? assert.equal(items[j].text, text, name) : assert.match(items[j].text, text, name),
    );
    const find = (text) => items.find((item) => item.text === text);
    if (find('gap: no foothold')) assert.equal(find('gap: no foothold').color, 'rgb(201, 106, 99)', 'the gap is not red');
    if (find('no-go region')) assert.equal(find('no-go region').color, 'rgb(209, 73, 91)', 'the no-go region is not red');
    if (items[0].text.endsWith('m high')) assert.match(items[0].image, /linear-gradient/, 'the heights show no shade');
    // Each leg its own colour.
    const legs = await legendRow(page, 'legs');
    assert.equal(new Set(legs.map((leg) => leg.color)).size, legs.length, `${name}: legs share a colour`);
    // The scale: the spacing of the grid as the ground's shader draws it.
    const step = await page.evaluate(() => klegViewer.gridStep);
    assert.equal(step, 0.1);
    assert.equal(await page.textContent('#legend .scale'), `grid: a line every ${step} m, a darker one every 1 m`);
    assert.deepEqual(page.errors, [], name);
    await page.close();
  }
});

test('the legs are tubes several pixels wide, not 1-pixel lines', async (browser) => {
  const page = await open(browser, single);
  await page.evaluate(() => klegViewer.setTime(klegViewer.start + 0.3 * (klegViewer.end - klegViewer.start)));
  await nextFrames(page);
  const legs = await page.evaluate(() => klegViewer.legsOnScreen(0));
  const points = legs.flatMap(({ from, to }) => [from, to]).map(({ x, y }) => ({ x, y, width: 0, height: 0 }));
  const clip = union(...points);
  const shown = await page.screenshot({ clip });
  await page.evaluate(() => klegViewer.showLegs(0, false));
  await nextFrames(page);
  const hidden = await page.screenshot({ clip });
  const share = await overPixels(browser, [shown, hidden], changedShare);
  const changed = share * clip.width * clip.height;
  const length = legs.reduce((sum, { from, to }) => sum + Math.hypot(to.x - from.x, to.y - from.y), 0);
  const widths = legs.map((leg) => leg.width);
  console.log(`  legs ${widths.map((w) => w.toFixed(1)).join(', ')} px wide; hiding them changes ${changed.toFixed(0)} px over ${length.toFixed(0)} px of legs`);
  for (const width of widths) assert.ok(width >= 2, `a leg ${width.toFixed(2)} px wide`);
  // Drawn pixels a pixel of leg length: a 1-pixel line has about 1 (less where the body hides it).
  assert.ok(changed >= 2 * length, `hiding the legs changes ${changed.toFixed(0)} px over ${length.toFixed(0)} px of legs: thin lines`);
  assert.deepEqual(page.errors, []);
  await page.close();
});

// One leg, eight legs, a turning rigid body (orientation), a heightmap with no-go regions.
const KINDS = ['hopper_hop', 'octopod_alternating', 'quadruped_turn', 'no_go_field'];

test('plans of every kind show without errors', async (browser) => {
  for (const example of KINDS) {
    const page = await open(browser, view(`${example}.html`, planExample(example, example)));
    await page.evaluate(() => klegViewer.setTime(0.5 * (klegViewer.start + klegViewer.end)));
    await nextFrames(page);
    const legs = await page.locator('#legend .legs > span').count();
    const expected = JSON.parse(fs.readFileSync(path.join(work, example, 'solution.json'), 'utf8')).legs.length;
    console.log(`  ${example}: ${legs} legs`);
    assert.equal(legs, expected, `${example}: the legend's legs`);
    assert.deepEqual(page.errors, [], example);
    await page.close();
  }
});

// Two terrains with edges, each given here so that the test knows them.
const STEPPED = [
  { example: 'step_up', terrain: { type: 'step', x: 0.5, rise: 0.1, run: 0, steps: 1 }, set: '{type: step, x: 0.5, height: 0.1}' },
  { example: 'stairs', terrain: { type: 'stairs', x: 0.4, rise: 0.07, run: 0.35, steps: 3 }, set: '{type: stairs, x: 0.4, rise: 0.07, run: 0.35, steps: 3}' },
];

test('steps and stairs are drawn with flat treads and vertical risers at their edges', async (browser) => {
  for (const { example, terrain, set } of STEPPED) {
    const solution = planExample(example, example, '--set', `environment.terrain=${set}`);
    const samples = JSON.parse(fs.readFileSync(solution, 'utf8')).terrain.samples;
    const cell = samples.x[1] - samples.x[0];
    const page = await open(browser, view(`${example}.html`, solution));
    const vertices = await page.evaluate(() => klegViewer.groundVertices());
    const treads = Array.from({ length: terrain.steps + 1 }, (_, k) => k * terrain.rise);
    // Every vertex on a tread: no height blended between two.
    for (let v = 2; v < vertices.length; v += 3)
      assert.ok(treads.some((h) => Math.abs(vertices[v] - h) < 1e-6), `${example}: a vertex at height ${vertices[v]}, on no tread`);
    // A riser: vertices at one (x, y) one rise apart, along every row of samples.
    const heights = new Map();
    for (let v = 0; v < vertices.length; v += 3) {
      const key = `${vertices[v].toFixed(6)} ${vertices[v + 1].toFixed(6)}`;
      heights.set(key, [...(heights.get(key) ?? []), vertices[v + 2]]);
    }
    const risers = new Map(); // x -> rows it stands on
    for (const [key, zs] of heights) {
      const rise = Math.max(...zs) - Math.min(...zs);
      if (rise < 1e-6) continue;
      assert.ok(Math.abs(rise - terrain.rise) < 1e-6, `${example}: a riser of ${rise} m, not ${terrain.rise} m`);
      const x = key.split(' ')[0];
      risers.set(x, (risers.get(x) ?? 0) + 1);
    }
    const edges = [...risers.keys()].map(Number).sort((a, b) => a - b);
    console.log(`  ${example}: risers at x = ${edges.map((x) => x.toFixed(3)).join(', ')} m`);
    assert.equal(edges.length, terrain.steps, `${example}: ${edges.length} risers, not ${terrain.steps}`);
    edges.forEach((x, k) => {
      const edge = terrain.x + k * terrain.run;
      assert.ok(Math.abs(x - edge) <= cell, `${example}: riser ${k + 1} at x = ${x}, more than a sample cell from the edge at ${edge}`);
    });
    for (const [x, rows] of risers) assert.equal(rows, samples.y.length, `${example}: the riser at x = ${x} misses rows`);
    assert.deepEqual(page.errors, [], example);
    await page.close();
  }
});

// Speed is measured and printed, not asserted: the machine is shared, and a
// busy core makes any bound a coin toss. The targets are printed beside it.
test('a 960-interval plan loads and plays; its load time and frame rate are printed', async (browser) => {
  const intervals = JSON.parse(fs.readFileSync(fine, 'utf8')).time.length - 1;
  assert.equal(intervals, 960);
  // The best of three loads: the machine is shared, and one load can lose
  // its core to another process for longer than the page takes.
  let load = Infinity;
  for (let attempt = 0; attempt < 2; ++attempt) {
    const trial = await open(browser, large);
    load = Math.min(load, await trial.evaluate(() => klegViewer.loadMilliseconds));
    assert.deepEqual(trial.errors, []);
    await trial.close();
  }
  const page = await open(browser, large);
  load = Math.min(load, await page.evaluate(() => klegViewer.loadMilliseconds));
  // Counted after a second of playing (the first frames compile and settle),
  // over two windows of 1.5 s: the better one, since the machine is shared.
  const [windows, resolution] = await page.evaluate(
    () =>
      new Promise((done) => {
        klegViewer.play();
        const rates = [];
        const count = () => {
          const frames = klegViewer.frames;
          const begin = performance.now();
          setTimeout(() => {
            rates.push(((klegViewer.frames - frames) * 1000) / (performance.now() - begin));
            if (rates.length < 2) count();
            else done([rates, klegViewer.resolution]);
          }, 1500);
        };
        setTimeout(count, 1000);
      }),
  );
  const fps = Math.max(...windows);
  const moved = await page.evaluate(() => klegViewer.time > klegViewer.start);
  console.log(`  960 intervals (${(fs.statSync(large).size / 1e6).toFixed(1)} MB page): loaded in ${load.toFixed(0)} ms, plays at ${windows.map((w) => w.toFixed(1)).join(' and ')} frames per second (at ${(100 * resolution).toFixed(0)}% resolution)`);
  console.log(`  targets: loading under ${MAX_LOAD_MS} ms (${load < MAX_LOAD_MS ? 'met' : 'missed'}), ${MIN_FPS} frames per second (${fps >= MIN_FPS ? 'met' : 'missed'})`);
  assert.ok(moved, 'playing did not advance the time');
  assert.ok(Number.isFinite(load) && load > 0, `no load time: ${load}`);
  assert.ok(fps > 0, 'no frame was drawn while playing');
  assert.deepEqual(page.errors, []);
});

// Names that would run script if they reached the page as markup, end or
// comment out its script elements, or break a line of JavaScript. Each that
// could run sets window.pwned or the title.
const HOSTILE = [
  '<img src=x onerror="window.pwned=1">',
  '<svg onload="window.pwned=2"></svg>',
  '</script><script>window.pwned=3</script>',
  '<!--<script>',
  '<![CDATA[</script><script>window.pwned=4</script>]]>',
  'line\u2028separator\u2029paragraph',
  '"quoted" & \'single\' &amp; &lt;',
  '<script>document.title="pwned"</script>',
];

/// The corpus as a YAML double-quoted scalar: JSON's, with the line separators escaped.
const yamlString = (text) => JSON.stringify(text).replace(/\u2028/g, '\\u2028').replace(/\u2029/g, '\\u2029');

/// Opens a page of hostile names and checks what must hold on every one:
/// none of their script ran, the viewer's did and drew, nothing was refused.
async function openHostile(browser, file) {
  const page = await open(browser, file);
  await nextFrames(page);
  const state = await page.evaluate(() => ({
    pwned: window.pwned,
    title: document.title,
    frames: klegViewer.frames,
    canvases: document.querySelectorAll('canvas#scene').length,
    scripts: document.scripts.length,
  }));
  assert.equal(state.pwned, undefined, 'a name ran as script');
  assert.equal(state.title, 'kleg plan', 'a name changed the title');
  assert.ok(state.frames > 0, 'the viewer drew no frame');
  assert.equal(state.canvases, 1);
  assert.equal(state.scripts, 2, 'the page has other script elements than its own two');
  const { colors } = await overPixels(browser, [await page.locator('#scene').screenshot()], colourStats);
  assert.ok(colors > 30, `the canvas has ${colors} colours: blank`);
  return page;
}

test('names from a scenario and a folder show as text and run nothing (kleg plan)', async (browser) => {
  // Every name of the corpus at once as the scenario's name, and some in the output folder's path.
  const name = HOSTILE.join(' ');
  const scenario = path.join(work, 'hostile.yaml');
  const trot = fs.readFileSync(path.join(EXAMPLES, 'quadruped_trot.yaml'), 'utf8');
  fs.writeFileSync(scenario, trot.replace(/^name: .*$/m, `name: ${yamlString(name)}`));
  // A file name holds no slash and at most 255 bytes: those of the corpus that fit.
  const folder = path.join(work, [3, 0, 1, 5, 6].map((k) => HOSTILE[k].replace(/\//g, '')).join(' '));
  kleg('plan', scenario, '--out', folder, '--plots', 'view', '--quiet');
  const solution = JSON.parse(fs.readFileSync(path.join(folder, 'solution.json'), 'utf8'));
  assert.equal(solution.scenario, name, 'the scenario name was not kept');
  const page = await openHostile(browser, path.join(folder, 'plan.html'));
  const label = await page.locator('#legend .plan').textContent();
  assert.equal(label, `${name} · ${solution.solver} · ${solution.model} (${solution.status})`);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('names from a solution someone sent show as text and run nothing (kleg view)', async (browser) => {
  const octopod = JSON.parse(fs.readFileSync(planExample('octopod_alternating', 'octopod'), 'utf8'));
  assert.equal(octopod.legs.length, HOSTILE.length);
  // Two copies with one scenario, solver and model: the legend names them by their paths.
  const solutions = ['<!--<script> one', '<img src=x onerror="window.pwned=5"> two'].map((folder) => {
    // Hostile wherever the schema admits any text; model and status are names it lists.
    const sent = { ...octopod, legs: HOSTILE, scenario: HOSTILE[3], solver: HOSTILE[2] };
    fs.mkdirSync(path.join(work, folder));
    const file = path.join(work, folder, 'solution.json');
    fs.writeFileSync(file, JSON.stringify(sent));
    return file;
  });
  const page = await openHostile(browser, view('sent.html', ...solutions));
  assert.deepEqual(await page.locator('#legend .legs > span').allTextContents(), HOSTILE);
  assert.deepEqual(await page.locator('#legend .plan').allTextContents(), [
    `${solutions[0]} (${octopod.status})`,
    `${solutions[1]} (${octopod.status})`,
  ]);
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('the page runs no script but its own and reaches nothing outside itself', async (browser) => {
  const page = await open(browser, single);
  const policy = await page.evaluate(
    () => document.querySelector('meta[http-equiv="Content-Security-Policy"]')?.content ?? '',
  );
  assert.match(policy, /default-src 'none'/);
  assert.match(policy, /connect-src 'none'/);
  const outcome = await page.evaluate(async () => {
    const refused = [];
    document.addEventListener('securitypolicyviolation', (event) => refused.push(event.effectiveDirective));
    const script = document.createElement('script');
    script.textContent = 'window.injected = 1';
    document.body.append(script);
    const box = document.createElement('div');
    box.innerHTML = '<img src="data:image/gif;base64,R0lGODlhAQABAAAAACw=" onerror="window.handled = 1" onload="window.handled = 1">';
    document.body.append(box);
    const fetched = await fetch(location.href).then(() => 'fetched', () => 'refused');
    await new Promise((done) => setTimeout(done, 200));
    return { injected: window.injected, handled: window.handled, fetched, refused };
  });
  assert.equal(outcome.injected, undefined, 'an inline script ran');
  assert.equal(outcome.handled, undefined, 'an inline event handler ran');
  assert.equal(outcome.fetched, 'refused', 'the page fetched a file');
  for (const directive of ['script-src-elem', 'connect-src'])
    assert.ok(outcome.refused.includes(directive), `no ${directive} violation: ${outcome.refused}`);
  await page.close();
});

// A Go2 plan in joint space, made from the trot's plan without Pinocchio:
// the keys of SPEC 9.4, the base at the CoM, level, and the joints at the
// SRDF's `standing` pose at every knot. `urdf` is robot.urdf as written.
function go2Solution(name, urdf) {
  const solution = JSON.parse(fs.readFileSync(trot, 'utf8'));
  const text = fs.readFileSync(path.join(GO2, 'urdf/go2.urdf'), 'utf8');
  const joints = [...text.matchAll(/<joint\s+name="([^"]+)"\s+type="revolute">[\s\S]*?<limit\s+lower="([^"]+)"\s+upper="([^"]+)"\s+effort="([^"]+)"\s+velocity="([^"]+)"/g)];
  const names = joints.map((j) => j[1]);
  const srdf = fs.readFileSync(path.join(GO2, 'srdf/go2.srdf'), 'utf8');
  const standing = /<group_state name="standing"[\s\S]*?<\/group_state>/.exec(srdf)[0];
  const stand = new Map([...standing.matchAll(/<joint name="([^"]+)" value="([^"]+)"/g)].map((m) => [m[1], Number(m[2])]));
  assert.equal(names.length, 12, 'Go2 has 12 revolute joints');
  const q = names.map((joint) => stand.get(joint));
  assert.ok(q.every(Number.isFinite), 'the standing pose names every joint');
  const knots = solution.time.length;
  const zeros = (rows, width) => Array.from({ length: rows }, () => new Array(width).fill(0));
  const column = (k) => joints.map((j) => Number(j[k]));
  // Go2's legs FL, FR, RL, RR are the trot's LF, RF, LH, RH.
  const legOf = { FL: 'LF', FR: 'RF', RL: 'LH', RR: 'RH' };
  // What the page does not read of `robot` is there as the schema asks.
  solution.robot = {
    mass: solution.mass,
    inertia: [[0.1, 0, 0], [0, 0.3, 0], [0, 0, 0.3]],
    com: [0, 0, 0],
    nominal_height: 0.3,
    legs: Object.keys(legOf).map((go2) => ({ name: legOf[go2], frame: `${go2}_foot`, nominal: [0, 0, -0.3],
      range: [0.1, 0.1, 0.1], max_normal_force: null, foot_radius: 0.023 })),
    urdf,
    sha256: crypto.createHash('sha256').update(text).digest('hex'),
  };
  solution.joints = {
    names,
    leg: names.map((joint) => legOf[joint.slice(0, 2)]),
    q: Array.from({ length: knots }, () => [...q]),
    dq: zeros(knots, names.length),
    ddq: zeros(knots, names.length),
    tau: zeros(knots - 1, names.length),
    base: solution.com.map(([x, y, z]) => [x, y, z, 0, 0, 0, 1]),
    lower: column(2),
    upper: column(3),
    effort: column(4),
    velocity: column(5),
    ik_tolerance: 1e-6,
    ik_residual: new Array(knots).fill(0),
    ik_leg_residual: zeros(knots, solution.legs.length),
    base_wrench_residual: zeros(knots - 1, 6),
    momentum_mismatch: new Array(knots).fill(0),
    checks: { position: null, velocity: null, torque: null, ik_residual: 0, base_force: 0, base_moment: 0, momentum_mismatch: 0, warnings: [] },
  };
  fs.mkdirSync(path.join(work, name), { recursive: true });
  const file = path.join(work, name, 'solution.json');
  fs.writeFileSync(file, JSON.stringify(solution));
  return file;
}

/// kleg view of `solutions`: the page's path, its stderr and its size in bytes.
function viewWithConsole(page, ...solutions) {
  const out = path.join(work, page);
  const run = spawnSync(path.resolve(KLEG), ['view', ...solutions, '--out', out], { encoding: 'utf8' });
  assert.equal(run.status, 0, run.stderr);
  return { page: out, stderr: run.stderr, stdout: run.stdout, bytes: fs.statSync(out).size };
}

const GO2_URDF = 'package://example-robot-data/robots/go2_description/urdf/go2.urdf';
const go2 = viewWithConsole('go2.html', go2Solution('go2', GO2_URDF));
// A copy of the URDF whose package resolves nowhere, but for the feet: an
// STL file beside it (Go2's foot collision mesh), by a relative path.
const nowhere = path.join(work, 'nowhere.urdf');
fs.copyFileSync(path.join(GO2, 'collisions/foot_convex.stl'), path.join(work, 'foot.stl'));
fs.writeFileSync(
  nowhere,
  fs
    .readFileSync(path.join(GO2, 'urdf/go2.urdf'), 'utf8')
    .replaceAll('package://example-robot-data/robots/go2_description/visuals/foot.dae', 'foot.stl')
    .replaceAll('package://example-robot-data/', 'package://nowhere-robot-data/'),
);
const go2Shapes = viewWithConsole('go2_shapes.html', go2Solution('go2_shapes', nowhere));

/// Opens a page with a robot and waits for its links to be parsed and posed.
async function openRobot(browser, file, fragment = '') {
  const page = await open(browser, file, fragment);
  await page.evaluate(() => klegViewer.modelsLoaded);
  await nextFrames(page);
  return page;
}

/// Unchecks the legend's box `selector` and checks it again: the share of the
/// first plan's body region on the screen that changes. `shown()` says whether
/// what the box hides is drawn: false while unchecked, true after.
async function toggledShare(browser, page, selector, shown) {
  await nextFrames(page);
  const clip = union(await page.evaluate(() => klegViewer.bodyOnScreen(0)));
  const before = await page.screenshot({ clip });
  await page.locator(selector).uncheck();
  await nextFrames(page);
  assert.equal(await shown(), false, `${selector} unchecked leaves it drawn`);
  const hidden = await page.screenshot({ clip });
  await page.locator(selector).check();
  await nextFrames(page);
  assert.equal(await shown(), true, `${selector} checked again does not draw it`);
  return overPixels(browser, [before, hidden], changedShare);
}

const distance = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
const centre = ({ min, max }) => min.map((v, c) => 0.5 * (v + max[c]));

test('a Go2 plan in joint space shows its meshes at its base, following the timeline, swapped by the toggle', async (browser) => {
  assert.ok(go2.bytes < 10e6, `the Go2 page has ${go2.bytes} bytes`);
  assert.doesNotMatch(go2.stderr, /cannot be drawn/, go2.stderr);
  const page = await openRobot(browser, go2.page);
  const model = await page.evaluate(() => klegViewer.model(0));
  const size = model.box.max.map((v, c) => v - model.box.min[c]);
  console.log(`  Go2 page ${(go2.bytes / 1e6).toFixed(2)} MB; ${model.meshes} meshes, ${size.map((v) => v.toFixed(2)).join(' × ')} m, centred ${distance(centre(model.box), model.base).toFixed(3)} m from the base`);
  assert.ok(model.meshes >= 17, `${model.meshes} meshes: Go2 has 17 links with a visual`);
  assert.equal(model.shapes, 0, 'every link has its meshes');
  assert.equal(model.fileMeshes, model.meshes, 'a mesh drawn is not from a file');
  assert.equal(model.lights, 0, "a mesh file's lights or cameras were kept");
  assert.ok(model.visible, 'the robot is not shown');
  // Go2 is 0.7 m long and 0.3 m wide standing: its box lies about its base.
  assert.ok(distance(centre(model.box), model.base) < 0.2, `the meshes' box is centred away from the base: ${JSON.stringify(model)}`);
  assert.ok(size[0] > 0.4 && size[0] < 1 && size[1] > 0.2 && size[1] < 0.6, `the meshes' box is ${size} m`);
  assert.equal(await page.locator('#legend .note').count(), 0, 'the page says a mesh is missing');

  // The timeline and the fragment move the base, and the meshes with it, to the plan's base at that time.
  const solution = JSON.parse(fs.readFileSync(path.join(work, 'go2', 'solution.json'), 'utf8'));
  const { time, joints } = solution;
  const baseAt = (t) => {
    const knot = time.findIndex((u) => u >= t);
    const s = (t - time[knot - 1]) / (time[knot] - time[knot - 1]);
    return joints.base[knot - 1].slice(0, 3).map((v, c) => v + s * (joints.base[knot][c] - v));
  };
  const [start, end] = [time[0], time[time.length - 1]];
  const later = Number((start + 0.6 * (end - start)).toFixed(3));
  const slider = page.locator('#time');
  await slider.fill(String(later));
  await nextFrames(page);
  const after = await page.evaluate(() => klegViewer.model(0));
  assert.ok(distance(after.base, baseAt(later)) < 1e-4, `the base is at ${after.base}, not ${baseAt(later)}`);
  const moved = distance(centre(after.box), centre(model.box));
  console.log(`  the meshes moved ${moved.toFixed(3)} m with the base's ${distance(after.base, model.base).toFixed(3)} m`);
  assert.ok(Math.abs(moved - distance(after.base, model.base)) < 0.02, `the meshes moved ${moved} m`);
  const inside = Number((start + 0.3 * (end - start)).toFixed(3));
  await page.evaluate((hash) => (window.location.hash = hash), `#t=${inside}`);
  await page.waitForFunction((t) => Math.abs(klegViewer.time - t) < 1e-9, inside);
  const there = (await page.evaluate(() => klegViewer.model(0))).base;
  assert.ok(distance(there, baseAt(inside)) < 1e-4, `#t=${inside} put the base at ${there}, not ${baseAt(inside)}`);

  // The toggle: the centroidal body and legs instead, and back.
  const share = await toggledShare(browser, page, '#show-model', async () => (await page.evaluate(() => klegViewer.model(0))).visible);
  console.log(`  the toggle changes ${(100 * share).toFixed(1)}% of the robot's region`);
  assert.ok(share > 0.05, `the toggle changed ${(100 * share).toFixed(2)}% of the robot's region`);

  // Its policy stands, and it asked for nothing but itself.
  const policy = await page.evaluate(() => document.querySelector('meta[http-equiv="Content-Security-Policy"]').content);
  for (const directive of ["default-src 'none'", "connect-src 'none'", "img-src 'none'"]) assert.ok(policy.includes(directive), policy);
  assert.deepEqual(page.requests, [`file://${go2.page}`], 'the page requested more than itself');
  assert.deepEqual(page.errors, []);
  await page.close();
});

test('links whose mesh files are nowhere are drawn as simple shapes, and the console and the page say so; STL feet are drawn', async (browser) => {
  const lines = go2Shapes.stderr.trim().split('\n').filter((line) => line.includes('cannot be drawn'));
  assert.equal(lines.length, 1, go2Shapes.stderr);
  assert.match(lines[0], /6 mesh files cannot be drawn \(the first: package:\/\/nowhere-robot-data\/robots\/go2_description\/visuals\/base\.dae: package 'nowhere-robot-data' has no file robots\/go2_description\/visuals\/base\.dae in ROS_PACKAGE_PATH, AMENT_PREFIX_PATH/);
  const page = await openRobot(browser, go2Shapes.page);
  const model = await page.evaluate(() => klegViewer.model(0));
  console.log(`  ${model.shapes} links drawn as shapes (${model.meshes} meshes); the page says: ${await page.locator('#legend .note').textContent()}`);
  assert.equal(model.shapes, 13, 'every link with a visual but the feet is drawn as shapes');
  assert.equal(model.fileMeshes, 4, 'the four feet are drawn from their STL file');
  assert.ok(distance(centre(model.box), model.base) < 0.2, `the shapes' box is centred away from the base: ${JSON.stringify(model)}`);
  assert.match(await page.locator('#legend .note').textContent(), /^6 mesh files cannot be drawn \(the first: package:\/\/nowhere-robot-data\/.*base\.dae: .*\): those links are drawn as simple shapes$/);
  assert.deepEqual(page.errors, []);
  await page.close();
});

// The Go2 trot planned from its URDF (three cycles, for a short test) and
// simulated by kleg simulate's joint PD baseline, into the folder simulate
// beside the solution, where kleg view finds it.
function simulatedGo2() {
  const file = planExample('go2_trot', 'go2_simulated', '--set', 'gait.pattern.cycles=3', '--set', 'task.goal=[0.45, 0.0]');
  const run = spawnSync(path.resolve(KLEG), ['simulate', file, '--controller', 'pd', '--no-plots'], { encoding: 'utf8' });
  assert.equal(run.status, 0, run.stdout + run.stderr);
  return file;
}

/// simulate.csv as its header and rows of numbers (its names hold no comma or quote).
function readSimulation(file) {
  const [header, ...rows] = fs.readFileSync(file, 'utf8').trim().split('\n').map((line) => line.split(','));
  return { header, rows: rows.map((row) => row.map(Number)) };
}

test('a simulation is drawn over its plan, moves with the slider, and its legend entry hides it', async (browser) => {
  const file = simulatedGo2();
  const shown = viewWithConsole('go2_simulated.html', file);
  const page = await openRobot(browser, shown.page);
  const solution = JSON.parse(fs.readFileSync(file, 'utf8'));
  const { header, rows } = readSimulation(path.join(path.dirname(file), 'simulate', 'simulate.csv'));
  const knots = rows.filter((row) => row[0] >= 0);
  const column = (name) => header.indexOf(name);
  const baseAt = (row) => ['base_x', 'base_y', 'base_z'].map((name) => row[column(name)]);
  const simulation = await page.evaluate(() => klegViewer.simulation(0));
  const planned = await page.evaluate(() => klegViewer.model(0));
  console.log(`  page ${(shown.bytes / 1e6).toFixed(2)} MB; ${simulation.rows} rows, ${simulation.meshes} meshes (${simulation.translucent} translucent), ${simulation.arrows} force arrows`);
  assert.equal(simulation.rows, solution.time.length, 'a row per knot of the plan');
  assert.equal(simulation.rows, knots.length);
  assert.ok(simulation.model && simulation.visible, 'the simulated robot is not drawn');
  assert.equal(simulation.meshes, planned.meshes, "the simulated robot is not the plan's robot");
  assert.equal(simulation.translucent, simulation.meshes, 'a simulated link is opaque');
  assert.match(await page.locator('#legend .simulation').textContent(), /^simulated \(joint PD\): ran to the end, CoM within [0-9.]+ cm of the plan$/);

  // At a knot the simulated base is simulate.csv's; mid-plan, the stance feet's measured forces are drawn.
  const slider = page.locator('#time');
  const at = async (r) => {
    await slider.fill(String(knots[r][0]));
    await nextFrames(page);
    return page.evaluate(() => klegViewer.simulation(0));
  };
  const first = await at(0);
  assert.ok(distance(first.base, baseAt(knots[0])) < 1e-4, `the simulated base is at ${first.base}, not ${baseAt(knots[0])}`);
  // 0.7 s: the middle of the second swing (a settle of 0.2 s, swings of 0.2 s), when one pair stands.
  const middle = knots.findIndex((row) => Math.abs(row[0] - 0.7) < 1e-9);
  assert.ok(middle > 0, 'the plan has no knot at 0.7 s');
  const later = await at(middle);
  assert.ok(distance(later.base, baseAt(knots[middle])) < 1e-4, `the simulated base is at ${later.base}, not ${baseAt(knots[middle])}`);
  const moved = distance(centre(later.box), centre(first.box));
  console.log(`  from t = 0 to ${knots[middle][0]} s the simulated robot moved ${moved.toFixed(3)} m; ${later.arrows} measured forces drawn`);
  assert.ok(moved > 0.1, `the simulated robot moved ${moved} m with the slider`);
  // An arrow for each foot whose measured force is long enough to draw (1 mm: a 600th of the weight).
  const weight = solution.mass * 9.81;
  const pushing = solution.legs.filter((leg) =>
    Math.hypot(...['x', 'y', 'z'].map((c) => knots[middle][column(`force_${leg}_${c}`)])) > weight / 600).length;
  assert.equal(later.arrows, pushing, `${later.arrows} measured forces drawn, ${pushing} feet push`);
  assert.ok(pushing >= 2, `${pushing} feet push at 0.7 s`);

  // Its legend box hides it, and its region of the screen changes.
  await page.evaluate(() => klegViewer.showPlan(0, false));
  const share = await toggledShare(browser, page, '#show-simulation-0',
    async () => (await page.evaluate(() => klegViewer.simulation(0))).visible);
  console.log(`  hiding the simulation changes ${(100 * share).toFixed(1)}% of the robot's region`);
  assert.ok(share > 0.05, `hiding the simulation changed ${(100 * share).toFixed(2)}% of the robot's region`);
  assert.deepEqual(page.requests, [`file://${shown.page}`], 'the page requested more than itself');
  assert.deepEqual(page.errors, []);
  await page.close();
});

// An argument (a regular expression) runs only the tests whose name matches
// it; a second, INDEX/COUNT, only those of them whose place, counted from 0,
// is INDEX modulo COUNT, so that ctest can run shards side by side.
const only = new RegExp(process.argv[2] ?? '');
const [index, count] = (process.argv[3] ?? '0/1').split('/').map(Number);
const chosen = tests.filter((t) => only.test(t.name)).filter((_, place) => place % count === index);
if (!(count >= 1 && index >= 0 && index < count) || !chosen.length) {
  fs.rmSync(work, { recursive: true, force: true });
  console.error(`test_viewer: no test matches ${only} in shard ${process.argv[3] ?? '0/1'} (INDEX/COUNT, 0 <= INDEX < COUNT)`);
  process.exit(1);
}
const browser = await chromium.launch({
  executablePath: CHROMIUM,
  // WebGL in software, through ANGLE's SwiftShader backend for WebGL.
  args: ['--no-sandbox', '--use-gl=angle', '--use-angle=swiftshader-webgl', '--enable-unsafe-swiftshader'],
});
let passed = 0;
let failed = 0;
try {
  for (const { name, body } of chosen) {
    const begin = Date.now();
    try {
      await body(browser);
      ++passed;
      console.log(`ok ${name} (${Date.now() - begin} ms)`);
    } catch (error) {
      ++failed;
      console.log(`FAILED ${name}: ${error.message}`);
    }
  }
} finally {
  await browser.close();
  fs.rmSync(work, { recursive: true, force: true });
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
