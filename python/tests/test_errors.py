"""Errors: bad files raise mapf.InputError with file and line; bad names and values ValueError."""
import pytest

import mapf


def test_a_bad_map_names_its_file_and_line(tmp_path):
    bad = tmp_path / "bad.map"
    bad.write_text("type octile\nheight 2\nwidth 3\nmap\n...\n..\n")
    with pytest.raises(mapf.InputError) as caught:
        mapf.load_grid(bad)
    error = caught.value
    assert isinstance(error, ValueError)
    assert error.file == str(bad)
    assert error.line == 6
    assert str(error).startswith(f"{bad}:6: ")


def test_a_bad_scenario_row_names_its_line(root, tmp_path):
    scen = tmp_path / "blocked.scen"
    scen.write_text("version 1\n0\tsmall.map\t5\t4\t0\t0\t4\t0\t4\n0\tsmall.map\t5\t4\t2\t0\t0\t0\t2\n")
    with pytest.raises(mapf.InputError) as caught:
        mapf.load_grid_problem(root / "tests/data/io/small.map", scen)
    assert caught.value.file == str(scen) and caught.value.line == 3  # (2, 0) is '@'


def test_a_missing_file():
    with pytest.raises(mapf.InputError) as caught:
        mapf.read_instance("no/such/instance.json")
    assert caught.value.file == "no/such/instance.json" and caught.value.line == 0


def test_unknown_solver_parameter_and_value(empty8):
    problem = empty8(2)
    with pytest.raises(ValueError, match="unknown solver 'no-such-solver'"):
        mapf.solve(problem, solver="no-such-solver")
    with pytest.raises(ValueError):
        mapf.solve(problem, "cbs", 5, params={"no_such_param": 1})
    with pytest.raises(ValueError):
        mapf.solve(problem, "cbsh", 5, params={"triples": "maybe"})
    # Values are checked before solving; the message names the parameter, value and domain.
    with pytest.raises(ValueError, match="parameter seed of solver pp must be an integer"):
        mapf.solve(problem, "pp", 5, params={"seed": -1})
    with pytest.raises(ValueError, match="parameter wdg_budget .* not '2.5'"):
        mapf.solve(problem, "cbsh", 5, params={"wdg_budget": 2.5})
    with pytest.raises(ValueError):
        mapf.solve(problem, "cbs", time_limit=0)
    with pytest.raises(TypeError):
        mapf.solve(problem, "cbs", 5, params={"conflict_avoidance": [1]})


def test_solvers_are_listed_with_parameters():
    solvers = {s.name: s for s in mapf.solvers()}
    assert {"cbs", "cbsh", "ccbs", "icbs", "pp"} <= set(solvers)
    assert solvers["cbsh"].optimal and not solvers["pp"].optimal
    assert all(s.description for s in solvers.values())
    params = {p.name: p for p in solvers["cbsh"].params}
    assert params["heuristic"].default == "wdg" and params["heuristic"].description
    assert params["heuristic"].accepts == "cg, dg or wdg"


def test_parameters_from_python_values(empty8):
    problem = empty8(5)
    base = mapf.solve(problem, "cbsh", 10)
    for params in ({"heuristic": "cg", "triples": False}, {"wdg_budget": 4}, {"triples": "off"}):
        result = mapf.solve(problem, "cbsh", 10, params=params)
        assert result.solved and result.soc == base.soc, params


def test_a_refused_rule_is_a_status_not_an_exception(empty8):
    problem = empty8(2)
    problem.rules.objective = "fuel"  # cbs refuses the fuel objective
    result = mapf.solve(problem, "cbs", 5)
    assert result.status == "error" and not result.solved
    assert result.message and result.plan is None and result.soc is None


def test_agents_must_fit_the_graph(empty8):
    problem = empty8(2)
    with pytest.raises(ValueError, match="does not fit"):
        problem.agents[0].shape = "sphere:0.3"
    with pytest.raises(ValueError):
        problem.agents[0].shape = "box:0x1"
    with pytest.raises(ValueError):
        mapf.Agent(0, 1, radius=0.3, shape="disc:0.3")
    with pytest.raises(ValueError, match="not a vertex"):
        problem.agents = [mapf.Agent(0, 100)]
    with pytest.raises(ValueError):
        mapf.load_grid_problem("x.map", "x.scen", agents=0)
