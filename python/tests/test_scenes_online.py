"""The seeded scenes, and the online map update clearing what a ray shows free."""

import numpy as np
import pytest

import aoctomap
from conftest import run_cli


def test_scenes_are_the_cli_scenes():
    perlin = aoctomap.PerlinMap(2)
    points = perlin.sample_points()
    cli = run_cli("plan", "--scene", "perlin:2", "--cell", 3, "--refine", 0)
    assert len(points) == cli["points"]
    np.testing.assert_array_equal(points, aoctomap.PerlinMap(2).sample_points())
    assert not perlin.is_obstacle(*perlin.start)
    shapes, (low, high) = aoctomap.shapes_scene(1)
    assert shapes.shape[1] == 3 and np.all(shapes >= low - 1e-9) and np.all(shapes <= high + 1e-9)


def test_a_ray_clears_a_ghost():
    # A wall at x = 10 seen before; a ghost point at x = 5 on the ray to it is cleared, the wall stays.
    wall = np.array([[10.0, y, z] for y in np.linspace(-1, 1, 21) for z in np.linspace(-1, 1, 21)])
    ghost = np.array([[5.0, 0.0, 0.0]])
    tree = aoctomap.Tree(np.vstack([wall, ghost]), leaf_size=0.25, domain=((-16, -16, -16), (16, 16, 16)))
    counts = aoctomap.update_with_scan(tree, np.array([[10.0, 0.0, 0.0]]), (0, 0, 0))
    assert counts["cleared"] == 1
    assert tree.nearest((5, 0, 0))[1] > 4
    assert tree.nearest((10, 0, 0))[1] == 0


def test_misses_clear_as_rays_and_add_nothing():
    # A beam with no return along +x: the ghost on it goes, and nothing is added at the range.
    ghost = np.array([[5.0, 0.0, 0.0], [-5.0, 0.0, 0.0]])
    tree = aoctomap.Tree(ghost, leaf_size=0.25, domain=((-16, -16, -16), (16, 16, 16)))
    counts = aoctomap.update_with_scan(tree, np.empty((0, 3)), (0, 0, 0), misses=np.array([[12.0, 0.0, 0.0]]))
    assert counts["cleared"] == 1 and counts["inserted"] == 0
    assert tree.point_count == 1 and tree.nearest((-5, 0, 0))[1] == 0
    with pytest.raises(ValueError, match="miss 0"):
        aoctomap.update_with_scan(tree, np.empty((0, 3)), (0, 0, 0), misses=np.array([[np.nan, 0.0, 0.0]]))
    assert tree.point_count == 1


def test_a_bad_thread_count_is_refused_and_changes_nothing():
    tree = aoctomap.Tree(np.array([[1.0, 0.0, 0.0]]), leaf_size=0.25, domain=((-4, -4, -4), (4, 4, 4)))
    with pytest.raises(ValueError, match="threads -1"):
        aoctomap.update_with_scan(tree, np.array([[2.0, 0.0, 0.0]]), (0, 0, 0), threads=-1)
    assert tree.point_count == 1
    assert aoctomap.update_with_scan(tree, np.array([[2.0, 0.0, 0.0]]), (0, 0, 0), threads=1)["cleared"] == 1


def test_a_planner_catches_up_with_scan_updates():
    # A ghost bar at x = 5 sends the path around it; a scan from the start toward a wall at x = 10
    # clears the bar's middle. The planner made before the scan then finds the path a new planner
    # finds, straight through.
    wall = np.array([[10.0, y] for y in np.linspace(-5, 5, 201)])
    bar = np.array([[5.0, y] for y in np.linspace(-5.5, 5.5, 221)])
    tree = aoctomap.Tree(np.vstack([wall, bar]), leaf_size=0.25, dim=2, domain=((-8, -8), (24, 24)))
    region = ((-1, -6), (11, 6))
    planner = aoctomap.Planner(tree, radius=0.1, region=region)
    around = planner.plan((0, 0), (8, 0))
    assert around.found and around.length > 12
    hits = np.array([[10.0, y, 0.0] for y in np.linspace(-5, 5, 401)])
    counts = aoctomap.update_with_scan(tree, hits, (0, 0))
    assert counts["cleared"] > 50
    through = planner.plan((0, 0), (8, 0))
    fresh = aoctomap.Planner(tree, radius=0.1, region=region).plan((0, 0), (8, 0))
    assert through.found and through.length < 8.5
    np.testing.assert_array_equal(through.path, fresh.path)
    tree.insert(np.array([[4.0, 0.0]]))
    with pytest.raises(ValueError, match="not only by update_with_scan"):
        planner.plan((0, 0), (8, 0))
