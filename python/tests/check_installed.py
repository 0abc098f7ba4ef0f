"""Run by ctest (python.installed) with PYTHONPATH = the installed package's directory only:
the package imports from the install prefix, solves and validates a bundled instance.
Usage: check_installed.py PREFIX DATA_DIR"""
import sys
from pathlib import Path

prefix, data = Path(sys.argv[1]).resolve(), Path(sys.argv[2])

import mapf  # noqa: E402

assert Path(mapf.__file__).resolve().is_relative_to(prefix), mapf.__file__
problem = mapf.load_grid_problem(data / "maps/empty-8-8.map", data / "scen/empty-8-8-random-1.scen", agents=6)
result = mapf.solve(problem, solver="cbsh", time_limit=30)
assert result.solved, result.message
report = mapf.validate(problem, result.plan)
assert report.valid and report.soc == result.soc, report.errors
print(f"mapf {mapf.__version__} from {Path(mapf.__file__).parent}: soc {result.soc}, valid")
