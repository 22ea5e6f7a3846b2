// The Transform view's page: draws one reading of `matrix EXPR --json` (or the lines of
// `matrix scan EXPR --json`) with three.js.  World coordinates are the program's own; the
// grid lies in the xz plane.  Colours: x red, y green, z blue; the frustum's near plane
// orange, its far plane purple; anomalies of a scan red.
import * as THREE from './three/three.module.js';
import { OrbitControls } from './three/OrbitControls.js';

const vscode = acquireVsCodeApi();
const COLORS = { x: 0xff0000, y: 0x00c000, z: 0x0000ff, cube: 0x607d8b, near: 0xff8c00,
                 far: 0x8e24aa, frustum: 0x455a64, point: 0x1e88e5, anomaly: 0xff0000,
                 picked: 0xffd600, ghost: 0x9e9e9e, camera: 0x00897b };
const GHOST_OPACITY = 0.25;
const NDC_CORNERS = [[-1, -1], [1, -1], [1, 1], [-1, 1]];
// A view matrix's camera: its image rectangle SIZE ahead of the eye, CAMERA_HALF[0] * SIZE
// wide and CAMERA_HALF[1] * SIZE high each side, with a solid "up" triangle on its top edge
// (CAMERA_UP: half its base and its height, in half-heights).
const CAMERA_HALF = [0.6, 0.45];
const CAMERA_UP = [0.5, 0.6];
// a rigid matrix whose name says it is a view matrix (world to camera) is drawn as a camera;
// a name that says the inverse (the camera's pose: view to world) is not
const VIEW_NAME = /view|lookat/i;
const INVERSE_NAME = /inv|toworld|2world|to_world/i;

const picture = document.getElementById('picture');
const titleBox = document.getElementById('title');
const lineBox = document.getElementById('line');
const numbersBox = document.getElementById('numbers');
const cameraButton = document.getElementById('camera');
const badge = document.createElement('div');
badge.className = 'badge';
picture.appendChild(badge);
const legend = document.createElement('div');
legend.className = 'legend';
picture.appendChild(legend);

const state = { mode: 'none', updates: 0, ghost: false, mirrored: false, points: 0,
                highlighted: [], picked: null, line: '', summary: '', kind: null,
                lastDrawMs: null, lastStopToDrawnMs: null, fetchMs: null, transferMs: null,
                stages: null, busy: null, sampled: null, frustum: null, camera: null,
                webgl: false };

let renderer = null;
try {
    renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
    state.webgl = true;
} catch (error) {
    lineBox.textContent = 'This webview has no WebGL: the picture cannot be drawn (' +
        String(error && error.message || error).split('\n')[0] + ').';
}
const scene = new THREE.Scene();
const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 10000);
camera.position.set(6, 5, 9);
let controls = null;
if (renderer) {
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    picture.insertBefore(renderer.domElement, badge);
    controls = new OrbitControls(camera, renderer.domElement);
    controls.addEventListener('change', draw);
    controls.addEventListener('start', () => {
        userMoved = true;
    });
}
const world = new THREE.Group();   // grid and axes
const shown = new THREE.Group();   // the current value
let ghost = null;                  // the previous value, faint
let points = null;                 // a scan's elements: {object, indices, positions}
scene.add(world, shown);
scene.background = new THREE.Color(getComputedStyle(document.body).backgroundColor || '#fff');
let lastMatrix = null;             // the matrix drawn last, to tell whether it changed
let lastReading = null;            // the last 'matrix' message, drawn again by the button
let lastFlat = false;              // the last fit looked at the xy plane (a 2D transform)
let userMoved = false;             // the camera was moved by hand since the last fit: keep it

function draw() {
    if (renderer) {
        renderer.render(scene, camera);
    }
}

function resize() {
    if (!renderer) {
        return;
    }
    const width = Math.max(picture.clientWidth, 1);
    const height = Math.max(picture.clientHeight, 1);
    renderer.setSize(width, height, false);
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
    if (state.fitted && !userMoved) {
        fit(lastFlat);
    }
    draw();
}
new ResizeObserver(resize).observe(picture);

