"""Grid problems: loading, solving, validating, the plan's views and files."""
import json

import numpy as np
import pytest

import mapf


def test_cbs_and_cbsh_agree_and_the_validator_confirms(empty8):
    problem = empty8(8)
    cbs = mapf.solve(problem, solver="cbs", time_limit=30)
    assert cbs.solved, cbs.message
    assert cbs.status == "solved"
    cbsh = mapf.solve(problem, solver="cbsh", time_limit=30, params={"rectangle": False})
    assert cbsh.solved, cbsh.message
    assert cbsh.soc == cbs.soc
    for result in (cbs, cbsh):
        report = mapf.validate(problem, result.plan)
        assert report.valid, report.errors
        assert report.conflicts == [] and report.errors == []
        assert report.soc == result.soc
        assert report.makespan == result.makespan
        assert report.fuel == result.fuel


def test_result_has_the_fields_of_stats_json(empty8):
    problem = empty8(4)
    result = mapf.solve(problem, "pp", 10)
    stats = result.to_dict()
    assert list(stats) == ["solved", "status", "solver", "map", "scen", "agents", "soc", "makespan",
                           "fuel", "runtime_s", "expanded", "generated", "low_level_expanded",
                           "low_level_searches", "lower_bound", "validated"]
    for key, value in stats.items():
        assert getattr(result, key) == value, key
    assert stats["map"] == "empty-8-8.map" and stats["agents"] == 4
    assert result.message == ""
    assert result.runtime_s >= 0
    assert result.validated is True


def test_problem_views(empty8):
    problem = empty8(3)
    assert problem.num_agents == 3 and problem.on_grid and problem.dimension == 2
    grid = problem.grid
    assert (grid.width, grid.height, grid.neighborhood) == (8, 8, 4)
    assert grid.blocked.shape == (8, 8) and not grid.blocked.any()
    assert problem.vertices.shape == (64, 2)
    agent = problem.agents[0]
    x, y = grid.cell(agent.start)
    assert grid.vertex_at(x, y) == agent.start
    assert tuple(problem.vertices[agent.start]) == (x, y)
    assert problem.graph.num_vertices == 64
    assert problem.graph.edges.shape == (problem.graph.num_edges, 2)


def test_rules_and_agents_change_the_problem(empty8):
    problem = empty8(3)
    problem.rules.objective = "makespan"
    problem.rules.forbid = "vertex,following"
    assert problem.rules.objective == "makespan"
    # Closed under dominance: following forbids cycle and swapping, vertex forbids edge.
    assert problem.rules.forbid == ["vertex", "edge", "following", "cycle", "swapping"]
    problem.rules = mapf.Rules(forbid=["vertex"], at_target="disappear")
    assert problem.rules.forbid == ["vertex", "edge"] and problem.rules.at_target == "disappear"
    with pytest.raises(ValueError):
        problem.rules.objective = "time"
    with pytest.raises(ValueError):
        problem.rules.forbid = ["vertex", "diagonal"]

    problem.agents[1].speed = 2
    assert problem.agents[1].speed == 2
    copy = problem.copy()
    copy.agents[1].speed = 3
    assert problem.agents[1].speed == 2
    problem.agents = problem.agents[:2]
    assert problem.num_agents == 2
    with pytest.raises(ValueError):
        problem.agents[0].goal = 64  # not a vertex of the 8x8 grid


def test_from_grid_with_numpy_and_rows():
    blocked = np.zeros((3, 5), dtype=bool)
    blocked[1, 1:4] = True  # a wall in the middle row: x = 1..3, y = 1
    starts = np.array([[0, 0], [4, 2]])
    goals = np.array([[4, 2], [0, 0]])
    problem = mapf.Problem.from_grid(blocked, starts, goals)
    assert problem.grid.blocked.tolist() == blocked.tolist()
    assert problem.grid.vertex_at(2, 1) is None
    result = mapf.solve(problem, "cbs", 10)
    assert result.solved
    assert mapf.validate(problem, result.plan).valid
    # Each agent walks around the wall: 6 moves either way.
    assert result.soc == 12
    for waypoints, start, goal in zip(result.plan.positions(problem), starts, goals):
        assert waypoints.shape[1] == 3
        assert tuple(waypoints[0, 1:]) == tuple(start) and tuple(waypoints[-1, 1:]) == tuple(goal)
        assert not any(blocked[int(y), int(x)] for _, x, y in waypoints)

    rows = [".....", ".@@@.", "....."]
    same = mapf.Problem.from_grid(rows, starts.tolist(), goals.tolist(), neighborhood=8)
    assert same.grid.blocked.tolist() == blocked.tolist() and same.grid.neighborhood == 8
    assert mapf.solve(same, "cbs", 10).soc <= result.soc


