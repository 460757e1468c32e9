// Reads the plan view JSON (docs/formats.md, "Plan view") into arrays the viewer indexes by step.

/// The first index in [0, end) whose value is greater than t, in the sorted `values`. O(log n).
export function upperBound(values, t, end = values.length) {
  let lo = 0, hi = end;
  while (lo < hi) {
    const mid = (lo + hi) >>> 1;
    if (values[mid] <= t) lo = mid + 1; else hi = mid;
  }
  return lo;
}

const kSolleStride = 9;  // t, then two feet of (cell x, y, z, direction index)
const kMmiciStride = 4;  // t, then the cell x, y, z

function decodeRobot(robot) {
  const stride = robot.kind === 'soll-e' ? kSolleStride : kMmiciStride;
  const poses = Int32Array.from(robot.poses);
  if (poses.length === 0 || poses.length % stride !== 0) throw new Error(`robot ${robot.id}: poses are not runs of ${stride}`);
  const runs = poses.length / stride;
  const starts = new Int32Array(runs);
  for (let k = 0; k < runs; ++k) starts[k] = poses[k * stride];
  const carrying = Int32Array.from(robot.carrying || []);
  const carryStarts = carrying.filter((_, i) => i % 2 === 0);
  return { id: robot.id, kind: robot.kind, role: robot.role, team: robot.team, stride, poses, starts,
    carrying, carryStarts };
}

/// The decoded plan view, with lookups by step. Throws on a document that is not a plan view.
export function decodePlanView(raw) {
  if (!raw || raw.format !== 'voxplan-plan-view') throw new Error('not a voxplan plan view');
  if (raw.version !== 1) throw new Error(`plan view version ${raw.version} (this viewer reads 1)`);
  const v = raw.voxels;
  const n = v.placed_at.length;
  if (v.cells.length !== 3 * n) throw new Error('voxels.cells does not hold 3 numbers per voxel');
  const placedAt = Int32Array.from(v.placed_at);
  let placedEnd = 0;  // placed voxels first, by step; never-placed ones (-1) after them
  while (placedEnd < n && placedAt[placedEnd] >= 0) ++placedEnd;
  const team = Int32Array.from(v.team);
  const teamIds = [...new Set(raw.robots.map((r) => r.team).filter((k) => k !== null))].sort((a, b) => a - b);
  const byTeam = new Map(teamIds.map((id) => [id, []]));
  for (let i = 0; i < placedEnd; ++i) byTeam.get(team[i])?.push(placedAt[i]);
  const robots = raw.robots.map(decodeRobot);
  const node = Int32Array.from(v.node);
  const level = Int32Array.from(v.level);
  let lastPlace = 0;
  for (let i = 0; i < placedEnd; ++i) lastPlace = Math.max(lastPlace, placedAt[i]);

  const run = (robot, t) => {
    const k = Math.max(0, upperBound(robot.starts, t) - 1);
    return robot.poses.subarray(k * robot.stride + 1, (k + 1) * robot.stride);
  };
  return {
    scenario: raw.scenario,
    base: raw.base,
    depots: raw.depots,
    directions: raw.directions,
    timings: raw.timings,
    makespan: raw.makespan,
    poseStride: raw.pose_stride || 1,
    prebuilt: raw.prebuilt,
    figures: raw.figures,
    voxelCount: n,
    cells: Int32Array.from(v.cells),
    placedAt, placedEnd, team, node, level, lastPlace,
    hasNodes: node.some((x) => x >= 0),
    robots,
    teams: teamIds.map((id) => ({ id, placedAt: Int32Array.from(byTeam.get(id)) })),
    /// Voxels placed by step t (place step <= t).
    placedBy(t) { return upperBound(placedAt, t, placedEnd); },
    /// A SOLL-E's pose at step t: [ax, ay, az, ad, bx, by, bz, bd] (foothold cell, face direction).
    soll_ePose: run,
    /// An MMIC-I's cell at step t.
    mmic_iCell: run,
    /// True if the robot holds a voxel at step t.
    isCarrying(robot, t) {
      const k = upperBound(robot.carryStarts, t) - 1;
      return k >= 0 && t < robot.carrying[2 * k + 1];
    },
    /// The contract's robot cells: a SOLL-E's two foot cells (outside its footholds' faces), an
    /// MMIC-I's cell.
    robotCells(robot, t) {
      const p = run(robot, t);
      if (robot.kind !== 'soll-e') return [p[0], p[1], p[2]];
      const out = (k) => {
        const d = raw.directions[p[4 * k + 3]];
        return [p[4 * k] + d[0], p[4 * k + 1] + d[1], p[4 * k + 2] + d[2]];
      };
      return [out(0), out(1)];
    },
  };
}
