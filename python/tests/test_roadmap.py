"""Roadmap problems: from arrays, from GraphML and Continuous-CBS files."""
import numpy as np
import pytest

import mapf


def square_with_diagonal():
    # 0 --- 1
    # |   / |
    # 3 --- 2
    points = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    edges = np.array([[0, 1], [1, 2], [2, 3], [3, 0], [1, 3]])
    return points, edges


def test_from_roadmap_solves_and_validates():
    points, edges = square_with_diagonal()
    problem = mapf.Problem.from_roadmap(points, edges, starts=[0, 2], goals=[2, 0])
    assert not problem.on_grid and problem.grid is None
    assert problem.graph.num_vertices == 4 and problem.graph.num_edges == 10  # both ways
    assert problem.graph.edge_weight(1, 3) == pytest.approx(2 ** 0.5)
    assert problem.graph.edge_weight(0, 2) is None
    np.testing.assert_array_equal(problem.vertices, points)
    result = mapf.solve(problem, "cbs", 10)
    assert result.solved
    report = mapf.validate(problem, result.plan)
    assert report.valid and report.soc == result.soc == 4  # two moves each, no swap
    positions = result.plan.positions(problem)
    assert [tuple(p[0, 1:]) for p in positions] == [(0.0, 0.0), (1.0, 1.0)]


def test_weights_and_directed_edges():
    points, edges = square_with_diagonal()
    graph = mapf.Graph(points, edges, weights=[1, 1, 1, 1, 5], directed=True)
    assert graph.num_edges == 5 and graph.has_edge(1, 3) and not graph.has_edge(3, 1)
    assert graph.edge_weight(1, 3) == 5
    np.testing.assert_array_equal(graph.edges, [[0, 1], [1, 2], [1, 3], [2, 3], [3, 0]])
    np.testing.assert_array_equal(graph.weights, [1, 1, 5, 1, 1])  # in the order of edges
    problem = mapf.Problem(graph, [mapf.Agent(0, 3)])
    result = mapf.solve(problem, "ccbs", 10)
    assert result.solved and result.soc == pytest.approx(3)  # 0 -> 1 -> 2 -> 3
    with pytest.raises(ValueError, match="self-loop"):
        mapf.Graph(points, [[1, 1]])
    with pytest.raises(ValueError, match="vertex ids"):
        mapf.Graph(points, [[0, 4]])
    with pytest.raises(ValueError, match="one number per edge"):
        mapf.Graph(points, edges, weights=[1, 2])
    # A weight is the edge's length: no free moves, none shorter than the straight line.
    with pytest.raises(ValueError, match="free"):
        mapf.Graph(points, edges, weights=[0, 1, 1, 1, 5])
    with pytest.raises(ValueError, match="below the distance"):
        mapf.Graph(points, edges, weights=[1, 1, 1, 1, 1])


def test_a_3d_roadmap():
    points = [[0, 0, 0], [0, 0, 1], [0, 0, 2]]
    problem = mapf.Problem.from_roadmap(points, [[0, 1], [1, 2]], [0], [2], radius=0.2)
    assert problem.dimension == 3 and problem.agents[0].radius == 0.2
    result = mapf.solve(problem, "ccbs", 10)
    assert result.solved
    assert result.plan.positions(problem)[0].shape[1] == 4
    assert mapf.validate(problem, result.plan).valid


def test_graphml_with_continuous_cbs_tasks(root, tmp_path):
    tasks = tmp_path / "tasks.xml"
    tasks.write_text('<?xml version="1.0" ?>\n<root>\n  <agent start_id="3" goal_id="2"/>\n'
                     '  <agent start_id="2" goal_id="1"/>\n</root>\n')
    graphml = root / "tests/data/io/ompl_roadmap.graphml"
    problem = mapf.load_roadmap_problem(graphml, tasks)
    assert problem.num_agents == 2 and problem.map_name == "ompl_roadmap.graphml"
    result = mapf.solve(problem, "ccbs", 10)
    assert result.solved and mapf.validate(problem, result.plan).valid
    assert mapf.load_roadmap_problem(graphml, tasks, agents=1).num_agents == 1
    graph = mapf.read_graphml(graphml, weights="length")
    copy = tmp_path / "copy.graphml"
    mapf.write_graphml(copy, graph)
    again = mapf.read_graphml(copy)
    np.testing.assert_array_equal(again.positions, graph.positions)
    np.testing.assert_array_equal(again.edges, graph.edges)


def test_continuous_cbs_grid_files(root):
    problem = mapf.load_ccbs_problem(root / "tests/data/ccbs/small_map.xml",
                                     root / "tests/data/ccbs/task_small.xml")
    assert problem.on_grid and problem.num_agents == 3
    assert problem.agents[0].radius == pytest.approx(2 ** 0.5 / 4)
    result = mapf.solve(problem, "ccbs", 10)
    assert result.solved and mapf.validate(problem, result.plan).valid