// ---- numbers -------------------------------------------------------------------------

function finite(value) {
    return typeof value === 'number' && Number.isFinite(value);
}

function allFinite(rows) {
    return Array.isArray(rows) && rows.every((row) => row.every(finite));
}

function text(value) {
    if (value === null || value === undefined) {
        return '—';
    }
    if (Array.isArray(value)) {
        return '(' + value.map(text).join(', ') + ')';
    }
    return typeof value === 'number' ? String(Number(value.toPrecision(6))) : String(value);
}

function matrix4(rows) {
    const m = new THREE.Matrix4();
    m.set(...rows[0], ...rows[1], ...rows[2], ...rows[3]);
    return m;
}

function sameMatrix(a, b) {
    return Boolean(a && b) && a.every((row, i) => row.every((value, j) => value === b[i][j]));
}

// ---- drawing parts --------------------------------------------------------------------

function material(color, options = {}) {
    return new THREE.MeshBasicMaterial(Object.assign({ color }, options));
}

function lineMaterial(color, options = {}) {
    return new THREE.LineBasicMaterial(Object.assign({ color }, options));
}

// A solid rod from A to B (a line would be one pixel, too thin to see or to test).
function rod(a, b, radius, color) {
    const direction = new THREE.Vector3().subVectors(b, a);
    const length = direction.length();
    const group = new THREE.Group();
    if (!(length > 0)) {
        return group;
    }
    const shaft = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, length, 12),
                                 material(color));
    shaft.position.copy(a).addScaledVector(direction, 0.5);
    shaft.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), direction.clone().normalize());
    group.add(shaft);
    return group;
}

function segments(pairs, color, options) {
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.Float32BufferAttribute(pairs.flat(), 3));
    return new THREE.LineSegments(geometry, lineMaterial(color, options));
}

function gridAndAxes(size) {
    world.clear();
    const step = Math.pow(10, Math.floor(Math.log10(Math.max(size, 1))));
    const half = Math.ceil(size / step) * step;
    const grid = new THREE.GridHelper(2 * half, 2 * half / step, 0xb0b0b0, 0xdedede);
    grid.material.depthWrite = false;
    world.add(grid);
    const axes = [[half, 0, 0], [0, half, 0], [0, 0, half]];
    const colors = [0xff9a9a, 0x9ad89a, 0x9a9aff];  // world axes: pale, the value's are vivid
    axes.forEach((tip, i) => world.add(segments([[0, 0, 0], tip], colors[i])));
}

// The value's frame: its axes (the linear part's columns: rotation, scale and shear) from
// its origin, and the unit cube carried by the whole affine map.
function frame(m, options = {}) {
    const group = new THREE.Group();
    const origin = new THREE.Vector3(0, 0, 0).applyMatrix4(m);
    const tips = [new THREE.Vector3(1, 0, 0), new THREE.Vector3(0, 1, 0),
                  new THREE.Vector3(0, 0, 1)].map((unit) => unit.applyMatrix4(m));
    const longest = Math.max(...tips.map((tip) => tip.distanceTo(origin)), 1e-6);
    const radius = options.radius || Math.max(longest * 0.02, 0.01);
    [COLORS.x, COLORS.y, COLORS.z].forEach((color, i) => {
        group.add(rod(origin, tips[i], radius, options.color || color));
    });
    const corners = [];
    for (let i = 0; i < 8; ++i) {
        corners.push(new THREE.Vector3(i & 1, (i >> 1) & 1, (i >> 2) & 1).applyMatrix4(m));
    }
    const edges = [];
    for (let i = 0; i < 8; ++i) {
        for (const bit of [1, 2, 4]) {
            if (!(i & bit)) {
                edges.push(corners[i].toArray(), corners[i | bit].toArray());
            }
        }
    }
    group.add(segments(edges, options.color || COLORS.cube));
    const box = new THREE.BoxGeometry(1, 1, 1).translate(0.5, 0.5, 0.5).applyMatrix4(m);
    group.add(new THREE.Mesh(box, material(options.color || COLORS.cube,
        { transparent: true, opacity: 0.12, depthWrite: false, side: THREE.DoubleSide })));
    return group;
}

