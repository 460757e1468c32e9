// The viewer's geometry, merged into a few buffers drawn in one call each. Chromium without a GPU
// (SwiftShader, as in the browser test) pays per instance of an InstancedMesh: 2,782 instanced
// cuboctahedra drew at 4 frames per second, the same triangles merged at 30 or more (docs/viewer.md).
// So the voxels are one mesh whose index buffer lists only the faces that can be seen at the step
// shown — a face whose neighbour cell holds a placed voxel, or the base, is left out (the usual
// face culling of voxel renderers) — and the robots are boxes written into one buffer per step.
import * as THREE from 'three';
import { ConvexGeometry } from 'three/examples/jsm/geometries/ConvexGeometry.js';

// THREE.BoxGeometry's faces, in its order (+x, -x, +y, -y, +z, -z): 4 vertices and 6 indices each.
const kFaceNormals = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]];
const kNone = -1;  // no target voxel there: the face is seen
const kBase = -2;  // the base: the face is never seen

// A light from above, in front and to the left of the default view, plus sky light by height.
const kLight = new THREE.Vector3(0.45, -0.65, 0.85).normalize();

/// The brightness of a face with unit normal (x, y, z): ambient, sky and one directional light.
/// Everything in the scene is lit this way, once, into vertex colours: one cheap shader program.
export function faceShade(x, y, z) {
  const diffuse = Math.max(0, x * kLight.x + y * kLight.y + z * kLight.z);
  return 0.5 + 0.15 * z + 0.45 * diffuse;
}

/// A box of size (sx, sy, sz) centred at the origin, in `colour`, lit (faceShade) into its vertex
/// colours; draw it with a MeshBasicMaterial({ vertexColors: true }).
export function shadedBox(sx, sy, sz, colour) {
  const box = new THREE.BoxGeometry(sx, sy, sz);
  const n = box.getAttribute('normal').array;
  const c = new Float32Array(n.length);
  for (let j = 0; j < n.length; j += 3) {
    const shade = faceShade(n[j], n[j + 1], n[j + 2]);
    c[j] = colour.r * shade; c[j + 1] = colour.g * shade; c[j + 2] = colour.b * shade;
  }
  box.setAttribute('color', new THREE.BufferAttribute(c, 3));
  box.deleteAttribute('normal');
  return box;
}

/// A cuboctahedron, the ARMADAS voxel: the convex hull of the cube's edge midpoints, its square
/// faces on the cell's faces, where neighbours join. Non-indexed, 20 triangles.
export function cuboctahedron(scale) {
  const h = 0.5 * scale;
  const points = [];
  for (const a of [-h, h]) {
    for (const b of [-h, h]) {
      points.push(new THREE.Vector3(a, b, 0), new THREE.Vector3(a, 0, b), new THREE.Vector3(0, a, b));
    }
  }
  return new ConvexGeometry(points);
}

/// The cuboctahedron's triangles reordered by part: the two of the square on each cell face, in
/// THREE.BoxGeometry's face order (+x, -x, +y, -y, +z, -z), then the eight corner triangles.
function cuboctahedronByFace(scale) {
  const hull = cuboctahedron(scale);
  const g = hull.index ? hull.toNonIndexed() : hull;
  const p = g.getAttribute('position').array, n = g.getAttribute('normal').array;
  const order = [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]];
  const buckets = Array.from({ length: 7 }, () => []);
  for (let t = 0; t < p.length / 9; ++t) {
    // the face normal of triangle t (ConvexGeometry's normals are per face)
    const nx = n[9 * t], ny = n[9 * t + 1], nz = n[9 * t + 2];
    let k = order.findIndex(([x, y, z]) => x * nx + y * ny + z * nz > 0.99);
    if (k < 0) k = 6;
    buckets[k].push(t);
  }
  const position = [], normal = [];
  for (const bucket of buckets) {
    for (const t of bucket) {
      for (let j = 0; j < 9; ++j) {
        position.push(p[9 * t + j]);
        normal.push(n[9 * t + j]);
      }
    }
  }
  const out = new THREE.BufferGeometry();
  out.setAttribute('position', new THREE.Float32BufferAttribute(position, 3));
  out.setAttribute('normal', new THREE.Float32BufferAttribute(normal, 3));
  return out;
}

