// The voxplan plan viewer (docs/viewer.md): the base, the depots, the target as ghost cells, the
// voxels appearing at their place step and the robots on their footholds, over a timeline.
// It reads the plan view JSON (docs/formats.md, "Plan view") that the CLI inlines in the page.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { decodePlanView, upperBound } from './plan_view.js';
import { colourOf, teamColour } from './colours.js';
import { BoxBatch, GhostShell, VoxelSurface, kNoEndsY, kNoMinusY, kPlusY, shadedBox } from './meshes.js';

const $ = (id) => document.getElementById(id);

function readPlanView() {
  const text = $('voxplan-plan-view').textContent;
  try {
    return JSON.parse(text);
  } catch {
    return null;  // the page as built, before the CLI filled in a plan
  }
}

const kCuboctahedronLimit = 30000;  // above this many voxels, cubes: faces culled one by one
const kBoxesPerSolle = 6;            // two feet, two legs, the body, the carried voxel
// Below this many pixels per cell on screen a SOLL-E is drawn simply: its feet as plates seen from
// outside and its body as one bar, legs left out (6 faces instead of 22; software WebGL pays per
// vertex, and at that size the legs are a pixel wide). docs/viewer.md, "How it draws fast".
const kSimpleRobotPixels = 12;

/// True when WebGL is drawn by a CPU rasteriser.
function isSoftwareRenderer() {
  const gl = document.createElement('canvas').getContext('webgl2');
  if (!gl) return false;
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  return /swiftshader|llvmpipe|software/i.test(String(name));
}

class Viewer {
  constructor(raw, timings) {
    this.loadTimings = timings;  // milliseconds per phase of loading
    let started = performance.now();
    const phase = (name) => {
      const now = performance.now();
      timings[name] = Math.round(now - started);
      started = now;
    };
    this.plan = decodePlanView(raw);
    phase('decode');
    this.step = 0;
    this.steps = this.plan.makespan;
    this.playing = false;
    this.speed = 50;
    this.colourBy = this.plan.hasNodes ? 'node' : 'team';
    this.dirty = true;
    this.frameTimes = [];
    this.ready = false;
    this.setupScene(phase);
    this.setupPanel();
    this.fit();
    phase('panel');
    this.setStep(0);
    phase('first_frame');
    this.loop = this.loop.bind(this);
    this.lastFrame = performance.now();
    requestAnimationFrame(this.loop);
  }

  // --- Scene -----------------------------------------------------------------------------------

