"""Shared paths and helpers of the Python suite (run by ctest as Python.pytest, see python/CMakeLists.txt)."""

import json
import os
import pathlib
import subprocess

import numpy as np
import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("AOCTOMAP_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
DATA_DIR = SOURCE_DIR / "tests" / "data"
BIN_DIR = pathlib.Path(os.environ.get("AOCTOMAP_BIN_DIR", SOURCE_DIR / "build" / "bin"))


def run_cli(*args, cwd=None):
    """Runs the aoctomap tool; returns the JSON of its last stdout line."""
    result = subprocess.run([str(BIN_DIR / "aoctomap"), *map(str, args)], capture_output=True, text=True, cwd=cwd)
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout.strip().splitlines()[-1])


def segment_clearance(points, a, b):
    """Brute force: the least distance from any point to the segment a-b."""
    a = np.asarray(a, float)
    b = np.asarray(b, float)
    d = b - a
    length2 = float(d @ d)
    t = np.zeros(len(points)) if length2 == 0 else np.clip((points - a) @ d / length2, 0, 1)
    nearest = a + t[:, None] * d
    return float(np.sqrt(((points - nearest) ** 2).sum(axis=1)).min())


def path_clearance(points, path):
    return min(segment_clearance(points, path[i], path[i + 1]) for i in range(len(path) - 1))


@pytest.fixture(scope="session")
def room():
    import aoctomap

    return aoctomap.read_cloud(DATA_DIR / "pointclouds" / "room_scan1.pcd")