/// For voxel i (in the plan view's order) and face k, the index of the voxel beyond the face, or
/// kNone, or kBase (under a voxel at z = 1).
function faceNeighbours(cells, n) {
  // A dense grid over the bounding box (one cell of margin) where it is small enough, else a map.
  let lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  for (let i = 0; i < 3 * n; ++i) {
    lo[i % 3] = Math.min(lo[i % 3], cells[i]);
    hi[i % 3] = Math.max(hi[i % 3], cells[i]);
  }
  const size = [0, 1, 2].map((a) => (n ? hi[a] - lo[a] + 3 : 1));
  const key = (x, y, z) => ((x - lo[0] + 1) * size[1] + (y - lo[1] + 1)) * size[2] + (z - lo[2] + 1);
  const volume = size[0] * size[1] * size[2];
  let lookup;
  if (volume <= 64e6) {
    const grid = new Int32Array(volume).fill(kNone);
    for (let i = 0; i < n; ++i) grid[key(cells[3 * i], cells[3 * i + 1], cells[3 * i + 2])] = i;
    lookup = (k) => grid[k];
  } else {
    const index = new Map();
    for (let i = 0; i < n; ++i) index.set(key(cells[3 * i], cells[3 * i + 1], cells[3 * i + 2]), i);
    lookup = (k) => index.get(k) ?? kNone;
  }
  const out = new Int32Array(6 * n);
  for (let i = 0; i < n; ++i) {
    const x = cells[3 * i], y = cells[3 * i + 1], z = cells[3 * i + 2];
    for (let k = 0; k < 6; ++k) {
      const [dx, dy, dz] = kFaceNormals[k];
      out[6 * i + k] = z + dz <= 0 ? kBase : lookup(key(x + dx, y + dy, z + dz));
    }
  }
  return out;
}

/// The voxels: one mesh holding only the parts that can be seen at the step shown — a cube's faces
/// whose neighbour cell holds no voxel placed by then (nor the base), or a cuboctahedron whose six
/// neighbours are not all placed — copied from the voxels' vertices into a small buffer at each
/// step. (An index buffer over every voxel's vertices drew the same triangles, but SwiftShader
/// then shaded the whole vertex range: 15 ms of a frame for the 10^5-voxel block.)
export class VoxelSurface {
  /// shape: 'cube' or 'cuboctahedron'.
  constructor(cells, n, shape) {
    this.n = n;
    this.cells = cells;
    this.shape = shape;
    this.neighbours = faceNeighbours(cells, n);
    const template = shape === 'cube' ? new THREE.BoxGeometry(1, 1, 1) : cuboctahedronByFace(1);
    const tp = template.getAttribute('position').array;
    const tn = template.getAttribute('normal').array;
    this.vertsPerVoxel = tp.length / 3;
    // A part is what is shown or left out as one: a cube's face (4 vertices, two triangles), or of
    // a cuboctahedron (not indexed) one square face, on a cell face (6 vertices), or its eight
    // corner triangles together (24 vertices), seen through the gaps between voxels. Full size, so
    // neighbours' squares meet: with the squares between placed voxels left out, a gap would show.
    if (shape === 'cube') {
      this.partsPerVoxel = 6;
      this.vertsPerPart = 4;
      const ti = template.index.array;
      this.partIndex = Array.from(ti.slice(0, 6));  // face 0; every face has the same pattern
    } else {
      this.partsPerVoxel = 7;
      this.vertsPerPart = 1;  // parts differ in size: the buffers are sized and indexed by vertex
      this.partIndex = [0];
      this.partVerts = [6, 6, 6, 6, 6, 6, 24];
      this.partStart = [0, 6, 12, 18, 24, 30, 36];
    }
    this.positions = new Float32Array(n * tp.length);
    for (let i = 0; i < n; ++i) {
      const x = cells[3 * i], y = cells[3 * i + 1], z = cells[3 * i + 2];
      for (let j = 0, at = i * tp.length; j < tp.length; j += 3, at += 3) {
        this.positions[at] = tp[j] + x;
        this.positions[at + 1] = tp[j + 1] + y;
        this.positions[at + 2] = tp[j + 2] + z;
      }
    }
    this.colours = new Uint8Array(n * tp.length);
    // Lit once, here: the shade of each template vertex's face (the light is fixed to the
    // lattice), multiplied into the vertex colours, so the fragment shader only copies a colour.
    this.shade = new Float32Array(this.vertsPerVoxel);
    for (let j = 0; j < this.vertsPerVoxel; ++j) this.shade[j] = faceShade(tn[3 * j], tn[3 * j + 1], tn[3 * j + 2]);
    this.mesh = new THREE.Mesh(new THREE.BufferGeometry(), new THREE.MeshBasicMaterial({ vertexColors: true }));
    this.mesh.frustumCulled = false;
    this.capacity = 0;
    this.placed = -1;
    this.faces = 0;
    this.setPlaced(0);
  }

