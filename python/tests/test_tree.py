"""aoctomap.Tree against brute force in numpy, and its bad inputs."""

import pathlib

import numpy as np
import pytest

import aoctomap


def random_points(n, seed, dims=3, scale=10.0):
    rng = np.random.default_rng(seed)
    return rng.uniform(0, scale, size=(n, dims))


def same_tree(a, b):
    pa, ia = a.points()
    pb, ib = b.points()
    assert a.leaf_count == b.leaf_count and a.depth == b.depth
    np.testing.assert_array_equal(ia, ib)
    np.testing.assert_array_equal(pa, pb)


def test_layouts_build_the_same_tree():
    points = random_points(4000, 1)
    reference = aoctomap.Tree(points, leaf_size=0.4)
    padded = np.zeros((len(points), 5))
    padded[:, 1:4] = points
    same_tree(reference, aoctomap.Tree(padded[:, 1:4], leaf_size=0.4))  # strided rows
    same_tree(reference, aoctomap.Tree(np.asfortranarray(points), leaf_size=0.4))  # column-major
    flipped = aoctomap.Tree(points[::-1], leaf_size=0.4)  # negative stride: the input rows reversed
    _, rows = flipped.points()
    assert sorted(rows) == list(range(len(points)))
    singles = points.astype(np.float32)
    same_tree(aoctomap.Tree(singles.astype(np.float64), leaf_size=0.4), aoctomap.Tree(singles, leaf_size=0.4))
    flat = aoctomap.Tree(points[:, :2].copy(), leaf_size=0.4, dim=2)
    same_tree(flat, aoctomap.Tree(points, leaf_size=0.4, dim=2))  # z ignored


def test_queries_match_brute_force():
    for dim in (2, 3):
        points = random_points(3000, 7 + dim, dims=dim)
        tree = aoctomap.Tree(points, mcr=0.3, dim=dim)
        rng = np.random.default_rng(dim)
        for _ in range(50):
            p = rng.uniform(-1, 11, size=dim)
            index, distance = tree.nearest(p)
            brute = np.sqrt(((points - p) ** 2).sum(axis=1))
            assert distance == pytest.approx(brute.min(), abs=1e-12)
            assert brute[index] == pytest.approx(distance, abs=1e-12)
            a, b = rng.uniform(0, 10, size=dim), rng.uniform(0, 10, size=dim)
            r = rng.uniform(0.05, 1.0)
            d = b - a
            t = np.clip((points - a) @ d / (d @ d), 0, 1)
            near = np.sqrt(((points - (a + t[:, None] * d)) ** 2).sum(axis=1)) <= r
            assert sorted(tree.points_near_segment(a, b, r)) == list(np.flatnonzero(near))
            assert tree.any_point_near_segment(a, b, r) == bool(near.any())
            leaf = tree.leaf_at(p)
            if leaf >= 0:
                low, high = tree.split_boundary(leaf)
                assert np.all(low <= p) and np.all(p < high + 1e-12)
                inside = np.all((points >= low) & (points < high), axis=1)
                assert sorted(tree.leaf_indices(leaf)) == list(np.flatnonzero(inside))
        low, high = rng.uniform(0, 5, size=dim), rng.uniform(5, 10, size=dim)
        expected = []
        for leaf in tree.leaves():
            lo, hi = tree.split_boundary(leaf)
            if np.all(lo <= high) and np.all(hi >= low):
                expected.append(leaf)
        assert sorted(tree.leaves_in_box(low, high)) == sorted(expected)


def test_version_is_the_project_version():
    cmake = (pathlib.Path(__file__).resolve().parents[2] / "CMakeLists.txt").read_text()
    assert f"VERSION {aoctomap.__version__} " in cmake


def test_resolutions_and_shape():
    points = random_points(500, 3, dims=2, scale=200)
    assert aoctomap.Tree(points, leaf_size=3.0, dim=2).leaf_size == 3.0
    assert aoctomap.Tree(points, depth=5, dim=2).depth == 5
    assert aoctomap.Tree(points, mcr=1.5, dim=2).leaf_size <= 3.0
    tree = aoctomap.Tree(points, leaf_size=3.0, dim=2)
    assert tree.point_count == 500 and tree.dim == 2 and tree.memory_bytes > 0
    low, high = tree.bounds
    np.testing.assert_array_equal(low, points.min(axis=0))
    np.testing.assert_array_equal(high, points.max(axis=0))


def test_insert_and_subdivide():
    points = random_points(2000, 5)
    tree = aoctomap.Tree(points, depth=3)
    more = random_points(300, 6)
    tree.insert(more)
    assert tree.point_count == 2300
    leaves = tree.leaves()[:4]
    new = tree.subdivide(leaves)
    assert len(new) >= 4 and tree.max_depth == 4
    _, rows = tree.points()
    assert sorted(rows) == list(range(2300))


def test_bad_inputs_raise_with_the_message():
    points = random_points(10, 2)
    bad = points.copy()
    bad[4, 1] = np.nan
    with pytest.raises(aoctomap.InvalidArgument, match="point 4 has a non-finite coordinate"):
        aoctomap.Tree(bad, depth=3)
    with pytest.raises(ValueError, match=r"shape \(N, 2\) or \(N, 3\), got \(10, 4\)"):
        aoctomap.Tree(np.zeros((10, 4)), depth=3)
    with pytest.raises(TypeError, match="float64 or float32, not int64"):
        aoctomap.Tree(np.zeros((10, 3), dtype=np.int64), depth=3)
    with pytest.raises(TypeError, match="numpy array"):
        aoctomap.Tree([[0, 0, 0]], depth=3)
    with pytest.raises(ValueError, match="exactly one of leaf_size, depth and mcr"):
        aoctomap.Tree(points, depth=3, leaf_size=1.0)
    with pytest.raises(ValueError, match="exactly one"):
        aoctomap.Tree(points)
    with pytest.raises(aoctomap.InvalidArgument, match="3D tree needs 3 columns"):
        aoctomap.Tree(points[:, :2].copy(), depth=3)
    with pytest.raises(ValueError, match="dim must be 2 or 3"):
        aoctomap.Tree(points, depth=3, dim=4)
    with pytest.raises(aoctomap.InvalidArgument, match="outside the given tree domain"):
        aoctomap.Tree(points, depth=3, domain=((0, 0, 0), (1, 1, 1)))
    tree = aoctomap.Tree(points, depth=2)
    with pytest.raises(IndexError, match="node 99999 is not in the tree"):
        tree.leaf_points(99999)
    with pytest.raises(ValueError, match="is not a leaf"):
        tree.leaf_points(0)
    with pytest.raises(ValueError, match="3 numbers"):
        tree.nearest((1, 2))
    # A refused change changes nothing, and a planner made before it still plans.
    planner = aoctomap.Planner(tree, radius=0.01, region=tree.domain)
    with pytest.raises(aoctomap.InvalidArgument, match="point 1 has a non-finite coordinate"):
        tree.insert(np.array([points[0], [np.inf, 0.0, 0.0]]))
    with pytest.raises(aoctomap.InvalidArgument, match="outside the tree's domain"):
        tree.insert(np.array([[1e6, 0.0, 0.0]]))
    assert tree.point_count == 10
    low, high = tree.domain
    assert planner.plan(low + 0.01, high - 0.01).found
