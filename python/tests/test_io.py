"""read_cloud / write_cloud: the C++ readers' results, round trips, and errors naming file and line."""

import numpy as np
import pytest

import aoctomap
from conftest import DATA_DIR, run_cli


def test_reads_what_the_cli_reads(room):
    info = run_cli("info", DATA_DIR / "pointclouds" / "room_scan1.pcd", "--json")
    assert room.shape == (info["points"], 3) and room.dtype == np.float64
    assert room.flags.owndata is False and room.base is not None  # the reader's own buffer, not a copy


@pytest.mark.parametrize("name,encoding", [("c.xyz", None), ("c.ply", "binary"), ("c.pcd", "binary_compressed"),
                                           ("c.pcd", "ascii")])
def test_round_trip(tmp_path, name, encoding):
    points = np.random.default_rng(3).uniform(-5, 5, size=(1000, 3))
    path = tmp_path / name
    aoctomap.write_cloud(str(path), points, encoding=encoding, double_precision=True)
    np.testing.assert_array_equal(aoctomap.read_cloud(str(path)), points)


def test_errors_name_the_file_and_line(tmp_path):
    bad = tmp_path / "bad.xyz"
    bad.write_text("0 0 0\n1 1 1\n2 x 2\n")
    with pytest.raises(aoctomap.ParseError, match=r"bad\.xyz:3:"):
        aoctomap.read_cloud(str(bad))
    with pytest.raises(aoctomap.Error, match="missing.pcd"):
        aoctomap.read_cloud(str(tmp_path / "missing.pcd"))
    with pytest.raises(ValueError, match="encoding must be"):
        aoctomap.write_cloud(str(tmp_path / "x.pcd"), np.zeros((3, 3)), encoding="zip")