  /// Room for `parts` parts in the buffers drawn (grown by doubling).
  reserve(parts) {
    if (parts <= this.capacity && this.capacity > 0) return;
    let capacity = Math.max(1024, this.capacity);
    while (capacity < parts) capacity *= 2;
    const most = this.partVerts ? this.vertsPerVoxel : this.partsPerVoxel;  // parts or vertices
    capacity = Math.min(capacity, Math.max(1, this.n * most));
    const verts = capacity * this.vertsPerPart, pattern = this.partIndex;
    const index = new Uint32Array(capacity * pattern.length);
    for (let p = 0; p < capacity; ++p)
      for (let j = 0; j < pattern.length; ++j) index[p * pattern.length + j] = p * this.vertsPerPart + pattern[j];
    const geometry = new THREE.BufferGeometry();
    this.position = new THREE.BufferAttribute(new Float32Array(verts * 3), 3).setUsage(THREE.DynamicDrawUsage);
    this.colour = new THREE.BufferAttribute(new Uint8Array(verts * 3), 3, true).setUsage(THREE.DynamicDrawUsage);
    geometry.setAttribute('position', this.position);
    geometry.setAttribute('color', this.colour);
    geometry.setIndex(new THREE.BufferAttribute(index, 1));
    geometry.boundingSphere = new THREE.Sphere(new THREE.Vector3(), Infinity);
    this.mesh.geometry.dispose();
    this.mesh.geometry = geometry;
    this.capacity = capacity;
  }

  /// Draws voxels [0, placed): O(placed).
  setPlaced(placed, force = false) {
    if (placed === this.placed && !force) return;
    this.placed = placed;
    const nb = this.neighbours, per = this.partsPerVoxel, floats = this.vertsPerPart * 3;
    const seen = (u) => u === kNone || u >= placed;
    // Which parts show, first, to size the buffers.
    const shown = [];
    for (let i = 0; i < placed; ++i) {
      if (per === 6) {
        for (let k = 0; k < 6; ++k) if (seen(nb[6 * i + k])) shown.push(6 * i + k);
      } else {  // a cuboctahedron: its squares seen, and its corners if any square is
        let any = false;
        for (let k = 0; k < 6; ++k) {
          if (seen(nb[6 * i + k])) {
            shown.push(7 * i + k);
            any = true;
          }
        }
        if (any) shown.push(7 * i + 6);
      }
    }
    if (per === 7) return this.setPlacedParts(shown);
    const quads = per === 6 ? this.mergeRuns(shown) : null;
    const parts = quads ? quads.length / 2 : shown.length;
    this.reserve(parts);
    const position = this.position.array, colour = this.colour.array;
    if (quads) {
      this.writeMerged(quads, position, colour);
    } else {
      for (let q = 0; q < shown.length; ++q) {
        const from = shown[q] * floats;
        position.set(this.positions.subarray(from, from + floats), q * floats);
        colour.set(this.colours.subarray(from, from + floats), q * floats);
      }
    }
    const used = Math.max(1, parts * floats);
    for (const attribute of [this.position, this.colour]) {
      attribute.clearUpdateRanges();
      attribute.addUpdateRange(0, used);
      attribute.needsUpdate = true;
    }
    this.faces = parts * this.partIndex.length / 3;
    this.mesh.geometry.setDrawRange(0, parts * this.partIndex.length);
  }

