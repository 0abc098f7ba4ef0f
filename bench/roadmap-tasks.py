#!/usr/bin/env python3
"""Writes Continuous-CBS task files with more agents than the published ones: N agents on a
GraphML roadmap (Continuous-CBS's or one of `mapf roadmap build`), each with a start and a goal
vertex drawn at random (seeded) from the roadmap's largest connected part, the starts at least
2R apart from each other and so the goals (R = sqrt(2)/4, so no two discs overlap at their
starts or at their goals), no start equal to its own goal.

Usage: bench/roadmap-tasks.py MAP.xml N OUTDIR SEED...
Writes OUTDIR/map.xml (a copy of MAP.xml) and OUTDIR/SEED_task.xml for each SEED, the layout
bench/fleet.sh --ccbs-instance OUTDIR reads.
"""
import math
import os
import random
import re
import shutil
import sys

RADIUS = math.sqrt(2) / 4


def read_roadmap(path):
    with open(path) as f:
        text = f.read()
    nodes = {}
    for m in re.finditer(r'<node id="n?(\d+)"\s*>\s*<data key="[^"]*">([^<]*)</data>', text):
        nodes[int(m.group(1))] = tuple(float(v) for v in m.group(2).split(","))
    edges = [(int(a), int(b)) for a, b in
             re.findall(r'<edge\b[^>]*source="n?(\d+)"[^>]*target="n?(\d+)"', text)]
    if not nodes:
        sys.exit(f"bench/roadmap-tasks.py: {path}: no nodes with coordinates")
    return nodes, edges


def largest_part(nodes, edges):
    parent = {v: v for v in nodes}

    def find(v):
        while parent[v] != v:
            parent[v] = parent[parent[v]]
            v = parent[v]
        return v

    for a, b in edges:
        parent[find(a)] = find(b)
    parts = {}
    for v in nodes:
        parts.setdefault(find(v), []).append(v)
    return sorted(max(parts.values(), key=len))


def spread(candidates, nodes, n, rng):
    """n vertices in random order, each at least 2R from the ones taken before."""
    order = candidates[:]
    rng.shuffle(order)
    taken = []
    for v in order:
        if all(math.dist(nodes[v], nodes[u]) >= 2 * RADIUS for u in taken):
            taken.append(v)
            if len(taken) == n:
                return taken
    sys.exit(f"bench/roadmap-tasks.py: only {len(taken)} vertices 2R apart")


def main():
    if len(sys.argv) < 5:
        sys.exit(__doc__.strip())
    path, n, outdir, seeds = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4:]
    nodes, edges = read_roadmap(path)
    part = largest_part(nodes, edges)
    os.makedirs(outdir, exist_ok=True)
    shutil.copyfile(path, os.path.join(outdir, "map.xml"))
    for seed in seeds:
        rng = random.Random(int(seed))
        starts = spread(part, nodes, n, rng)
        goals = spread(part, nodes, n, rng)
        # A start equal to its own goal: swap goals with a neighbour in the list.
        for i in range(n):
            if starts[i] == goals[i]:
                j = (i + 1) % n
                goals[i], goals[j] = goals[j], goals[i]
        rows = "\n".join(f'   <agent start_id="{s}" goal_id="{g}"/>' for s, g in zip(starts, goals))
        with open(os.path.join(outdir, f"{seed}_task.xml"), "w") as f:
            f.write(f'<?xml version="1.0" ?>\n<root>\n{rows}\n</root>\n')


if __name__ == "__main__":
    main()