// The clip volume's depth range: [-1, 1] (OpenGL) or [0, 1] (Direct3D, Vulkan).
function depthRange(projection) {
    const range = projection.depth_range;
    if (Array.isArray(range) && range.length === 2 && range.every(finite)) {
        return range;
    }
    return range === '[0, 1]' || projection.depth === 'd3d' ? [0, 1] : [-1, 1];
}

// A projection (or a view-projection product) as its frustum or box: the clip volume's
// corners carried back by the matrix's inverse, near plane orange, far plane purple.
function frustum(m, projection) {
    const depth = depthRange(projection);
    const [nearDepth, farDepth] = projection.reversed_z ? [depth[1], depth[0]] : depth;
    const inverse = m.clone().invert();
    const plane = (z) => NDC_CORNERS.map(([x, y]) => new THREE.Vector3(x, y, z)
        .applyMatrix4(inverse));
    const near = plane(nearDepth);
    const far = plane(projection.infinite_far ? (nearDepth + farDepth) / 2 : farDepth);
    const group = new THREE.Group();
    const loop = (corners) => corners.map((c, i) => [c.toArray(), corners[(i + 1) % 4].toArray()])
        .flat();
    group.add(segments(loop(near), COLORS.near));
    group.add(segments(loop(far), COLORS.far));
    group.add(segments(near.map((c, i) => [c.toArray(), far[i].toArray()]).flat(),
                       COLORS.frustum));
    for (const [corners, color] of [[near, COLORS.near], [far, COLORS.far]]) {
        const geometry = new THREE.BufferGeometry().setFromPoints(
            [corners[0], corners[1], corners[2], corners[0], corners[2], corners[3]]);
        group.add(new THREE.Mesh(geometry, material(color, { transparent: true, opacity: 0.15,
            depthWrite: false, side: THREE.DoubleSide })));
    }
    if (projection.eye) {
        group.add(frame(new THREE.Matrix4().makeTranslation(...projection.eye)
            .multiply(new THREE.Matrix4().makeScale(0.3, 0.3, 0.3))));
    }
    const centre = (corners) => corners.reduce((sum, c) => sum.add(c), new THREE.Vector3())
        .multiplyScalar(0.25);
    state.frustum = { near: near.map((c) => c.toArray()), far: far.map((c) => c.toArray()),
                      nearCentre: centre(near).toArray(), farCentre: centre(far).toArray() };
    return group;
}

// A view matrix V (world to camera) as the camera it describes: the camera's pose is V's
// inverse, its eye that pose's origin, and it looks down its own -z (right-handed, as
// glm::lookAt and gluLookAt build it) with its y up.
function cameraOf(v) {
    const pose = v.clone().invert();
    const eye = new THREE.Vector3(0, 0, 0).applyMatrix4(pose);
    const axis = (x, y, z) => new THREE.Vector3(x, y, z).transformDirection(pose);
    const right = axis(1, 0, 0);
    const up = axis(0, 1, 0);
    const forward = axis(0, 0, -1);
    const size = Math.max(eye.length() * 0.2, 0.5);
    const centre = eye.clone().addScaledVector(forward, size);
    const [halfWidth, halfHeight] = CAMERA_HALF.map((half) => half * size);
    const at = (x, y) => centre.clone().addScaledVector(right, x * halfWidth)
        .addScaledVector(up, y * halfHeight);
    const corners = [at(-1, -1), at(1, -1), at(1, 1), at(-1, 1)];
    const triangle = [at(-CAMERA_UP[0], 1), at(CAMERA_UP[0], 1), at(0, 1 + CAMERA_UP[1])];
    const group = new THREE.Group();
    const pairs = corners.map((c, i) => [c.toArray(), corners[(i + 1) % 4].toArray()]).flat()
        .concat(corners.map((c) => [eye.toArray(), c.toArray()]).flat());
    group.add(segments(pairs, COLORS.camera));
    const image = new THREE.BufferGeometry().setFromPoints(
        [corners[0], corners[1], corners[2], corners[0], corners[2], corners[3]]);
    group.add(new THREE.Mesh(image, material(COLORS.camera, { transparent: true, opacity: 0.12,
        depthWrite: false, side: THREE.DoubleSide })));
    group.add(new THREE.Mesh(new THREE.BufferGeometry().setFromPoints(triangle),
                             material(COLORS.camera, { side: THREE.DoubleSide })));
    group.add(frame(pose.clone().multiply(new THREE.Matrix4().makeScale(size * 0.4, size * 0.4,
                                                                          size * 0.4))));
    state.camera = { eye: eye.toArray(), forward: forward.toArray(), up: up.toArray(),
                     right: right.toArray(), size };
    return group;
}

