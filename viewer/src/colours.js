// Colours of teams, G_C nodes, levels and build steps.
import * as THREE from 'three';

// Tableau 10, then golden-angle hues for more.
const kPalette = [0x4e79a7, 0xf28e2b, 0xe15759, 0x76b7b2, 0x59a14f, 0xedc948, 0xb07aa1, 0xff9da7, 0x9c755f, 0xbab0ac];

/// The colour of category k (a team, a node, a level) into `c`.
export function categoryColour(k, c) {
  if (k === null || k === undefined || k < 0) return c.set(0x9aa3ae);
  if (k < kPalette.length) return c.set(kPalette[k]);
  return c.setHSL(((k * 0.618034) % 1 + 1) % 1, 0.55, 0.55);
}

export function teamColour(team, c) { return categoryColour(team, c); }

/// The colour of voxel i in mode `by` ("node", "team", "step", "level") into `c`.
export function colourOf(by, plan, i, c) {
  switch (by) {
    case 'team': return categoryColour(plan.team[i], c);
    case 'level': return categoryColour(plan.level[i], c);
    case 'step': {
      if (plan.placedAt[i] < 0) return c.set(0x9aa3ae);
      const f = plan.lastPlace > 0 ? plan.placedAt[i] / plan.lastPlace : 0;
      return c.setHSL(0.66 - 0.66 * f, 0.65, 0.5);  // blue (first) to red (last)
    }
    default: return categoryColour(plan.node[i], c);
  }
}
