"""aoctomap: adaptive quadtree/octree maps of point clouds, and Jump Point Search planning on them.

The C++ library through pybind11. Arrays in are numpy arrays (read in place where the docstring
says so); arrays out are numpy arrays. Errors are aoctomap.Error (RuntimeError),
aoctomap.InvalidArgument and aoctomap.ParseError (ValueError), with the library's message.

    import numpy as np, aoctomap
    points = aoctomap.read_cloud("room_scan1.pcd")            # (N, 3) float64
    tree = aoctomap.Tree(points, leaf_size=0.1)               # no copy of the array
    result = aoctomap.plan(tree, start=(1, 1, 1), goal=(8, 3, 1), radius=0.2)
    print(result.status, result.length, result.path.shape)
"""

from ._aoctomap import (  # noqa: F401 (re-exported)
    EXPERIMENT_CSV_HEADER,
    __version__,
    Error,
    Grid,
    InvalidArgument,
    ParseError,
    PerlinMap,
    Planner,
    PlanResult,
    Tree,
    cloud_distances,
    experiment_rows,
    hull_downsample,
    random_sample,
    read_cloud,
    shapes_scene,
    update_with_scan,
    voxel_downsample,
    write_cloud,
)

__all__ = [
    "EXPERIMENT_CSV_HEADER", "Error", "Grid", "InvalidArgument", "ParseError", "PerlinMap", "Planner", "PlanResult",
    "Tree", "cloud_distances", "experiment_rows", "hull_downsample", "plan", "random_sample", "read_cloud",
    "shapes_scene", "update_with_scan", "voxel_downsample", "write_cloud",
]


def plan(tree, start, goal, *, radius, **options):
    """One query on a tree: Planner(tree, radius=radius, **options).plan(start, goal).

    With only a radius the planner picks its base cell and refinement levels by JpsPlanner's rule
    (base cells of at most radius / 2, refined down to radius / 4). The options are Planner's:
    region, cell, mapping, refine, corridor, inflation, max_cells, time_limit, shortcut, any_angle,
    heuristic_weight, detour_tolerance.
    For several queries on one tree, make a Planner once: its grids are built once.
    """
    return Planner(tree, radius=radius, **options).plan(start, goal)