function rigid(reading) {
    const ones = (values) => Array.isArray(values) && values.every((v) => v === 1);
    const zeros = (values) => !values || values.every((v) => v === 0);
    return reading.kind === 'affine' && !reading.projection && ones(reading.scale) &&
        zeros(reading.shear) && !(reading.flags || []).includes('mirrored');
}

// Whether to draw READING of EXPRESSION as a camera: the button's choice for this expression,
// else what the expression's last name says.  {camera, why}
const cameraChoice = new Map();
function asCamera(reading, expression) {
    if (!rigid(reading)) {
        return { camera: false, why: null };
    }
    if (cameraChoice.has(expression)) {
        return { camera: cameraChoice.get(expression), why: 'chosen' };
    }
    const name = String(expression).split(/[^A-Za-z0-9_]+/).filter(Boolean).pop() || '';
    return { camera: VIEW_NAME.test(name) && !INVERSE_NAME.test(name), why: 'name' };
}

// A 2D transform: the unit square carried into the xy plane, with its x and y axes.
function planar(rows) {
    const m = new THREE.Matrix4().set(rows[0][0], rows[0][1], 0, rows[0][2],
                                      rows[1][0], rows[1][1], 0, rows[1][2],
                                      0, 0, 1, 0, 0, 0, 0, 1);
    const group = new THREE.Group();
    const corner = (x, y) => new THREE.Vector3(x, y, 0).applyMatrix4(m);
    const square = [corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)];
    group.add(segments(square.map((c, i) => [c.toArray(), square[(i + 1) % 4].toArray()]).flat(),
                       COLORS.cube));
    const geometry = new THREE.BufferGeometry().setFromPoints(
        [square[0], square[1], square[2], square[0], square[2], square[3]]);
    group.add(new THREE.Mesh(geometry, material(COLORS.cube, { transparent: true, opacity: 0.15,
        depthWrite: false, side: THREE.DoubleSide })));
    const longest = Math.max(square[1].distanceTo(square[0]), square[3].distanceTo(square[0]));
    const radius = Math.max(longest * 0.02, 0.01);
    group.add(rod(square[0], square[1], radius, COLORS.x));
    group.add(rod(square[0], square[3], radius, COLORS.y));
    return group;
}

function faint(group) {
    group.traverse((object) => {
        if (object.material) {
            object.material = object.material.clone();
            object.material.color.set(COLORS.ghost);
            object.material.transparent = true;
            object.material.opacity = object.isMesh && object.geometry.type !== 'CylinderGeometry'
                ? GHOST_OPACITY / 5 : GHOST_OPACITY;
            object.material.depthWrite = false;
        }
    });
    return group;
}

// ---- the side panel ---------------------------------------------------------------------

function say(line) {
    state.line = line || '';
    lineBox.textContent = state.line;
}

