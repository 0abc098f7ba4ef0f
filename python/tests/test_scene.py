"""Scenes: an OMPL roadmap, the scene's problem on it, CCBS, the obstacle check."""
from pathlib import Path

import pytest

import mapf


@pytest.fixture
def corridors(root):
    return mapf.read_scene(root / "data/scenes/crossing_corridors.yaml")


def test_build_solve_and_validate_in_the_scene(corridors, tmp_path):
    assert corridors.dimension == 2 and corridors.num_agents == 4
    assert corridors.bounds == [(0, 10), (0, 10)]
    assert [o.type for o in corridors.obstacles] == ["box"] * 4
    roadmap = mapf.build_roadmap(corridors, planner="prm", vertices=150, seed=3)
    assert roadmap.unreachable == []
    assert roadmap.radius == pytest.approx(0.3)
    assert roadmap.graph.num_vertices >= roadmap.planner_vertices
    problem = mapf.scene_problem(corridors, roadmap)
    assert problem.num_agents == 4 and problem.agents[0].radius == pytest.approx(0.3)
    assert problem.agents[0].start == roadmap.starts[0]
    result = mapf.solve(problem, "ccbs", 30)
    assert result.solved, result.message
    report = mapf.validate_in_scene(corridors, problem, result.plan)
    assert report.valid, report.errors

    # The same roadmap from its GraphML file gives the same problem.
    graphml = tmp_path / "roadmap.graphml"
    roadmap.write_graphml(graphml)
    again = mapf.scene_problem(corridors, graphml, agents=2)
    assert again.num_agents == 2 and again.map_name == "roadmap.graphml"
    assert [a.start for a in again.agents] == [a.start for a in problem.agents[:2]]


def test_equal_seeds_give_equal_roadmaps(corridors):
    a = mapf.build_roadmap(corridors, vertices=80, seed=5)
    b = mapf.build_roadmap(corridors, vertices=80, seed=5)
    assert (a.graph.positions == b.graph.positions).all()
    assert (a.graph.edges == b.graph.edges).all()


def test_a_plan_through_an_obstacle_is_reported(corridors, tmp_path):
    roadmap = mapf.build_roadmap(corridors, vertices=150, seed=3)
    problem = mapf.scene_problem(corridors, roadmap)
    result = mapf.solve(problem, "ccbs", 30)
    assert result.solved
    # The same agents in a scene with a pillar in the crossing, which leaves gaps of 0.3 for
    # agents of radius 0.3: every path through the crossing touches it.
    blocked = tmp_path / "blocked.yaml"
    text = Path(corridors.file).read_text()
    blocked.write_text(text.replace("obstacles:\n",
                                    "obstacles:\n  - {type: circle, center: [5, 5], radius: 0.9}\n"))
    scene = mapf.read_scene(blocked)
    report = mapf.validate_in_scene(scene, problem, result.plan)
    assert not report.valid
    assert any("touches obstacle 0 (circle)" in e for e in report.errors)


def test_bad_options_and_scenes(corridors, root, tmp_path):
    with pytest.raises(ValueError, match="planner"):
        mapf.build_roadmap(corridors, planner="rrt")
    with pytest.raises(ValueError):
        mapf.build_roadmap(corridors, seed=0)
    bad = tmp_path / "bad.yaml"
    bad.write_text("dimension: 2\nbounds: [[0, 10], [0, 10]]\nagents:\n  - {start: [1, 1], goal: [2], radius: 0.3}\n")
    with pytest.raises(mapf.InputError) as caught:
        mapf.read_scene(bad)
    assert caught.value.file == str(bad) and caught.value.line == 4


def test_the_obstacle_check_uses_the_problems_own_shapes(root):
    # The plan of the warehouse scene's 0.25 discs is clear; as discs of radius 0.6 it is not.
    scene = mapf.read_scene(root / "data/scenes/warehouse.yaml")
    roadmap = mapf.build_roadmap(scene, planner="prm", vertices=200, seed=1)
    problem = mapf.scene_problem(scene, roadmap)
    result = mapf.solve(problem, "ccbs", 30)
    assert result.solved, result.message
    assert mapf.validate_in_scene(scene, problem, result.plan).valid
    for agent in problem.agents:
        agent.shape = "disc:0.6"
    report = mapf.validate_in_scene(scene, problem, result.plan)
    assert not report.valid
    assert any("touches obstacle" in e for e in report.errors), report.errors