  /// Draws the cuboctahedron parts `shown` (7 i + k: square k, or 6 for the corners), packed.
  setPlacedParts(shown) {
    let verts = 0;
    for (const part of shown) verts += this.partVerts[part % 7];
    this.reserve(verts);
    const position = this.position.array, colour = this.colour.array;
    let at = 0;
    for (const part of shown) {
      const i = Math.floor(part / 7), k = part % 7;
      const from = (i * this.vertsPerVoxel + this.partStart[k]) * 3, length = this.partVerts[k] * 3;
      position.set(this.positions.subarray(from, from + length), at);
      colour.set(this.colours.subarray(from, from + length), at);
      at += length;
    }
    for (const attribute of [this.position, this.colour]) {
      attribute.clearUpdateRanges();
      attribute.addUpdateRange(0, Math.max(1, at));
      attribute.needsUpdate = true;
    }
    this.faces = verts / 3;
    this.mesh.geometry.setDrawRange(0, verts);
  }

  /// Cube faces seen, merged into runs: faces of one direction in one row of one plane, next to
  /// each other along the row and of one colour, become one quad (the usual merging of voxel
  /// renderers, along one axis: the finished 100 x 100 x 10 block draws 320 quads, not 14,000).
  /// Returns pairs (first face, last face) of each run, in parts (6 i + k).
  mergeRuns(shown) {
    const rows = new Map();
    for (const part of shown) {
      const i = Math.floor(part / 6), k = part % 6;
      const axis = k >> 1, u = (axis + 1) % 3, w = (axis + 2) % 3;
      const c = this.cell(i);
      const key = `${k},${c[axis]},${c[w]}`;
      let row = rows.get(key);
      if (!row) rows.set(key, (row = []));
      row.push([c[u], part]);
    }
    const runs = [];
    const colours = this.colours, floats = this.vertsPerPart * 3;
    const sameColour = (a, b) => colours[a * floats] === colours[b * floats] &&
      colours[a * floats + 1] === colours[b * floats + 1] && colours[a * floats + 2] === colours[b * floats + 2];
    for (const row of rows.values()) {
      row.sort((a, b) => a[0] - b[0]);
      let first = row[0], last = row[0];
      for (let j = 1; j <= row.length; ++j) {
        const next = row[j];
        if (next && next[0] === last[0] + 1 && sameColour(next[1], first[1])) {
          last = next;
          continue;
        }
        runs.push(first[1], last[1]);
        first = last = next;
      }
    }
    return runs;
  }

  /// Writes each run (first, last face) as one quad: the corners on the row's low side from the
  /// first face, those on its high side from the last.
  writeMerged(runs, position, colour) {
    const floats = this.vertsPerPart * 3, p = this.positions, c = this.colours;
    for (let q = 0; q < runs.length / 2; ++q) {
      const first = runs[2 * q], last = runs[2 * q + 1];
      const k = first % 6, u = ((k >> 1) + 1) % 3;
      // A corner is on the high side along u if it lies above its face's centre.
      let centre = 0;
      for (let t = 0; t < 4; ++t) centre += p[first * floats + 3 * t + u] / 4;
      for (let v = 0; v < 4; ++v) {
        const a = first * floats + 3 * v;
        const from = p[a + u] > centre ? last * floats + 3 * v : a;
        for (let t = 0; t < 3; ++t) {
          position[q * floats + 3 * v + t] = p[from + t];
          colour[q * floats + 3 * v + t] = c[a + t];
        }
      }
    }
  }