function readingLines(reading) {
    const lines = [];
    const add = (name, value) => lines.push(name.padEnd(13) + value);
    add('summary:', reading.summary);
    if (reading.type && reading.type.name) {
        add('type:', reading.type.name + (reading.type.read_as ? ' (' + reading.type.read_as + ')' : ''));
    }
    if (reading.kind) {
        add('kind:', reading.kind);
    }
    if (reading.translation) {
        add('translation:', text(reading.translation));
    }
    if (reading.rotation) {
        add('rotation:', text(reading.rotation.euler) + ' ' + reading.rotation.order);
        if (reading.rotation.axis) {
            add('', text(reading.rotation.angle) + '° about ' + text(reading.rotation.axis));
        }
        if (reading.rotation.quaternion) {
            add('quaternion:', text(reading.rotation.quaternion) + ' (w, x, y, z)');
        }
    }
    if (reading.scale) {
        add('scale:', text(reading.scale));
    }
    const flat = reading.planar;
    if (flat) {
        add('2D:', 'T=' + text(flat.translation) + ' R=' + text(flat.rotation) + '° S=' +
            text(flat.scale) + ' shear=' + text(flat.shear));
    }
    if (reading.shear) {
        add('shear:', text(reading.shear) + ' (xy, xz, yz)');
    }
    if (reading.determinant !== null && reading.determinant !== undefined) {
        add('determinant:', text(reading.determinant));
    }
    if (reading.flags && reading.flags.length) {
        add('flags:', reading.flags.join(', '));
    }
    const projection = reading.projection;
    if (projection) {
        const parts = ['fovy', 'aspect', 'near', 'far', 'left', 'right', 'bottom', 'top']
            .filter((key) => projection[key] !== undefined && projection[key] !== null)
            .map((key) => key + '=' + text(projection[key]));
        add('projection:', projection.type + ' ' + parts.join(' '));
        const facts = [projection.handedness && projection.handedness + '-handed',
                       'depth ' + text(depthRange(projection)).replace(/[()]/g, (b) =>
                           (b === '(' ? '[' : ']')) + (projection.depth_assumed ? ' assumed' : '')]
            .filter(Boolean);
        if (facts.length) {
            add('', facts.join(', '));
        }
    }
    if (reading.matrix) {
        add('rows:', '');
        for (const row of reading.matrix) {
            lines.push('  ' + text(row));
        }
    }
    for (const note of reading.notes || []) {
        lines.push('note: ' + note);
    }
    return lines.join('\n');
}

// ---- one reading -------------------------------------------------------------------------

function clearShown() {
    shown.clear();
    if (ghost) {
        scene.remove(ghost);
        ghost = null;
    }
    if (points) {
        scene.remove(points.object, points.highlight);
        points = null;
    }
    state.ghost = false;
    state.points = 0;
    state.highlighted = [];
    state.picked = null;
    state.frustum = null;
    state.camera = null;
}

// What to draw for READING: a group, or null with the reason.
function pictureOf(reading, expression) {
    if (reading.marker && (!reading.matrix || !allFinite(reading.matrix))) {
        return { reason: reading.marker.text || reading.summary };
    }
    if (reading.planar && allFinite(reading.planar.matrix)) {
        return { group: planar(reading.planar.matrix), flat: true };
    }
    if (!reading.matrix) {
        return { reason: 'no picture for this reading: ' + reading.summary };
    }
    if (!allFinite(reading.matrix)) {
        return { reason: reading.summary };
    }
    const m = matrix4(reading.matrix);
    const projection = reading.projection;
    if (projection && ['perspective', 'orthographic', 'view-projection',
                       'view-times-projection'].includes(projection.type) &&
        Math.abs(m.determinant()) > 0) {
        return { group: frustum(m, projection), projection: true };
    }
    const choice = asCamera(reading, expression);
    if (choice.camera) {
        return { group: cameraOf(m), camera: choice.why };
    }
    return { group: frame(m), rigid: rigid(reading) };
}

