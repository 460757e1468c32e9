#!/usr/bin/env python3
"""Writes the scenario files of examples/: the paper's three configurations (§IV, Fig. 5) and a
configuration like Fig. 3 whose hanging layers are unreachable from the ground until flipped.
Run from the repository root: python3 scripts/make_example_scenarios.py"""
import json


def box(x0, y0, sx, sy, sz, z0=1):
    return [[x, y, z] for z in range(z0, z0 + sz) for y in range(y0, y0 + sy) for x in range(x0, x0 + sx)]


def pillars(count_per_side, width, height, gap):
    step = width + gap
    cells = []
    for j in range(count_per_side):
        for i in range(count_per_side):
            cells += box(i * step, j * step, width, width, height)
    return cells


def write(name, description, voxels):
    with open(f"examples/{name}.json", "w") as f:
        f.write('{\n  "name": "%s",\n  "description": "%s",\n  "voxels": [\n' % (name, description))
        f.write(",\n".join("    [%d, %d, %d]" % tuple(v) for v in voxels))
        f.write("\n  ]\n}\n")


write("block_6x6x6", "Paper configuration 1: a 6x6x6 block (216 voxels)", box(0, 0, 6, 6, 6))
write("four_pillars_3x3x6", "Paper configuration 2: four 3x3 pillars, 6 high, 6 cells apart (216 voxels)",
      pillars(2, 3, 6, 6))
write("nine_pillars_2x2x6", "Paper configuration 3: nine 2x2 pillars, 6 high, 6 cells apart (216 voxels)",
      pillars(3, 2, 6, 6))
# Like Fig. 3: a post carries a beam at z = 4; below the beam hangs a layer at z = 3 and, under its
# end, a cell at z = 2. Neither hanging slice is reachable from the ground until its edge is flipped.
fig3 = [[0, 0, z] for z in range(1, 5)] + [[x, 0, 4] for x in range(1, 6)]
fig3 += [[x, 0, 3] for x in range(3, 6)] + [[5, 0, 2]]
write("fig3_hanging_layers", "Like the paper's Fig. 3: layers hanging from a beam, built after flipping", fig3)
# A bridge: two 2x2 towers carry a deck at z = 5; a 2x1 curtain hangs from the deck's middle down to
# z = 2, and a small tower stands on the deck. G_C branches, merges and has flipped (hanging) nodes.
bridge = box(0, 0, 2, 2, 4) + box(8, 0, 2, 2, 4) + box(0, 0, 10, 2, 1, z0=5)
bridge += box(4, 0, 2, 1, 3, z0=2) + box(4, 1, 2, 1, 2, z0=6)
write("bridge_with_curtain", "Two towers, a deck, a curtain hanging from the deck and a turret on it", bridge)
