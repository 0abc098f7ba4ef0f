"""The examples under examples/python run and print what docs/python.md shows."""
import subprocess
import sys


def test_quickstart(root):
    out = subprocess.run([sys.executable, str(root / "examples/python/quickstart.py")],
                         capture_output=True, text=True, check=True).stdout
    lines = out.splitlines()
    assert lines[0].startswith("solved soc ")
    soc = lines[0].split()[2]
    assert lines[1] == f"valid: True soc {soc}"
    assert lines[-1] == "makespan 5.0 valid: True"