function showReading(message) {
    const started = performance.now();
    const receivedAt = Date.now();
    const reading = message.reading;
    titleBox.textContent = message.expression;
    numbersBox.textContent = readingLines(reading);
    state.summary = reading.summary;
    state.kind = reading.kind;
    const changed = lastMatrix !== null && !sameMatrix(lastMatrix, reading.matrix);
    const previous = state.mode === 'matrix' && changed && !message.fresh && shown.children.length
        ? shown.children.slice() : null;
    clearShown();
    state.mode = 'matrix';
    const drawing = pictureOf(reading, message.expression);
    showCameraButton(drawing);
    // a projection's picture is its frustum: "mirrored" belongs to a frame
    state.mirrored = Boolean(!drawing.projection && reading.flags &&
                             reading.flags.includes('mirrored'));
    badge.textContent = state.mirrored ? 'mirrored (determinant ' + text(reading.determinant) +
        ' < 0)' : '';
    legend.textContent = drawing.group && state.frustum ? 'near plane: orange   far plane: purple'
        : '';
    if (drawing.group) {
        shown.add(drawing.group);
        say(drawing.camera ? cameraNote(drawing.camera) : '');
    } else {
        say(drawing.reason);
    }
    if (previous) {
        ghost = new THREE.Group();
        previous.forEach((child) => ghost.add(faint(child)));
        scene.add(ghost);
        state.ghost = true;
    }
    lastMatrix = reading.matrix;
    lastReading = message;
    if (message.fresh || !state.fitted || !userMoved) {
        fit(drawing.flat);
    } else {
        gridAndAxes(sceneRadius());
    }
    finish(message, started, receivedAt);
}

function cameraNote(why) {
    const eye = text(state.camera.eye.map((v) => Number(v.toPrecision(6))));
    return 'drawn as a camera' + (why === 'name' ? ' (its name says a view matrix: world to ' +
        'camera)' : '') + ': the eye at ' + eye + ', looking down its -z with its y up ' +
        '(right-handed, as glm::lookAt and gluLookAt; a left-handed view looks down +z). ' +
        '"As frame" draws the matrix itself.';
}

function showCameraButton(drawing) {
    if (!cameraButton) {
        return;
    }
    cameraButton.hidden = !(drawing.camera || drawing.rigid);
    cameraButton.textContent = drawing.camera ? 'As frame' : 'As camera';
}

if (cameraButton) {
    cameraButton.hidden = true;
    cameraButton.addEventListener('click', () => {
        if (!lastReading || state.mode !== 'matrix') {
            return;
        }
        cameraChoice.set(lastReading.expression, !state.camera);
        showReading(Object.assign({}, lastReading, { fresh: true }));
    });
}

function finish(message, started, receivedAt = Date.now()) {
    draw();
    state.updates += 1;
    state.busy = null;
    state.stages = message.stages || null;
    state.fetchMs = message.fetchMs === undefined ? null : message.fetchMs;
    state.transferMs = message.sentAt ? receivedAt - message.sentAt : null;
    state.lastDrawMs = performance.now() - started;
    state.lastStopToDrawnMs = message.stoppedAt ? Date.now() - message.stoppedAt : null;
}

// ---- a scan ------------------------------------------------------------------------------

function scanLines(header, summary, sampled) {
    const lines = [];
    if (header) {
        lines.push('matrix scan ' + header.expression + ': ' + header.total + ' elements of ' +
                   header.description);
    }
    if (sampled) {
        lines.push(sampled);
    }
    if (summary) {
        lines.push('kinds: ' + Object.entries(summary.kinds).map(([k, n]) => k + ' ' + n).join('  '));
        lines.push('flags: ' + Object.entries(summary.flags).map(([k, n]) => k + ' ' + n).join('  '));
        for (const [name, examples] of Object.entries(summary.examples || {})) {
            lines.push(name + ':');
            for (const example of examples) {
                lines.push('  [' + example.index + '] ' + example.summary);
            }
        }
        if (summary.lost) {
            lines.push('lost: ' + summary.lost);
        }
    }
    for (const note of (header && header.notes) || []) {
        lines.push('note: ' + note);
    }
    return lines.join('\n');
}

