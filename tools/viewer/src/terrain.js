// The terrain of solution.json as a mesh: the sampled heights (heightmaps,
// stairs, steps; steps and stairs with vertical risers), coloured by height, red where no foothold may go (gaps),
// with a grid on it, and the no-go regions as translucent red prisms; and
// the key of those colours and of the grid's spacing, for the legend.
// The surface's shading is baked into its vertex colours: an unlit material
// fills the screen several times faster in a software renderer.
import * as THREE from 'three';

const LOW = new THREE.Color('#d9e0cf');
const HIGH = new THREE.Color('#9c8c6a');
const FORBIDDEN = new THREE.Color('#c96a63');
const NO_GO = '#d1495b';
const NO_GO_HEIGHT = 0.25; // [m] drawn height of a no-go prism
export const GRID_STEP = 0.1; // [m] between two grid lines on the ground
export const GRID_MAJOR = 10; // every this many lines one is darker: one a metre
const LIGHT = new THREE.Vector3(-0.35, -0.5, 1).normalize(); // towards the light
const AMBIENT = 0.72; // share of the colour lit from every side

/// Height at (x, y), bilinear in the samples, for placing the no-go prisms.
function heightAt(samples, x, y) {
  const locate = (grid, v) => {
    const c = Math.min(Math.max(v, grid[0]), grid[grid.length - 1]);
    let i = 0;
    while (i < grid.length - 2 && grid[i + 1] < c) ++i;
    return [i, (c - grid[i]) / (grid[i + 1] - grid[i])];
  };
  const [i, fx] = locate(samples.x, x);
  const [j, fy] = locate(samples.y, y);
  const h = samples.height;
  return (1 - fy) * ((1 - fx) * h[j][i] + fx * h[j][i + 1]) + fy * ((1 - fx) * h[j + 1][i] + fx * h[j + 1][i + 1]);
}

/// Terrains whose height changes by edges: drawn with vertical risers.
const STEPPED_TERRAINS = ['step', 'stairs'];

/// The sample columns as drawn: every column, or for a stepped terrain the
/// columns with each change of height made a vertical riser at the middle of
/// the stretch over which the samples blend it (the terrain's own edge is far
/// narrower than a sample cell), as the side view draws it. Each entry is
/// {x, column}: where it is drawn and the sample column whose heights it takes;
/// a riser is two entries at one x.
function drawnColumns(samples, stepped) {
  const { x, height } = samples;
  const nx = x.length;
  if (!stepped) return Array.from(x, (at, column) => ({ x: at, column }));
  // Steps and stairs vary along x only: one row tells where the edges are.
  const changes = (i) => height.some((row) => Math.abs(row[i + 1] - row[i]) > 1e-9);
  const columns = [{ x: x[0], column: 0 }];
  for (let i = 0; i + 1 < nx; ) {
    if (!changes(i)) {
      columns.push({ x: x[i + 1], column: i + 1 });
      ++i;
      continue;
    }
    let b = i; // samples i .. b + 1 blend one edge
    while (b + 2 < nx && changes(b + 1)) ++b;
    const middle = 0.5 * (x[i] + x[b + 1]);
    columns.push({ x: middle, column: i }, { x: middle, column: b + 1 }, { x: x[b + 1], column: b + 1 });
    i = b + 1;
  }
  return columns;
}

/// The lowest and highest sample [m], and whether they differ enough to shade.
function heightRange(height) {
  let lo = Infinity;
  let hi = -Infinity;
  for (const row of height) for (const h of row) (lo = Math.min(lo, h)), (hi = Math.max(hi, h));
  return { lo, hi, varies: hi - lo > 1e-6 };
}

