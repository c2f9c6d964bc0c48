"""The Open3D example runs on a real scan and writes its outputs."""

import json
import os
import subprocess
import sys

import pytest

from conftest import DATA_DIR, SOURCE_DIR

pytest.importorskip("open3d")


def test_open3d_example(tmp_path):
    result = subprocess.run([sys.executable, str(SOURCE_DIR / "python/examples/open3d_interop.py"),
                             str(DATA_DIR / "pointclouds/room_scan1.pcd"), "--out", str(tmp_path)],
                            capture_output=True, text=True, env=dict(os.environ))
    assert result.returncode == 0, result.stderr
    summary = json.loads(result.stdout.strip().splitlines()[-1])
    assert summary["status"] == "exact" and summary["points"] == 112586
    assert 0 < summary["kept"] < summary["points"]
    assert (tmp_path / "kept.ply").stat().st_size > 0 and (tmp_path / "path.ply").stat().st_size > 0
