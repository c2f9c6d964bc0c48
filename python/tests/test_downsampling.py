"""hull_downsample: the aoctomap tool's result, and the rules of Algorithm 3 checked on the output."""

import numpy as np

import aoctomap
from conftest import run_cli


def test_hull_downsample_matches_the_cli(room, tmp_path):
    tree = aoctomap.Tree(room, depth=7)
    kept = aoctomap.hull_downsample(tree)
    out = tmp_path / "kept.xyz"
    from conftest import DATA_DIR

    run_cli("downsample", "--in", DATA_DIR / "pointclouds" / "room_scan1.pcd", "--depth", 7, "--out", out)
    cli = aoctomap.read_cloud(str(out))
    assert len(cli) == len(kept)
    np.testing.assert_allclose(np.unique(cli, axis=0), np.unique(room[kept], axis=0), atol=1e-6)
    # Every leaf keeps a point and its NodeBoundary.
    kept_set = set(kept.tolist())
    for leaf in tree.leaves()[::37]:
        rows = tree.leaf_indices(leaf)
        mine = [r for r in rows if r in kept_set]
        assert mine
        np.testing.assert_array_equal(room[mine].min(axis=0), room[rows].min(axis=0))
        np.testing.assert_array_equal(room[mine].max(axis=0), room[rows].max(axis=0))


def test_meshes_baselines_and_distances(room):
    tree = aoctomap.Tree(room, depth=6)
    kept, vertices, triangles = aoctomap.hull_downsample(tree, meshes=True)
    assert vertices.shape[1] == 3 and triangles.shape[1] == 3 and triangles.max() < len(vertices)
    voxels = aoctomap.voxel_downsample(tree, room)
    assert len(voxels) == tree.leaf_count
    sample = aoctomap.random_sample(len(room), 1000, seed=1)
    assert len(set(sample.tolist())) == 1000
    d = aoctomap.cloud_distances(room, room[kept])
    assert d["mean_sample_to_original"] == 0 and d["chamfer"] == d["mean_original_to_sample"]