def test_from_grid_refuses_blocked_and_outside_cells():
    with pytest.raises(ValueError, match=r"agent 1: start \(1, 1\) is a blocked cell"):
        mapf.Problem.from_grid(["...", ".@.", "..."], [(0, 0), (1, 1)], [(2, 2), (0, 2)])
    with pytest.raises(ValueError, match="outside"):
        mapf.Problem.from_grid(["..."], [(0, 0)], [(3, 0)])
    with pytest.raises(ValueError, match="integers"):
        mapf.Problem.from_grid(["..."], [(0.5, 0)], [(2, 0)])
    with pytest.raises(ValueError, match="same length"):
        mapf.Problem.from_grid(["..."], [(0, 0), (1, 0)], [(2, 0)])


def test_a_corrupted_plan_is_invalid_and_names_the_conflict(empty8):
    problem = empty8(2)
    result = mapf.solve(problem, "cbs", 10)
    paths = result.plan.paths
    # Agent 1 stays at agent 0's source until agent 0 leaves it: a vertex conflict at t = 0.
    first = paths[0][0][1]
    broken = mapf.Plan.from_paths([paths[0], [(0, first)] + [(t + 1, v) for t, v in paths[1]]])
    report = mapf.validate(problem, broken)
    assert not report.valid
    assert any(c.kind == "vertex" and c.agents == [0, 1] and c.t == 0 for c in report.conflicts)
    assert any("source" in e for e in report.errors)  # agent 1 no longer starts at its source


def test_a_swap_in_a_corridor_is_a_swapping_conflict():
    problem = mapf.Problem.from_grid([".."], [(0, 0), (1, 0)], [(1, 0), (0, 0)])
    a, b = problem.agents[0].start, problem.agents[1].start
    swap = mapf.Plan.from_paths([[a, b], [b, a]])
    assert swap.is_discrete
    report = mapf.validate(problem, swap)
    assert [c.kind for c in report.conflicts] == ["swapping"]
    problem.rules.forbid = ["vertex"]
    assert mapf.validate(problem, swap).valid


def test_plan_files_round_trip(empty8, tmp_path):
    problem = empty8(4)
    result = mapf.solve(problem, "cbs", 10)
    path = tmp_path / "plan.json"
    mapf.write_plan(path, problem, result.plan)
    assert mapf.read_plan(path, problem) == result.plan
    text = mapf.plan_json(problem, result.plan)
    assert json.loads(text) == json.loads(path.read_text())
    lacam = tmp_path / "plan.txt"
    mapf.write_plan(lacam, problem, result.plan, solver="cbs", runtime_s=result.runtime_s)
    assert "solution=" in lacam.read_text()
    again = mapf.read_plan(lacam, problem)
    assert mapf.validate(problem, again).soc == result.soc


def test_plans_from_lists():
    plan = mapf.Plan.from_paths([[3, 4, 5], [(0, 7), (1.5, 8)]])
    assert plan.paths == [[(0.0, 3), (1.0, 4), (2.0, 5)], [(0.0, 7), (1.5, 8)]]
    assert not plan.is_discrete and len(plan) == 2
    assert mapf.Plan([[1, 2]]).is_discrete
    with pytest.raises(ValueError, match="mixes"):
        mapf.Plan.from_paths([[1, (1, 2)]])
    with pytest.raises(TypeError):
        mapf.Plan.from_paths([[1.5]])


def test_instances(root):
    problem = mapf.read_instance(root / "data/example.json", agents=5)
    assert problem.num_agents == 5 and problem.map_name == "random-32-32-10.map"
    result = mapf.solve(problem, "cbsh", 30)
    assert result.solved and mapf.validate(problem, result.plan).valid
