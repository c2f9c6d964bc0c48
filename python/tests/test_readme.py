"""The README's Python example, executed as it is written (from the repository root)."""

import os
import re
import subprocess
import sys

from conftest import SOURCE_DIR


def test_readme_python_example_runs():
    readme = (SOURCE_DIR / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", readme, re.S)
    assert blocks, "the README has a Python example"
    for code in blocks:
        result = subprocess.run([sys.executable, "-c", code], cwd=SOURCE_DIR, capture_output=True, text=True,
                                env=dict(os.environ))
        assert result.returncode == 0, result.stderr
        assert "exact" in result.stdout
