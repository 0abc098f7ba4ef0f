"""The examples under examples/python run, and docs/python.md shows them and their output
as they are."""
import subprocess
import sys


def test_quickstart_runs_as_the_docs_show(root):
    example = root / "examples/python/quickstart.py"
    out = subprocess.run([sys.executable, str(example)], capture_output=True, text=True,
                         check=True).stdout
    lines = out.splitlines()
    assert lines[0].startswith("solved soc ")
    soc = lines[0].split()[2]
    assert lines[1] == f"valid: True soc {soc}"
    assert lines[-1] == "makespan 5.0 valid: True"

    docs = (root / "docs/python.md").read_text()
    assert "```python\n" + example.read_text() + "```\n" in docs
    shown = "$ PYTHONPATH=build/python python3 examples/python/quickstart.py\n" + out
    assert "```text\n" + shown + "```\n" in docs
