"""Shared fixtures: paths into the repository's bundled data (never ../shared/data)."""
from pathlib import Path

import pytest

import mapf

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture
def root():
    """The repository's root directory."""
    return ROOT


@pytest.fixture
def empty8():
    """A function making the first n agents of the bundled empty-8-8 scenario."""
    def make(agents):
        return mapf.load_grid_problem(ROOT / "data/maps/empty-8-8.map",
                                      ROOT / "data/scen/empty-8-8-random-1.scen", agents=agents)
    return make
