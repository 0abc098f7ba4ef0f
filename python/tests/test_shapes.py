"""Large agents with shapes: CCBS plans the exact shapes, the validator checks them."""
import pytest

import mapf


def test_boxes_solved_by_ccbs_and_validated(empty8):
    problem = empty8(3)
    for agent in problem.agents:
        agent.shape = "box:0.6x0.6"
    assert problem.agents[0].shape == "box:0.6x0.6"
    assert problem.agents[0].radius == pytest.approx((0.3 ** 2 * 2) ** 0.5)
    result = mapf.solve(problem, "ccbs", 20)
    assert result.solved, result.message
    report = mapf.validate(problem, result.plan)
    assert report.valid, report.errors
    assert report.collisions == []

    # Every agent standing on the first agent's source for the whole plan collides.
    start = problem.agents[0].start
    stacked = mapf.Plan.from_paths([[(0, start)]] * problem.num_agents)
    report = mapf.validate(problem, stacked)
    assert not report.valid
    assert report.collisions
    assert all(c.kind == "vertex-vertex" for c in report.collisions)
    assert {tuple(c.agents) for c in report.collisions} >= {(0, 1)}


def test_shape_and_radius_replace_each_other():
    agent = mapf.Agent(0, 1, shape="disc:0.25")
    assert agent.radius == 0.25 and agent.is_large
    agent.radius = 0.1
    assert agent.shape is None and agent.radius == 0.1
    agent.shape = None
    assert agent.radius == 0 and not agent.is_large
    assert agent == mapf.Agent(0, 1)


def test_an_instance_with_shapes(root):
    # Two boxes head-on along one edge: their exact shapes meet from t = 1.5 to 2.5.
    problem = mapf.read_instance(root / "tests/data/shapes/boxes2d.json")
    assert [a.shape for a in problem.agents][:2] == ["box:1x1", "box:1x0.5"]
    plan = mapf.read_plan(root / "tests/data/shapes/boxes2d_plan.json", problem)
    report = mapf.validate(problem, plan)
    assert not report.valid
    assert [(c.kind, c.agents, c.t) for c in report.collisions] == [("edge-edge", [0, 1], (1.5, 2.5))]
    # As discs of radius 0.25 they meet later and part sooner.
    for agent in problem.agents:
        agent.radius = 0.25
    report = mapf.validate(problem, plan)
    assert [(c.t_enter, c.t_exit) for c in report.collisions] == [(1.75, 2.25)]
