#!/usr/bin/env python3
"""Writes a warehouse scene for fleet benchmarks: the bundled data/scenes/warehouse.yaml's
parts (shelf rows 7 x 0.8 with aisles 1.2 wide, a pillar, a pallet at an angle, a triangular
ramp) on a larger floor, 26 x 17, two blocks of eight shelf rows with cross aisles, and N
agents (default 100) that alternate between discs of radius 0.25 and boxes 0.4 x 0.3 (the
bundled scene's two robots), speed 1. Starts and goals are distinct points along the middle of
the aisles and in the cross aisles, at least 0.7 apart (so no two agents overlap at their
starts or at their goals) and 0.1 clear of the obstacles, drawn with a seeded random
generator: the same N and SEED give the same file.

Usage: bench/warehouse-fleet.py [N [SEED]] > scene.yaml
"""
import random
import sys

WIDTH, HEIGHT = 26.0, 17.0
SHELF_ROWS = [1.2 + 2.0 * r for r in range(8)]  # shelf centres; aisles 1.2 wide between
SHELF_BLOCKS = [6.5, 19.5]  # x centres of the two blocks of 7-long shelves
SPACING = 0.7


def obstacles():
    rows = [f"  - {{type: box, center: [{x}, {y:.1f}], size: [7, 0.8]}}"
            for x in SHELF_BLOCKS for y in SHELF_ROWS]
    rows += [
        "  - {type: circle, center: [13, 8.2], radius: 0.35}",
        "  - {type: box, center: [24.8, 16.2], size: [0.8, 0.5], yaw: 0.5}",
        "  - {type: polygon, points: [[0.0, 0.0], [1.2, 0.0], [0.0, 1.0]]}",
    ]
    return rows


def free(x, y):
    """A lattice point whose agent (bounding radius 0.25) clears every obstacle by 0.1."""
    clear = 0.35
    if not (clear <= x <= WIDTH - clear and clear <= y <= HEIGHT - clear):
        return False
    for cx in SHELF_BLOCKS:
        for cy in SHELF_ROWS:
            if abs(x - cx) < 3.5 + clear and abs(y - cy) < 0.4 + clear:
                return False
    if (x - 13) ** 2 + (y - 8.2) ** 2 < (0.35 + clear) ** 2:
        return False
    if x > 24.8 - 0.5 - clear and y > 16.2 - 0.5 - clear:  # the pallet, with its yaw
        return False
    if x / 1.2 + y / 1.0 < 1 + clear * 1.6:  # the ramp
        return False
    return True


def lattice():
    """Points along the middle of every aisle, then a square lattice over the cross aisles."""
    aisles = [0.4] + [y + 1.0 for y in SHELF_ROWS[:-1]] + [16.3]
    for y in aisles:
        for i in range(int((WIDTH - 1) / SPACING) + 1):
            yield (round(0.5 + i * SPACING, 2), y)
    for i in range(int((WIDTH - 1) / SPACING) + 1):
        for j in range(int((HEIGHT - 1) / SPACING) + 1):
            yield (round(0.5 + i * SPACING, 2), round(0.5 + j * SPACING, 2))


def main():
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 100
    seed = int(sys.argv[2]) if len(sys.argv) > 2 else 1
    points = []
    for p in lattice():
        if free(*p) and all((p[0] - q[0]) ** 2 + (p[1] - q[1]) ** 2 >= SPACING ** 2 - 1e-9 for q in points):
            points.append(p)
    if 2 * n > len(points):
        sys.exit(f"bench/warehouse-fleet.py: at most {len(points) // 2} agents")
    rng = random.Random(seed)
    chosen = rng.sample(points, 2 * n)
    starts, goals = chosen[:n], chosen[n:]
    print(f"# bench/warehouse-fleet.py {n} {seed}: the bundled warehouse's parts on a 26 x 17 floor,")
    print(f"# {n} agents, discs of radius 0.25 and boxes 0.4 x 0.3 in turn.")
    print("dimension: 2")
    print(f"bounds: [[0, {WIDTH:g}], [0, {HEIGHT:g}]]")
    print("obstacles:")
    print("\n".join(obstacles()))
    print("agents:")
    for a, (s, g) in enumerate(zip(starts, goals)):
        shape = "{type: disc, radius: 0.25}" if a % 2 == 0 else "{type: box, size: [0.4, 0.3]}"
        print(f"  - {{start: [{s[0]}, {s[1]}], goal: [{g[0]}, {g[1]}], shape: {shape}, speed: 1.0}}")


if __name__ == "__main__":
    main()