  setupScene(phase) {
    const container = $('scene');
    // Without a GPU (SwiftShader, llvmpipe) every fragment costs CPU time: no multisampling there.
    this.software = isSoftwareRenderer();
    this.renderer = new THREE.WebGLRenderer({ antialias: !this.software });
    this.renderer.setPixelRatio(this.software ? 1 : Math.min(window.devicePixelRatio || 1, 2));
    this.renderer.setSize(container.clientWidth, container.clientHeight);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf4f5f7);
    this.camera = new THREE.PerspectiveCamera(40, container.clientWidth / container.clientHeight, 0.1, 1e5);
    this.camera.up.set(0, 0, 1);  // the lattice's z is up
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => { this.dirty = true; });
    window.addEventListener('resize', () => this.resize());

    // No lights: every mesh is lit once into its vertex colours (meshes.js, faceShade), so one
    // shader program draws it all.
    const shaded = new THREE.MeshBasicMaterial({ vertexColors: true });

    // Lattice cell (x, y, z) is the cube [x, x + 1] x [y, y + 1] x [z, z + 1] (docs/formats.md):
    // everything is drawn about cell centres in `world`, shifted by half a cell.
    this.world = new THREE.Group();
    this.world.position.set(0.5, 0.5, 0.5);
    this.scene.add(this.world);
    const p = this.plan;
    // The base: cells at z = 0, its top face at z = 1/2; the depots on it.
    const { min, max } = p.base;
    const sx = max[0] - min[0] + 1, sy = max[1] - min[1] + 1;
    const base = new THREE.Mesh(shadedBox(sx, sy, 1, new THREE.Color(0xd3d7de)), shaded);
    base.position.set((min[0] + max[0]) / 2, (min[1] + max[1]) / 2, 0);
    this.world.add(base);
    // Grid lines between the cells; on a large base every 5th or 10th, or they merge into grey.
    const every = Math.max(sx, sy) <= 64 ? 1 : Math.max(sx, sy) <= 200 ? 5 : 10;
    const lines = [];
    for (let x = min[0] - 0.5; x <= max[0] + 0.5; x += every) lines.push(x, min[1] - 0.5, 0.502, x, max[1] + 0.5, 0.502);
    for (let y = min[1] - 0.5; y <= max[1] + 0.5; y += every) lines.push(min[0] - 0.5, y, 0.502, max[0] + 0.5, y, 0.502);
    const grid = new THREE.BufferGeometry();
    grid.setAttribute('position', new THREE.Float32BufferAttribute(lines, 3));
    this.world.add(new THREE.LineSegments(grid, new THREE.LineBasicMaterial({ color: 0x8d95a1 })));
    const depotBox = shadedBox(0.9, 0.9, 0.12, new THREE.Color(0xf28e2b));
    for (const [x, y] of p.depots) {
      const depot = new THREE.Mesh(depotBox, shaded);
      depot.position.set(x, y, 0.56);
      this.world.add(depot);
    }

    // The voxels, in the order they are placed: the first placedCount() are drawn, and the target
    // cells not yet placed as a ghost of the target's surface.
    const n = p.voxelCount;
    phase('site');
    this.surface = new VoxelSurface(p.cells, n, n <= kCuboctahedronLimit ? 'cuboctahedron' : 'cube');
    this.world.add(this.surface.mesh);
    phase('voxels');
    this.applyColours();
    phase('colours');
    this.ghosts = new GhostShell(p.cells, n, this.surface.neighbours);
    this.world.add(this.ghosts.mesh);
    phase('ghosts');

    // The robots. A SOLL-E: two feet on faces of its footholds, two legs, a body between them, and
    // the voxel it carries. An MMIC-I: a body inside its cell, drawn through the voxels around it.
    this.solle = p.robots.filter((robot) => robot.kind === 'soll-e');
    this.mmici = p.robots.filter((robot) => robot.kind === 'mmic-i');
    this.solleBoxes = new BoxBatch(kBoxesPerSolle * this.solle.length, shaded);
    this.bolterBoxes = new BoxBatch(this.mmici.length,
      new THREE.MeshBasicMaterial({ depthTest: false, transparent: true, opacity: 0.85 }));
    this.bolterBoxes.mesh.renderOrder = 10;
    this.world.add(this.solleBoxes.mesh, this.bolterBoxes.mesh);
    const c = new THREE.Color();
    this.solle.forEach((robot, i) => {
      teamColour(robot.team, c);
      if (robot.role === 'crane') c.multiplyScalar(0.6);
      for (let k = 0; k < 5; ++k) this.solleBoxes.setColour(kBoxesPerSolle * i + k, c);
      this.solleBoxes.setColour(kBoxesPerSolle * i + 5, c.set(0xffd166));  // the carried voxel
    });
    this.mmici.forEach((robot, i) => this.bolterBoxes.setColour(i, teamColour(robot.team, c).multiplyScalar(0.8)));
    phase('robots');
  }

  applyColours() {
    const p = this.plan;
    const c = new THREE.Color();
    for (let i = 0; i < p.voxelCount; ++i) this.surface.setColour(i, colourOf(this.colourBy, p, i, c));
    this.surface.commitColours();
    this.dirty = true;
  }

  /// Where every robot stands at `this.step`, drawn.
  /// Whether a cell at the camera's target spans fewer than kSimpleRobotPixels pixels: then the
  /// robots are drawn simply (placeRobots).
  robotsSmallOnScreen() {
    const distance = this.camera.position.distanceTo(this.controls.target);
    const height = this.renderer.domElement.height;
    const pixelsPerCell = height / (2 * distance * Math.tan(THREE.MathUtils.degToRad(this.camera.fov / 2)));
    return pixelsPerCell < kSimpleRobotPixels;
  }

  placeRobots() {
    const t = this.step;
    const simple = this.simpleRobots = this.robotsSmallOnScreen();
    const p = this.plan;
    const boxes = this.solleBoxes;
    const m = new THREE.Matrix4();
    const q = new THREE.Quaternion();
    const s = new THREE.Vector3();
    const yAxis = new THREE.Vector3(0, 1, 0);
    const zero = new THREE.Matrix4().makeScale(0, 0, 0);
    const a = new THREE.Vector3(), b = new THREE.Vector3(), ka = new THREE.Vector3(), kb = new THREE.Vector3();
    const na = new THREE.Vector3(), nb = new THREE.Vector3(), d = new THREE.Vector3(), mid = new THREE.Vector3();
    const segment = (box, from, to) => {
      d.subVectors(to, from);
      const length = d.length();
      if (length < 1e-6) return boxes.setMatrix(box, zero);
      q.setFromUnitVectors(yAxis, d.divideScalar(length));
      boxes.setMatrix(box, m.compose(mid.addVectors(from, to).multiplyScalar(0.5), q, s.set(0.16, length + 0.12, 0.16)),
        kNoEndsY);  // the ends lie inside the joints
    };
    this.solle.forEach((robot, i) => {
      const pose = p.soll_ePose(robot, t);  // [ax, ay, az, ad, bx, by, bz, bd]
      const at = kBoxesPerSolle * i;
      const foot = (k, centre, normal) => {
        const dir = p.directions[pose[4 * k + 3]];
        normal.set(dir[0], dir[1], dir[2]);
        centre.set(pose[4 * k], pose[4 * k + 1], pose[4 * k + 2]).addScaledVector(normal, 0.55);
        q.setFromUnitVectors(yAxis, normal);
        boxes.setMatrix(at + k, m.compose(centre, q, s.set(0.56, 0.1, 0.56)), simple ? kPlusY : kNoMinusY);
      };
      foot(0, a, na);
      foot(1, b, nb);
      ka.copy(a).addScaledVector(na, 0.5);
      kb.copy(b).addScaledVector(nb, 0.5);
      if (simple) {
        boxes.setMatrix(at + 2, zero);
        boxes.setMatrix(at + 4, zero);
      } else {
        segment(at + 2, a, ka);
        segment(at + 4, kb, b);
      }
      segment(at + 3, ka, kb);
      if (p.isCarrying(robot, t)) {
        d.addVectors(na, nb).normalize();
        mid.addVectors(ka, kb).multiplyScalar(0.5).addScaledVector(d, 0.3);
        boxes.setMatrix(at + 5, m.compose(mid, q.identity(), s.set(0.45, 0.45, 0.45)));
      } else {
        boxes.setMatrix(at + 5, zero);
      }
    });
    boxes.commit();
    this.mmici.forEach((robot, i) => {
      const [x, y, z] = p.mmic_iCell(robot, t);
      this.bolterBoxes.setMatrix(i, m.compose(a.set(x, y, z), q.identity(), s.set(0.42, 0.42, 0.3)));
    });
    this.bolterBoxes.commit();
  }

  fit() {
    const p = this.plan;
    const box = new THREE.Box3(
      new THREE.Vector3(p.base.min[0] - 0.5, p.base.min[1] - 0.5, -0.5),
      new THREE.Vector3(p.base.max[0] + 0.5, p.base.max[1] + 0.5, 0.5));
    for (let i = 0; i < p.voxelCount; ++i) box.expandByPoint(new THREE.Vector3(p.cells[3 * i], p.cells[3 * i + 1], p.cells[3 * i + 2] + 0.5));
    const sphere = box.getBoundingSphere(new THREE.Sphere());
    sphere.center.add(this.world.position);
    const distance = sphere.radius / Math.sin(THREE.MathUtils.degToRad(this.camera.fov / 2)) * 0.95;
    const direction = new THREE.Vector3(1.0, -1.35, 0.95).normalize();
    this.controls.target.copy(sphere.center);
    this.camera.position.copy(sphere.center).addScaledVector(direction, distance);
    this.camera.near = Math.max(0.05, distance / 1000);
    this.camera.far = distance * 20;
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.dirty = true;
  }

  resize() {
    const container = $('scene');
    this.camera.aspect = container.clientWidth / container.clientHeight;
    this.camera.updateProjectionMatrix();
    this.renderer.setSize(container.clientWidth, container.clientHeight);
    this.dirty = true;
  }

  render() {
    const start = performance.now();
    if (this.robotsSmallOnScreen() !== this.simpleRobots) this.placeRobots();  // zoomed across
    this.renderer.render(this.scene, this.camera);
    this.lastRenderMs = performance.now() - start;
    this.dirty = false;
  }

  loop(now) {
    const elapsed = now - this.lastFrame;
    this.lastFrame = now;
    if (this.playing) {
      this.playPosition = Math.min(this.steps, (this.playPosition ?? this.step) + this.speed * elapsed / 1000);
      const next = Math.floor(this.playPosition);
      if (next !== this.step) this.setStep(next);
      if (next >= this.steps) this.setPlaying(false);
    }
    if (this.measuring) {
      this.camera.position.applyAxisAngle(new THREE.Vector3(0, 0, 1), 0.004);  // a real redraw
      this.camera.lookAt(this.controls.target);
      this.dirty = true;
      this.frameTimes.push(elapsed);
    }
    if (this.dirty) this.render();
    requestAnimationFrame(this.loop);
  }

  // --- The contract (docs/viewer.md): what tests and tools read ---------------------------------

  /// Shows step t (clamped to [0, steps]); the scene is drawn when this returns.
  setStep(t) {
    const step = Math.max(0, Math.min(this.steps, Math.floor(Number(t) || 0)));
    this.step = step;
    if (!this.playing) this.playPosition = step;
    const placed = this.plan.placedBy(step);
    this.surface.setPlaced(placed);
    this.ghosts.setPlaced(placed);
    this.placeRobots();
    this.updatePanel();
    this.render();
    return step;
  }

  /// Voxels shown as placed at the step shown: those whose place step is at most it.
  placedCount() {
    return this.surface.placed;  // what the scene draws, set from the plan by setStep
  }

  /// Per robot, in the plan's order: a SOLL-E's two foot cells (the outside cells of its footholds'
  /// faces), an MMIC-I's cell, at the step shown.
  robotCells() {
    return this.plan.robots.map((robot) => this.plan.robotCells(robot, this.step));
  }

  /// A PNG of the current view, as a data URL.
  pngDataURL() {
    this.render();
    return this.renderer.domElement.toDataURL('image/png');
  }

  /// Redraws every frame for `seconds` (the camera turning slowly) and reports the frame times.
  measureFrames(seconds = 3) {
    this.frameTimes = [];
    this.measuring = true;
    return new Promise((resolve) => setTimeout(() => {
      this.measuring = false;
      const times = this.frameTimes.slice(1).sort((x, y) => x - y);
      const mean = times.reduce((sum, x) => sum + x, 0) / Math.max(1, times.length);
      resolve({ frames: times.length, mean_ms: mean, p95_ms: times[Math.floor(0.95 * (times.length - 1))] ?? 0,
        fps: mean > 0 ? 1000 / mean : 0, render_ms: this.lastRenderMs });
    }, seconds * 1000));
  }

  // --- Panel and timeline -----------------------------------------------------------------------

  setPlaying(on) {
    if (on && this.step >= this.steps) this.setStep(0);
    this.playing = on;
    this.playPosition = this.step;
    $('play').textContent = on ? 'Pause' : 'Play';
  }

  setupPanel() {
    const p = this.plan;
    const f = p.figures;
    $('title').textContent = p.scenario || 'voxplan plan';
    const teams = new Set(p.robots.map((r) => r.team).filter((k) => k !== null));
    $('summary').textContent = `${p.voxelCount.toLocaleString()} voxels, ${p.robots.length} robots` +
      (teams.size ? ` in ${teams.size} teams` : '') + `, ${p.depots.length} depot${p.depots.length === 1 ? '' : 's'}` +
      (f.order ? `, ${f.order} order` : '') +
      (p.poseStride > 1 ? `; a long plan: robots drawn every ${p.poseStride} steps, voxels at every step` : '');
    const number = (x, digits = 0) => (x === null || x === undefined ? '—' : Number(x).toLocaleString(undefined, { maximumFractionDigits: digits }));
    const rows = p.prebuilt ? [
      ['delivery run on a prebuilt structure', ''],
      ['makespan (all robots home)', number(f.makespan)],
    ] : [
      ['build time (last voxel placed)', number(f.build_time)],
      ['makespan (all robots home)', number(f.makespan)],
      ['baseline (sorted, 1 team ÷ teams)', number(f.baseline, 1)],
      ['build time ÷ baseline', f.baseline ? number(f.build_time / f.baseline, 3) : '—'],
      ['lower bound', f.lower_bound === null ? '—' : `${number(f.lower_bound)} (${f.bound_depot >= f.bound_work ? 'depot' : 'work'})`],
      ['build time ÷ bound', f.lower_bound ? number(f.build_time / f.lower_bound, 3) : '—'],
    ];
    $('figures').innerHTML = rows.map(([k, v]) => `<tr><td>${k}</td><td class="n">${v}</td></tr>`).join('');
    const percent = (x) => `${(100 * x).toFixed(1)}%`;
    $('roles-heading').textContent = p.prebuilt ? 'Roles over the plan' : 'Roles over the build';
    $('roles').innerHTML = '<tr><td></td><td class="n">busy</td><td class="n">waiting</td><td class="n">parked</td></tr>' +
      ['cargo', 'crane', 'bolter'].filter((role) => p.robots.some((r) => r.role === role)).map((role) => {
        const u = f.roles[role];
        return `<tr><td>${role}</td><td class="n">${percent(u.busy)}</td><td class="n">${percent(u.waiting)}</td>` +
          `<td class="n">${percent(1 - u.busy - u.waiting)}</td></tr>`;
      }).join('');
    const c = new THREE.Color();
    if (p.teams.length === 0) $('teams-heading').style.display = 'none';
    this.teamRows = p.teams.map((team) => {
      const row = document.createElement('div');
      row.className = 'team';
      row.innerHTML = `<span><span class="swatch" style="background:#${teamColour(team.id, c).getHexString()}"></span>${team.id}</span>` +
        `<div class="bar"><div style="background:#${c.getHexString()}"></div></div><span class="n"></span>`;
      $('teams').appendChild(row);
      return { team, bar: row.querySelector('.bar > div'), label: row.lastChild, shown: -1 };
    });

    const slider = $('slider');
    slider.max = String(this.steps);
    slider.addEventListener('input', () => { this.setPlaying(false); this.setStep(slider.valueAsNumber); });
    $('play').addEventListener('click', () => this.setPlaying(!this.playing));
    $('speed').addEventListener('change', (e) => { this.speed = Number(e.target.value); });
    $('colour-by').value = this.colourBy;
    $('colour-by').addEventListener('change', (e) => { this.colourBy = e.target.value; this.applyColours(); });
    if (!p.hasNodes) for (const v of ['node', 'level']) $('colour-by').querySelector(`option[value=${v}]`).disabled = true;
    $('show-ghosts').addEventListener('change', (e) => { this.ghosts.mesh.visible = e.target.checked; this.dirty = true; });
    $('show-robots').addEventListener('change', (e) => {
      for (const mesh of [this.solleBoxes.mesh, this.bolterBoxes.mesh]) mesh.visible = e.target.checked;
      this.dirty = true;
    });
    $('fit').addEventListener('click', () => this.fit());
    $('save-png').addEventListener('click', () => {
      const link = document.createElement('a');
      link.href = this.pngDataURL();
      link.download = `${(p.scenario || 'plan').replace(/[^\w.-]+/g, '_')}-step${this.step}.png`;
      link.click();
    });
  }

  updatePanel() {
    const t = this.step;
    $('slider').value = String(t);
    $('step-label').textContent = `step ${t.toLocaleString()} / ${this.steps.toLocaleString()} · ${this.placedCount().toLocaleString()} placed`;
    for (const row of this.teamRows) {
      const done = upperBound(row.team.placedAt, t);
      if (done === row.shown) continue;
      row.shown = done;
      row.bar.style.width = `${(100 * done / Math.max(1, row.team.placedAt.length)).toFixed(1)}%`;
      row.label.textContent = `${done} / ${row.team.placedAt.length}`;
    }
  }
}

const parseStarted = performance.now();
const raw = readPlanView();
const loadTimings = { parse: Math.round(performance.now() - parseStarted) };
if (!raw) {
  $('message').textContent = 'No plan in this page: write one with voxplan plan --html or voxplan view.';
  window.voxplanViewer = { ready: false, error: 'no plan view in the page' };
} else {
  try {
    const viewer = new Viewer(raw, loadTimings);
    viewer.ready = true;
    window.voxplanViewer = viewer;
  } catch (error) {
    $('message').textContent = `Cannot show this plan: ${error.message}`;
    window.voxplanViewer = { ready: false, error: String(error.message) };
    throw error;
  }
}
