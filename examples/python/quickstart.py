"""mapf from Python: solve a MovingAI grid problem, check the plan, and solve a problem
made from a numpy array. Run from anywhere: python3 examples/python/quickstart.py"""
from pathlib import Path

import numpy as np

import mapf

data = Path(__file__).resolve().parents[2] / "data"

# Ten agents of a bundled MovingAI scenario, solved optimally by CBSH.
problem = mapf.load_grid_problem(data / "maps/empty-8-8.map",
                                 data / "scen/empty-8-8-random-1.scen", agents=10)
result = mapf.solve(problem, solver="cbsh", time_limit=10)
print(result.status, "soc", result.soc, "makespan", result.makespan)

# The independent validator agrees, and the plan can be written as JSON.
report = mapf.validate(problem, result.plan)
print("valid:", report.valid, "soc", report.soc)

# A 3x4 grid with a wall (True = blocked, indexed [y, x]); two agents swap ends.
blocked = np.zeros((3, 4), dtype=bool)
blocked[1, 1:3] = True
swap = mapf.Problem.from_grid(blocked, starts=[(0, 0), (3, 2)], goals=[(3, 2), (0, 0)])
swap.rules.objective = "makespan"
result = mapf.solve(swap, solver="cbs", time_limit=10, params={"conflict_avoidance": True})
for agent, waypoints in enumerate(result.plan.positions(swap)):
    cells = [(int(x), int(y)) for _, x, y in waypoints]
    print("agent", agent, "cells", cells)
print("makespan", result.makespan, "valid:", mapf.validate(swap, result.plan).valid)