function sampledSurface(samples, stepped) {
  const { y, height } = samples;
  const columns = drawnColumns(samples, stepped);
  const nx = columns.length;
  const ny = y.length;
  const allowed = samples.foothold_allowed;
  const { lo, hi, varies } = heightRange(height);
  const span = varies ? hi - lo : 1;
  // A riser's faces get vertices of their own, so that its shading is not
  // blended with the treads'.
  const risers = [];
  for (let c = 0; c + 1 < nx; ++c) if (columns[c].x === columns[c + 1].x) risers.push(c);
  const count = (nx + 2 * risers.length) * ny;
  const positions = new Float32Array(count * 3);
  const colors = new Float32Array(count * 3);
  const color = new THREE.Color();
  let vertex = 0;
  const addVertex = ({ x, column }, j) => {
    const h = height[j][column];
    positions[3 * vertex] = x;
    positions[3 * vertex + 1] = y[j];
    positions[3 * vertex + 2] = h;
    color.copy(LOW).lerp(HIGH, (h - lo) / span);
    if (allowed && !allowed[j][column]) color.lerp(FORBIDDEN, 0.8);
    color.toArray(colors, 3 * vertex);
    return vertex++;
  };
  for (let j = 0; j < ny; ++j) for (const column of columns) addVertex(column, j);
  const index = [];
  const quad = (a, b, c, d) => index.push(a, b, c, a, c, d);
  for (let j = 0; j + 1 < ny; ++j)
    for (let c = 0; c + 1 < nx; ++c) {
      if (columns[c].x === columns[c + 1].x) continue;
      const a = j * nx + c;
      quad(a, a + 1, a + nx + 1, a + nx);
    }
  for (const c of risers) {
    const first = vertex;
    for (let j = 0; j < ny; ++j) addVertex(columns[c], j), addVertex(columns[c + 1], j);
    for (let j = 0; j + 1 < ny; ++j) {
      const a = first + 2 * j;
      quad(a, a + 1, a + 3, a + 2);
    }
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
  geometry.setIndex(index);
  geometry.computeVertexNormals();
  bakeShading(geometry);
  const level = levelRectangles(geometry, columns, ny, risers);
  if (level) geometry.setIndex(level);
  return geometry;
}

/// The surface's triangles as a rectangle per tread and per riser across all
/// rows when every cell is level and the rows are alike (level ground, steps,
/// stairs; not gaps, whose colour blends across a cell), else null. The same
/// picture (those cells interpolate nothing) with no crack (every edge is
/// shared whole), and a fraction of the triangles a software renderer spends
/// its time on (level ground: 2 instead of 7900).
function levelRectangles(geometry, columns, ny, risers) {
  const nx = columns.length;
  const z = geometry.attributes.position.array;
  const rgb = geometry.attributes.color.array;
  const same = (a, b) =>
    z[3 * a + 2] === z[3 * b + 2] && rgb[3 * a] === rgb[3 * b] && rgb[3 * a + 1] === rgb[3 * b + 1] && rgb[3 * a + 2] === rgb[3 * b + 2];
  // Every vertex like the one at its column in the first row, and every cell level.
  for (let v = nx; v < nx * ny; ++v) if (!same(v, v % nx)) return null;
  for (let c = 0; c + 1 < nx; ++c) if (!same(c, c + 1) && columns[c].x !== columns[c + 1].x) return null;
  const index = [];
  const quad = (a, b, c, d) => index.push(a, b, c, a, c, d);
  const last = (ny - 1) * nx;
  for (let c0 = 0; c0 + 1 < nx; ) {
    let c1 = c0 + 1; // a tread: the columns c0 .. c1, up to a riser or the end
    while (c1 + 1 < nx && columns[c1].x !== columns[c1 + 1].x) ++c1;
    quad(c0, c1, last + c1, last + c0);
    c0 = c1 + 1;
  }
  // A riser's own vertices follow the surface's, two a row (its foot and top).
  risers.forEach((c, r) => {
    const first = nx * ny + 2 * ny * r;
    quad(first, first + 1, first + 2 * (ny - 1) + 1, first + 2 * (ny - 1));
  });
  return index;
}

/// Lights the linear vertex colours from LIGHT by the normals, and leaves them sRGB.
function bakeShading(geometry) {
  const normals = geometry.attributes.normal;
  const colors = geometry.attributes.color.array;
  const normal = new THREE.Vector3();
  const color = new THREE.Color();
  const srgb = { r: 0, g: 0, b: 0 };
  for (let v = 0; v < normals.count; ++v) {
    normal.fromBufferAttribute(normals, v);
    const light = AMBIENT + (1 - AMBIENT) * Math.max(0, normal.dot(LIGHT)) / LIGHT.z;
    color.setRGB(colors[3 * v], colors[3 * v + 1], colors[3 * v + 2]).multiplyScalar(light);
    color.getRGB(srgb, THREE.SRGBColorSpace);
    colors.set([Math.min(srgb.r, 1), Math.min(srgb.g, 1), Math.min(srgb.b, 1)], 3 * v);
  }
}

/// Unlit vertex colours with grid lines every GRID_STEP, every GRID_MAJOR-th
/// darker, computed in the
/// fragment shader: line geometry and textures are far slower to draw in a
/// software renderer. The colours are sRGB already (bakeShading), so the
/// shader writes them as they are.
function groundMaterial() {
  return new THREE.ShaderMaterial({
    side: THREE.DoubleSide,
    vertexColors: true,
    uniforms: {
      step: { value: GRID_STEP },
      major: { value: GRID_MAJOR },
      lineColor: { value: new THREE.Vector3(0.68, 0.7, 0.64) },
      majorColor: { value: new THREE.Vector3(0.42, 0.44, 0.4) },
    },
    vertexShader: `
      varying vec3 vColor;
      varying vec2 vPlace;
      void main() {
        vColor = color;
        vPlace = position.xy;
        gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
      }`,
    fragmentShader: `
      uniform float step;
      uniform float major;
      uniform vec3 lineColor;
      uniform vec3 majorColor;
      varying vec3 vColor;
      varying vec2 vPlace;
      void main() {
        vec2 cell = vPlace / step;
        // A cell's size on the screen, once for both grids. On a riser x
        // stays put: no line across it, and no division by zero.
        vec2 width = max(fwidth(cell), vec2(1e-6));
        // Pixels to the nearest line of each grid: a line is drawn where under 1.
        vec2 minor = abs(fract(cell - 0.5) - 0.5) / width;
        vec2 metre = abs(fract(cell / major - 0.5) - 0.5) * major / width;
        float line = 1.0 - min(min(minor.x, minor.y), 1.0);
        float strong = 1.0 - min(min(metre.x, metre.y), 1.0);
        vec3 shade = mix(vColor, lineColor, 0.8 * line);
        gl_FragColor = vec4(mix(shade, majorColor, 0.9 * strong), 1.0);
      }`,
  });
}

function flatSurface(bounds) {
  const geometry = new THREE.PlaneGeometry(bounds.max.x - bounds.min.x + 1, bounds.max.y - bounds.min.y + 1);
  geometry.translate((bounds.min.x + bounds.max.x) / 2, (bounds.min.y + bounds.max.y) / 2, 0);
  const colors = new Float32Array(geometry.attributes.position.count * 3);
  for (let v = 0; v < colors.length; v += 3) colors.set([LOW.r, LOW.g, LOW.b], v);
  geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
  bakeShading(geometry);
  return geometry;
}

function noGoRegion(region, samples) {
  let shape;
  let cx;
  let cy;
  if (region.circle) {
    const [x, y, r] = region.circle;
    shape = new THREE.Shape().absarc(x, y, r, 0, 2 * Math.PI);
    (cx = x), (cy = y);
  } else {
    const points = region.polygon.map(([x, y]) => new THREE.Vector2(x, y));
    shape = new THREE.Shape(points);
    cx = points.reduce((s, p) => s + p.x, 0) / points.length;
    cy = points.reduce((s, p) => s + p.y, 0) / points.length;
  }
  const geometry = new THREE.ExtrudeGeometry(shape, { depth: NO_GO_HEIGHT, bevelEnabled: false, curveSegments: 24 });
  const mesh = new THREE.Mesh(
    geometry,
    new THREE.MeshLambertMaterial({ color: NO_GO, transparent: true, opacity: 0.35, depthWrite: false }),
  );
  mesh.position.z = samples ? heightAt(samples, cx, cy) : 0;
  return mesh;
}

/// The terrain group; `bounds` (a Box3 of the motion) sizes level ground that has no samples.
export function buildTerrain(terrain, bounds) {
  const group = new THREE.Group();
  group.name = 'terrain';
  const samples = terrain?.samples ?? null;
  const stepped = STEPPED_TERRAINS.includes(terrain?.type);
  const geometry = samples ? sampledSurface(samples, stepped) : flatSurface(bounds);
  const surface = new THREE.Mesh(geometry, groundMaterial());
  surface.name = 'ground';
  group.add(surface);
  for (const region of terrain?.no_go ?? []) group.add(noGoRegion(region, samples));
  return group;
}

const hex = (color) => `#${color.getHexString()}`;
/// Metres to 2 decimals, with no "-0.00".
const metres = (value) => value.toFixed(2).replace(/^-(0\.00)$/, '$1');

/// What the terrain's colours mean, as the legend shows them: [{colors, text}],
/// `colors` one colour or the two ends of a shade.
export function terrainKey(terrain) {
  const samples = terrain?.samples ?? null;
  const key = [];
  const range = samples ? heightRange(samples.height) : null;
  if (range?.varies)
    key.push({ colors: [hex(LOW), hex(HIGH)], text: `ground ${metres(range.lo)} m to ${metres(range.hi)} m high` });
  else key.push({ colors: [hex(LOW)], text: `level ground at ${metres(range?.lo ?? 0)} m` });
  if (samples?.foothold_allowed?.some((row) => row.some((allowed) => !allowed)))
    key.push({ colors: [hex(FORBIDDEN)], text: 'gap: no foothold' });
  if (terrain?.no_go?.length) key.push({ colors: [NO_GO], text: 'no-go region' });
  return key;
}

/// The grid's spacing as the legend says it.
export function gridKey() {
  return `grid: a line every ${GRID_STEP} m, a darker one every ${GRID_STEP * GRID_MAJOR} m`;
}
