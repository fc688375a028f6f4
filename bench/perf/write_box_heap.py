#!/usr/bin/env python3
"""Writes a seeded heap of N boxes as a supportbench scene (not yet settled), for the
bounded-work benchmark (bench/perf/bounded_work_bench.sh):

    bench/perf/write_box_heap.py N SEED OUT.json

The heap is a stepped pyramid of layers on one static table. Layer k is a square grid of
cells (11 cm pitch; 3 fewer cells per side than the layer below, so that its cells sit
half a cell off those below and every box rests on up to four). Each cell holds one box: cube 4-8 cm, brick
(6-8 x 4-8 x 3-6 cm) or board (8 x 5-8 x 1-2 cm) with a yaw within 10 degrees (its footprint
stays inside the cell), at a seeded spot inside its cell, placed 0.5 mm above the highest top under its footprint. Boxes
with little support tip over when the heap is settled (`supportbench settle`), as in a real
heap; the table is larger than the heap by 0.5 m on each side. Layers fill from the bottom up
until N boxes are placed, so every box touches the heap: one contact group of N objects, the
worst case for ground truth by removal (sim/removal_scope.h). Ids are "box00000" onwards.
Python's random.Random(SEED) draws everything, so the file is a function of N and SEED.

With --regular every box is 10 x 10 x 5 cm, unturned, at its cell's centre: each upper box
rests on the corners of four below with its centre of mass over their middle, so the
pyramid is at rest as written (ground truth needs no settle first).
"""
import json
import math
import random
import sys

PITCH_M = 0.11
GAP_M = 0.0005


def footprint_half_extents(size, yaw):
    """Half extents along x, y of a box's footprint turned by yaw about z."""
    c, s = abs(math.cos(yaw)), abs(math.sin(yaw))
    return 0.5 * (c * size[0] + s * size[1]), 0.5 * (s * size[0] + c * size[1])


def draw_box(rng):
    kind = rng.random()
    if kind < 0.35:
        s = rng.uniform(0.04, 0.08)
        return [s, s, s]
    if kind < 0.8:
        return [rng.uniform(0.06, 0.08), rng.uniform(0.04, 0.08), rng.uniform(0.03, 0.06)]
    return [0.08, rng.uniform(0.05, 0.08), rng.uniform(0.01, 0.02)]


def layer_sides(n):
    """Cells per side of each layer, bottom first, so that the layers hold at least n."""
    base = 1
    while sum(max(base - 3 * k, 1) ** 2 for k in range(base // 3 + 1)) < n:
        base += 1
    return [max(base - 3 * k, 1) for k in range(base // 3 + 1)]


def main():
    regular = "--regular" in sys.argv
    args = [a for a in sys.argv[1:] if a != "--regular"]
    n, seed, path = int(args[0]), int(args[1]), args[2]
    rng = random.Random(seed)
    sides = layer_sides(n)
    placed = []  # (lo_x, hi_x, lo_y, hi_y, top_z)
    objects = []
    for level, side in enumerate(sides):
        for row in range(side):
            for col in range(side):
                if len(objects) == n:
                    break
                size = [0.10, 0.10, 0.05] if regular else draw_box(rng)
                yaw = 0.0 if regular else math.radians(rng.uniform(-10, 10))
                hx, hy = footprint_half_extents(size, yaw)
                cx = (col - (side - 1) / 2) * PITCH_M
                cy = (row - (side - 1) / 2) * PITCH_M
                jitter = 0.0 if regular else 1.0
                x = cx + jitter * rng.uniform(-1, 1) * max(0.0, 0.5 * PITCH_M - hx - 0.002)
                y = cy + jitter * rng.uniform(-1, 1) * max(0.0, 0.5 * PITCH_M - hy - 0.002)
                base_z = 0.0
                for lo_x, hi_x, lo_y, hi_y, top in placed:
                    if lo_x < x + hx and x - hx < hi_x and lo_y < y + hy and y - hy < hi_y:
                        base_z = max(base_z, top)
                z = base_z + GAP_M + 0.5 * size[2]
                placed.append((x - hx, x + hx, y - hy, y + hy, z + 0.5 * size[2]))
                volume = size[0] * size[1] * size[2]
                objects.append({
                    "id": f"box{len(objects):05d}",
                    "shape": {"type": "box", "size": size},
                    "position": [x, y, z],
                    "orientation_wxyz": [math.cos(yaw / 2), 0, 0, math.sin(yaw / 2)],
                    "mass": min(2.0, max(0.03, 500 * volume)),
                    "friction": 0.6,
                })
    side_m = sides[0] * PITCH_M + 1.0
    table = {"id": "table", "shape": {"type": "box", "size": [side_m, side_m, 0.1]},
             "position": [0, 0, -0.05], "orientation_wxyz": [1, 0, 0, 0], "static": True}
    scene = {"format": "supportbench.scene", "version": 1, "name": f"box-{'pyramid' if regular else 'heap'}-{n}-{seed}",
             "gravity": [0, 0, -9.81], "objects": [table] + objects}
    with open(path, "w") as f:
        json.dump(scene, f, indent=2, sort_keys=True)
        f.write("\n")


if __name__ == "__main__":
    main()
