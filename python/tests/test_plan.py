"""aoctomap.plan and Planner: the same results as the aoctomap tool, paths checked by brute force."""

import threading

import numpy as np
import pytest

import aoctomap
from conftest import DATA_DIR, path_clearance, run_cli


def test_perlin_plan_matches_the_cli():
    # The CLI's --scene perlin:3 --cell 3 set-up: leaves of 3/8 m over the map box, the paper's mapping.
    seed, cell, levels = 3, 3.0, 3
    perlin = aoctomap.PerlinMap(seed)
    points = perlin.sample_points()
    low, high = perlin.bounds
    domain = (np.minimum(low, points[:, :2].min(axis=0)), np.maximum(high, points[:, :2].max(axis=0)))
    tree = aoctomap.Tree(points, leaf_size=cell / 2**levels, dim=2, domain=domain)
    result = aoctomap.plan(tree, perlin.start, perlin.goal, radius=0.2, region=(low, high), cell=cell, refine=levels,
                           inflation=0.0, corridor=2.0)
    cli = run_cli("plan", "--scene", f"perlin:{seed}", "--cell", cell, "--refine", levels)
    assert result.status == cli["status"] == "exact"
    mine = result.as_dict()
    for key in ("length", "grid_length", "refinements", "cells", "cell_size", "expanded", "waypoints", "polished",
                "refined_units", "points", "dim"):
        assert mine[key] == cli[key], key
    assert path_clearance(points[:, :2], result.path) > 0.2


def test_defaults_on_a_real_scan(room):
    # Only a radius: JpsPlanner's rule picks the cells. Start and goal in the room's free space.
    tree = aoctomap.Tree(room, leaf_size=0.1)
    planner = aoctomap.Planner(tree, radius=0.2)
    low, high = tree.bounds
    rng = np.random.default_rng(4)
    found = 0
    for _ in range(6):
        ends = []
        while len(ends) < 2:
            p = rng.uniform(low + 0.3, high - 0.3)
            if tree.nearest(p)[1] > 0.3:
                ends.append(p)
        result = planner.plan(*ends)
        assert result.status in ("exact", "no_path"), result
        if result.found:
            found += 1
            np.testing.assert_allclose(result.path[0], ends[0])
            np.testing.assert_allclose(result.path[-1], ends[1])
            assert path_clearance(room, result.path) > 0.2
            assert result.length == pytest.approx(np.linalg.norm(np.diff(result.path, axis=0), axis=1).sum())
    assert found >= 3


def test_bad_queries_are_statuses_and_bad_settings_errors(room):
    tree = aoctomap.Tree(room, leaf_size=0.1)
    inside_a_point = room[100]
    result = aoctomap.plan(tree, inside_a_point, tree.bounds[1] - 0.5, radius=0.2)
    assert result.status == "invalid_start" and "radius" in result.message and not result.found
    assert result.path.shape == (0, 3)
    nan = aoctomap.plan(tree, (np.nan, 0, 0), tree.bounds[1] - 0.5, radius=0.2)
    assert nan.status == "invalid_start" and "not finite" in nan.message
    far = tree.bounds[1] + 100
    assert aoctomap.plan(tree, tree.bounds[0] + 0.5, far, radius=0.2).status == "invalid_goal"
    with pytest.raises(ValueError, match="mapping must be 'fixed' or 'adaptive'"):
        aoctomap.Planner(tree, radius=0.2, mapping="octile")
    with pytest.raises(ValueError, match="not a cell edge of this tree"):
        aoctomap.Planner(tree, radius=0.2, cell=0.33)
    with pytest.raises(aoctomap.InvalidArgument):
        aoctomap.Planner(tree, radius=-1)
    with pytest.raises(aoctomap.InvalidArgument, match="budget|too large|cells"):
        aoctomap.Planner(tree, radius=0.2, cell=tree.leaf_size, refine=0, max_cells=1000)
    for weight in (0.5, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="heuristic_weight must be finite and >= 1"):
            aoctomap.Planner(tree, radius=0.2, heuristic_weight=weight)
    for tolerance in (-0.1, float("nan"), float("inf")):
        with pytest.raises(ValueError, match="detour_tolerance must be finite and >= 0"):
            aoctomap.Planner(tree, radius=0.2, detour_tolerance=tolerance)
    with pytest.raises(TypeError):
        aoctomap.Planner(tree)  # the radius is required
    with pytest.raises(ValueError, match="3 numbers"):
        aoctomap.plan(tree, (0, 0), (1, 1), radius=0.2)


def test_a_heuristic_weight_trades_at_most_its_factor_for_fewer_expansions(room):
    tree = aoctomap.Tree(room, leaf_size=0.1)
    optimal = aoctomap.plan(tree, (-1, 0, 0), (9, 0, 0), radius=0.2)
    weighted = aoctomap.plan(tree, (-1, 0, 0), (9, 0, 0), radius=0.2, heuristic_weight=1.5)
    assert optimal.found and weighted.found
    assert weighted.expanded < optimal.expanded
    assert weighted.grid_length <= 1.5 * optimal.grid_length
    path = weighted.path
    assert not any(tree.any_point_near_segment(path[i], path[i + 1], 0.2) for i in range(len(path) - 1))


def test_a_detour_is_clear_and_within_its_tolerance_of_the_straight_line(room):
    tree = aoctomap.Tree(room, leaf_size=0.1)
    low, high = tree.bounds
    searching = aoctomap.Planner(tree, radius=0.2)
    detouring = aoctomap.Planner(tree, radius=0.2, detour_tolerance=0.05)
    rng = np.random.default_rng(3)
    detours = 0
    for _ in range(60):
        start, goal = rng.uniform(low + 0.5, high - 0.5), rng.uniform(low + 0.5, high - 0.5)
        start[2] = goal[2] = 0.5 * (low[2] + high[2])
        if tree.any_point_near_segment(start, start, 0.25) or tree.any_point_near_segment(goal, goal, 0.25):
            continue
        if not tree.any_point_near_segment(start, goal, 0.2):
            continue
        searched, result = searching.plan(start, goal), detouring.plan(start, goal)
        assert not searched.detour
        if not result.detour:
            assert result.status == searched.status
            continue
        detours += 1
        path = result.path
        assert path.shape == (3, 3) and result.expanded == 0
        assert path_clearance(room, path) > 0.2
        assert result.length <= 1.05 * np.linalg.norm(goal - start) + 1e-9
        if searched.found:
            assert result.length <= 1.05 * searched.length + 1e-9
    assert detours > 0


def test_a_changed_tree_is_refused():
    points = np.random.default_rng(1).uniform(0, 10, size=(500, 2))
    tree = aoctomap.Tree(points, leaf_size=0.25, dim=2)
    planner = aoctomap.Planner(tree, radius=0.1, region=((0, 0), (10, 10)))
    tree.insert(np.array([[5.0, 5.0]]))
    with pytest.raises(ValueError, match="tree changed"):
        planner.plan((0.1, 0.1), (9.9, 9.9))


def test_queries_from_several_threads_agree():
    perlin = aoctomap.PerlinMap(5)
    points = perlin.sample_points()
    tree = aoctomap.Tree(points, leaf_size=3.0 / 8, dim=2)
    planner = aoctomap.Planner(tree, radius=0.2, region=perlin.bounds)
    expected = planner.plan(perlin.start, perlin.goal).length
    lengths = []

    def query():
        lengths.append(planner.plan(perlin.start, perlin.goal).length)

    threads = [threading.Thread(target=query) for _ in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join()
    assert lengths == [expected] * 4