  /// Voxel i's cell.
  cell(i) { return [this.cells[3 * i], this.cells[3 * i + 1], this.cells[3 * i + 2]]; }

  /// Sets voxel i's colour (call commitColours after).
  setColour(i, c) {
    const a = this.colours, shade = this.shade;
    for (let k = 0, j = i * this.vertsPerVoxel * 3; k < this.vertsPerVoxel; ++k, j += 3) {
      a[j] = Math.min(255, Math.round(255 * c.r * shade[k]));
      a[j + 1] = Math.min(255, Math.round(255 * c.g * shade[k]));
      a[j + 2] = Math.min(255, Math.round(255 * c.b * shade[k]));
    }
  }

  commitColours() { if (this.placed >= 0) this.setPlaced(this.placed, true); }
}

/// The target's outer surface (faces with no target voxel beyond them), per voxel in the plan
/// view's order, drawn for the voxels not yet placed: a suffix of the buffer, so O(1) per step.
export class GhostShell {
  constructor(cells, n, neighbours) {
    const positions = [];
    this.start = new Int32Array(n + 1);
    const box = new THREE.BoxGeometry(0.98, 0.98, 0.98);
    const p = box.getAttribute('position').array, index = box.index.array;
    for (let i = 0; i < n; ++i) {
      this.start[i] = positions.length / 3;
      const x = cells[3 * i], y = cells[3 * i + 1], z = cells[3 * i + 2];
      for (let k = 0; k < 6; ++k) {
        if (neighbours[6 * i + k] !== kNone) continue;
        for (let j = 6 * k; j < 6 * k + 6; ++j) positions.push(p[3 * index[j]] + x, p[3 * index[j] + 1] + y, p[3 * index[j] + 2] + z);
      }
    }
    this.start[n] = positions.length / 3;
    this.geometry = new THREE.BufferGeometry();
    this.geometry.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
    this.geometry.boundingSphere = new THREE.Sphere(new THREE.Vector3(), Infinity);
    this.mesh = new THREE.Mesh(this.geometry, new THREE.MeshBasicMaterial({
      color: 0x7d8796, transparent: true, opacity: 0.14, depthWrite: false, side: THREE.DoubleSide }));
    this.mesh.frustumCulled = false;
    this.n = n;
  }

  setPlaced(placed) {
    const from = this.start[Math.min(placed, this.n)];
    this.geometry.setDrawRange(from, this.start[this.n] - from);
  }
}

/// Which faces of a box are drawn (BoxBatch.setMatrix): bit k for face k in THREE.BoxGeometry's
/// order (+x, -x, +y, -y, +z, -z). A face that is never seen — a foot's sole on the voxel it stands
/// on, a leg's ends inside the joints — is left out: software WebGL pays per triangle.
export const kAllFaces = 0b111111;
export const kNoMinusY = kAllFaces & ~(1 << 3);
export const kNoEndsY = kAllFaces & ~(1 << 2) & ~(1 << 3);
export const kPlusY = 1 << 2;