function showScan(message) {
    const started = performance.now();
    const receivedAt = Date.now();
    const scan = message.reading;
    clearShown();
    lastMatrix = null;
    state.mode = 'scan';
    badge.textContent = '';
    titleBox.textContent = message.expression;
    if (scan.marker) {
        numbersBox.textContent = '';
        say(scan.marker.marker.text);
        finish(message, started, receivedAt);
        return;
    }
    const positions = new Float32Array(scan.positions);
    const colors = new Float32Array(positions.length);
    const normal = new THREE.Color(COLORS.point);
    for (let i = 0; i < colors.length; i += 3) {
        colors[i] = normal.r;
        colors[i + 1] = normal.g;
        colors[i + 2] = normal.b;
    }
    const loud = new Float32Array(scan.anomalies.length * 3);
    scan.anomalies.forEach((at, i) => loud.set(positions.subarray(3 * at, 3 * at + 3), 3 * i));
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    geometry.setAttribute('color', new THREE.BufferAttribute(colors, 3));
    const object = new THREE.Points(geometry, new THREE.PointsMaterial(
        { size: 4, sizeAttenuation: false, vertexColors: true }));
    const highlightGeometry = new THREE.BufferGeometry();
    highlightGeometry.setAttribute('position', new THREE.BufferAttribute(loud, 3));
    const highlight = new THREE.Points(highlightGeometry, new THREE.PointsMaterial(
        { size: 11, sizeAttenuation: false, color: COLORS.anomaly, depthTest: false }));
    highlight.renderOrder = 2;
    scene.add(object, highlight);
    points = { object, highlight, indices: scan.indices, positions };
    state.points = scan.indices.length;
    state.highlighted = scan.anomalies.map((at) => scan.indices[at]);
    state.unplaced = scan.unplaced;
    state.sampled = message.sampled || null;
    numbersBox.textContent = scanLines(scan.header, scan.summary, message.sampled);
    const notes = message.sampled ? [message.sampled] : [];
    const summary = scan.summary;
    if (summary && !summary.complete) {
        notes.push('scanned ' + summary.done + ' of ' + summary.total + ' elements' +
                   (summary.lost ? ' (' + summary.lost + ')' : ''));
    }
    if (scan.unplaced.length) {
        notes.push(scan.unplaced.length + ' anomalies have no translation to draw: [' +
                   scan.unplaced.slice(0, 8).join(', ') + (scan.unplaced.length > 8 ? ', …' : '') +
                   ']');
    }
    say(notes.join('; ') || 'click a point: its element\'s frame and index');
    legend.textContent = state.points + ' points; red: anomalies (' + state.highlighted.length + ')';
    if (message.fresh || !state.fitted || !userMoved) {
        fit(false);
    } else {
        gridAndAxes(sceneRadius());
    }
    finish(message, started, receivedAt);
}

function showPicked(message) {
    shown.clear();
    state.picked = { index: message.index, summary: message.reading && message.reading.summary,
                     line: message.line };
    if (!message.reading) {
        say('[' + message.index + '] ' + (message.line || 'no reading'));
        draw();
        return;
    }
    const drawing = pictureOf(message.reading, message.expression);
    if (drawing.group) {
        shown.add(drawing.group);
    }
    say('[' + message.index + '] ' + message.reading.summary +
        (drawing.group ? '' : '\n' + drawing.reason));
    draw();
}

// The element whose point is nearest the click, within a few pixels.
function pointAt(x, y) {
    if (!points) {
        return null;
    }
    const rect = renderer.domElement.getBoundingClientRect();
    const v = new THREE.Vector3();
    let best = null;
    let bestDistance = 64;  // 8 px, squared
    for (let i = 0; i < points.indices.length; ++i) {
        v.set(points.positions[3 * i], points.positions[3 * i + 1], points.positions[3 * i + 2])
            .project(camera);
        const dx = (v.x + 1) / 2 * rect.width - x;
        const dy = (1 - v.y) / 2 * rect.height - y;
        const distance = dx * dx + dy * dy;
        if (distance < bestDistance && v.z < 1) {
            bestDistance = distance;
            best = points.indices[i];
        }
    }
    return best;
}

