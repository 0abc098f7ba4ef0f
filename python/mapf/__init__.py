"""mapf: multi-agent path finding in the terms of Stern et al. (SoCS 2019).

A Problem is a graph (a Grid or a roadmap Graph), agents each with a source and a target,
and the Rules (forbidden conflicts, behaviour at the target, objective). A solver, picked
by name, returns a Result with a Plan; mapf.validate checks any plan with code that shares
nothing with the solvers.

    import mapf
    problem = mapf.load_grid_problem("empty-8-8.map", "empty-8-8-random-1.scen", agents=6)
    result = mapf.solve(problem, solver="cbsh", time_limit=10)
    if result.solved and mapf.validate(problem, result.plan).valid:
        mapf.write_plan("plan.json", problem, result.plan)

Problems also come from numpy arrays (Problem.from_grid, Problem.from_roadmap), instance
files (read_instance), Continuous-CBS files (load_roadmap_problem, load_ccbs_problem) and
geometric scenes (read_scene, build_roadmap, scene_problem). docs/python.md has the whole
API; help(mapf.solve) and the others have the details.

Bad input raises mapf.InputError (a ValueError with `file` and `line`); an unknown solver,
parameter or value raises ValueError.
"""

from ._mapf import (
    Agent,
    Collision,
    Conflict,
    Graph,
    Grid,
    InputError,
    Plan,
    Problem,
    Report,
    Result,
    Roadmap,
    Rules,
    Scene,
    SceneAgent,
    SceneObstacle,
    SolverInfo,
    SolverParam,
    __version__,
    build_roadmap,
    load_ccbs_problem,
    load_grid,
    load_grid_problem,
    load_roadmap_problem,
    plan_json,
    read_graphml,
    read_instance,
    read_plan,
    read_scene,
    scene_problem,
    solve,
    solvers,
    validate,
    validate_in_scene,
    write_graphml,
    write_plan,
)

__all__ = [
    "Agent",
    "Collision",
    "Conflict",
    "Graph",
    "Grid",
    "InputError",
    "Plan",
    "Problem",
    "Report",
    "Result",
    "Roadmap",
    "Rules",
    "Scene",
    "SceneAgent",
    "SceneObstacle",
    "SolverInfo",
    "SolverParam",
    "build_roadmap",
    "load_ccbs_problem",
    "load_grid",
    "load_grid_problem",
    "load_roadmap_problem",
    "plan_json",
    "read_graphml",
    "read_instance",
    "read_plan",
    "read_scene",
    "scene_problem",
    "solve",
    "solvers",
    "validate",
    "validate_in_scene",
    "write_graphml",
    "write_plan",
]