/// Boxes written into one buffer: `capacity` boxes, each placed by a matrix per step (a zero matrix
/// hides one) with the faces it shows, each with a fixed colour, lit by faceShade as it is placed.
/// commit packs the faces shown into the front of the drawn buffers: SwiftShader shades every vertex
/// in an index buffer's range, so hidden faces must not lie in it. O(capacity) per commit.
export class BoxBatch {
  constructor(capacity, material) {
    const box = new THREE.BoxGeometry(1, 1, 1);
    this.tp = box.getAttribute('position').array;
    this.tn = box.getAttribute('normal').array;
    const ti = box.index.array;
    this.vertsPerBox = this.tp.length / 3;  // 24: 4 per face
    this.capacity = Math.max(1, capacity);
    this.faces = new Uint8Array(this.capacity);
    // Per box, as placed: positions and colours of its 24 vertices.
    this.placedPosition = new Float32Array(this.capacity * this.tp.length);
    this.placedColour = new Float32Array(this.capacity * this.tp.length);
    // Drawn: the faces shown, packed; face f of the packed list uses vertices 4f .. 4f + 3.
    const faces = 6 * this.capacity;
    const index = new Uint32Array(6 * faces);
    for (let f = 0; f < faces; ++f) for (let j = 0; j < 6; ++j) index[6 * f + j] = 4 * f + ti[j];
    this.geometry = new THREE.BufferGeometry();
    this.position = new THREE.BufferAttribute(new Float32Array(12 * faces), 3).setUsage(THREE.DynamicDrawUsage);
    this.colour = new THREE.BufferAttribute(new Float32Array(12 * faces), 3).setUsage(THREE.DynamicDrawUsage);
    this.geometry.setAttribute('position', this.position);
    this.geometry.setAttribute('color', this.colour);
    this.geometry.setIndex(new THREE.BufferAttribute(index, 1));
    this.geometry.setDrawRange(0, 0);
    this.geometry.boundingSphere = new THREE.Sphere(new THREE.Vector3(), Infinity);
    this.baseColour = new Float32Array(this.capacity * 3);
    material.vertexColors = true;
    this.mesh = new THREE.Mesh(this.geometry, material);
    this.mesh.frustumCulled = false;
    this.normalMatrix = new THREE.Matrix3();
    this.v = new THREE.Vector3();
  }

  setColour(b, c) {
    this.baseColour[3 * b] = c.r;
    this.baseColour[3 * b + 1] = c.g;
    this.baseColour[3 * b + 2] = c.b;
  }

  /// Places box b by matrix m (a unit box centred at the origin, transformed), showing `faces` (a
  /// mask as kAllFaces); a matrix of determinant 0 hides it.
  setMatrix(b, m, faces = kAllFaces) {
    if (m.determinant() === 0) {
      this.faces[b] = 0;
      return;
    }
    this.faces[b] = faces;
    const p = this.placedPosition, col = this.placedColour, v = this.v;
    const r = this.baseColour[3 * b], g = this.baseColour[3 * b + 1], bl = this.baseColour[3 * b + 2];
    this.normalMatrix.getNormalMatrix(m);
    for (let j = 0, at = b * this.vertsPerBox * 3; j < this.tp.length; j += 3, at += 3) {
      v.set(this.tp[j], this.tp[j + 1], this.tp[j + 2]).applyMatrix4(m);
      p[at] = v.x; p[at + 1] = v.y; p[at + 2] = v.z;
      v.set(this.tn[j], this.tn[j + 1], this.tn[j + 2]).applyMatrix3(this.normalMatrix).normalize();
      const shade = faceShade(v.x, v.y, v.z);
      col[at] = r * shade; col[at + 1] = g * shade; col[at + 2] = bl * shade;
    }
  }

  /// Uploads the boxes as placed: the faces shown, packed, and only they are drawn.
  commit() {
    const p = this.position.array, col = this.colour.array;
    let used = 0;  // faces packed
    for (let b = 0; b < this.capacity; ++b) {
      const faces = this.faces[b];
      if (!faces) continue;
      for (let k = 0; k < 6; ++k) {
        if (!(faces & (1 << k))) continue;
        const from = (b * this.vertsPerBox + 4 * k) * 3;
        p.set(this.placedPosition.subarray(from, from + 12), 12 * used);
        col.set(this.placedColour.subarray(from, from + 12), 12 * used);
        ++used;
      }
    }
    this.geometry.setDrawRange(0, 6 * used);
    for (const attribute of [this.position, this.colour]) {
      attribute.clearUpdateRanges();
      attribute.addUpdateRange(0, 12 * used);
      attribute.needsUpdate = true;
    }
  }
}