if (renderer) {
    let downAt = null;
    renderer.domElement.addEventListener('pointerdown', (event) => {
        downAt = [event.offsetX, event.offsetY];
    });
    renderer.domElement.addEventListener('pointerup', (event) => {
        if (!downAt || Math.hypot(event.offsetX - downAt[0], event.offsetY - downAt[1]) > 3) {
            return;  // a drag: orbit or pan
        }
        const index = pointAt(event.offsetX, event.offsetY);
        if (index !== null) {
            say('[' + index + '] reading…');
            vscode.postMessage({ type: 'pick', index });
        }
    });
}

// ---- the camera ------------------------------------------------------------------------

function contentBox() {
    const box = new THREE.Box3();
    box.expandByObject(shown);
    if (ghost) {
        box.expandByObject(ghost);
    }
    if (points) {
        box.expandByObject(points.object);
    }
    box.expandByPoint(new THREE.Vector3(0, 0, 0));
    return box;
}

function sceneRadius() {
    const box = contentBox();
    return Math.max(box.max.length(), box.min.length(), 1);
}

function fit(flat) {
    lastFlat = flat;
    const box = contentBox();
    const sphere = box.getBoundingSphere(new THREE.Sphere());
    const radius = Math.max(sphere.radius, 0.5);
    gridAndAxes(sceneRadius());
    const vertical = THREE.MathUtils.degToRad(camera.fov / 2);
    const horizontal = Math.atan(Math.tan(vertical) * camera.aspect);
    const distance = radius / Math.sin(Math.min(vertical, horizontal)) * 1.05;
    const direction = flat ? new THREE.Vector3(0, 0, 1) : new THREE.Vector3(0.55, 0.45, 0.7)
        .normalize();
    camera.position.copy(sphere.center).addScaledVector(direction, distance);
    camera.near = distance / 1000;
    camera.far = distance * 100;
    camera.up.set(0, 1, 0);
    camera.updateProjectionMatrix();
    if (controls) {
        controls.target.copy(sphere.center);
        controls.update();
    }
    camera.lookAt(sphere.center);
    state.fitted = true;
    userMoved = false;
    draw();
}

document.getElementById('fit').addEventListener('click', () => fit(lastFlat));

// ---- messages ------------------------------------------------------------------------

window.addEventListener('message', (event) => {
    const message = event.data;
    try {
        if (message.type === 'matrix') {
            showReading(message);
        } else if (message.type === 'scan') {
            showScan(message);
        } else if (message.type === 'picked') {
            showPicked(message);
        } else if (message.type === 'line') {
            say(message.text);
            state.busy = null;
            state.updates += 1;
        } else if (message.type === 'busy') {  // the debugger is asked: the picture stays
            state.busy = message.text;
            lineBox.textContent = message.text;
        }
    } catch (error) {
        say('The view could not draw this reading: ' + String(error && error.message || error));
    }
});

// For the tests: where the view's own camera puts a world point (CSS pixels inside the canvas
// and on the page), and the colour the canvas has there.
window.matrixView = {
    state: () => JSON.parse(JSON.stringify(state)),
    project(x, y, z) {
        const v = new THREE.Vector3(x, y, z).project(camera);
        const rect = renderer.domElement.getBoundingClientRect();
        return { x: (v.x + 1) / 2 * rect.width, y: (1 - v.y) / 2 * rect.height,
                 pageX: rect.left + (v.x + 1) / 2 * rect.width,
                 pageY: rect.top + (1 - v.y) / 2 * rect.height, depth: v.z };
    },
    pixel(x, y) {
        draw();
        const gl = renderer.getContext();
        const ratio = renderer.getPixelRatio();
        const out = new Uint8Array(4);
        gl.readPixels(Math.round(x * ratio), Math.round(gl.drawingBufferHeight - y * ratio),
                      1, 1, gl.RGBA, gl.UNSIGNED_BYTE, out);
        return Array.from(out);
    },
    fit: () => fit(lastFlat),
};
vscode.postMessage({ type: 'ready' });
