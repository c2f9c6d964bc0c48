"""Grids as numpy arrays: the fixed mapping against brute force, the bit words as a view."""

import numpy as np
import pytest

import aoctomap


def test_fixed_grid_is_the_cells_near_points():
    rng = np.random.default_rng(2)
    points = rng.uniform(0, 20, size=(400, 2))
    tree = aoctomap.Tree(points, leaf_size=0.5, dim=2)
    for inflation in (0.0, 0.6):
        grid = tree.fixed_grid(1.0, inflation=inflation, region=((0, 0), (20, 20)))
        occupied = grid.occupied()
        assert occupied.shape == grid.shape == (20, 20) and occupied.dtype == np.bool_
        # Brute force: cell [x, y] is occupied iff a point lies within the inflation of its box.
        lo = np.stack(np.meshgrid(np.arange(20), np.arange(20), indexing="ij"), axis=-1) * 1.0 + grid.origin
        expected = np.zeros((20, 20), bool)
        for p in points:
            gap = np.maximum(np.maximum(lo - p, p - (lo + 1.0)), 0)
            expected |= np.sqrt((gap ** 2).sum(axis=-1)) <= inflation
        if inflation == 0:
            cells = np.floor((points - grid.origin) / 1.0).astype(int)
            expected = np.zeros((20, 20), bool)
            expected[cells[:, 0], cells[:, 1]] = True
        np.testing.assert_array_equal(occupied, expected)
        assert grid.occupied_count == expected.sum()


def test_words_are_a_read_only_view():
    points = np.random.default_rng(5).uniform(0, 10, size=(300, 3))
    tree = aoctomap.Tree(points, leaf_size=0.5)
    grid = tree.fixed_grid(0.5)
    words = grid.words
    assert not words.flags.writeable and not words.flags.owndata
    assert np.shares_memory(words, grid.words)  # the grid's own buffer, twice
    occupied = grid.occupied()
    nx, ny, nz = grid.shape
    rows = words.reshape(nz, ny, grid.words_per_row)
    bits = np.unpackbits(rows.view(np.uint8), axis=-1, bitorder="little")[..., :nx]
    np.testing.assert_array_equal(bits.transpose(2, 1, 0).astype(bool), occupied)
    del grid
    assert words.sum() >= 0  # the view keeps the grid alive


def test_adaptive_grid_and_errors():
    points = np.random.default_rng(6).uniform(0, 10, size=(300, 2))
    tree = aoctomap.Tree(points, depth=5, dim=2)
    grid = tree.adaptive_grid()
    assert grid.dim == 2 and grid.occupied_count > 0
    with pytest.raises(aoctomap.InvalidArgument):
        tree.adaptive_grid(ratio=1.5)
    with pytest.raises(aoctomap.InvalidArgument):
        tree.fixed_grid(-1.0)
