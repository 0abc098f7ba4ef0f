"""Limits: the memory limit of mapf.solve and its status "out_of_memory"."""
import pytest

import mapf


def test_memory_limit_stops_joint_astar_with_out_of_memory(empty8):
    problem = empty8(8)
    problem.rules.objective = "fuel"  # millions of joint states
    result = mapf.solve(problem, "joint-astar", time_limit=60, memory_limit_mb=64)
    assert result.status == "out_of_memory", result.message
    assert not result.solved and result.plan is None
    assert "memory limit of 64 MB" in result.message
    assert result.to_dict()["status"] == "out_of_memory"


def test_a_generous_memory_limit_changes_nothing(empty8):
    result = mapf.solve(empty8(4), "cbs", time_limit=30, memory_limit_mb=100000)
    assert result.solved, result.message


@pytest.mark.parametrize("bad", [0, -1.5])
def test_memory_limit_must_be_positive(empty8, bad):
    with pytest.raises(ValueError, match="memory_limit_mb"):
        mapf.solve(empty8(2), "cbs", memory_limit_mb=bad)
