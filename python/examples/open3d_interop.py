"""Open3D and aoctomap: an open3d.geometry.PointCloud into a tree (no copy), a path planned on it,
and the hull-downsampled cloud and the path back as Open3D geometry.

    python3 python/examples/open3d_interop.py [CLOUD.pcd|.ply] [--out DIR]

Prints one JSON line: points, kept, the path's status and length, and where the outputs went.
"""

import argparse
import json
import pathlib

import numpy as np
import open3d as o3d

import aoctomap

HERE = pathlib.Path(__file__).resolve().parent


def free_point(tree, rng, low, high, clearance):
    """A random point of the box at least `clearance` from every point of the tree."""
    while True:
        p = rng.uniform(low, high)
        if tree.nearest(p)[1] > clearance:
            return p


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("cloud", nargs="?", default=str(HERE.parents[1] / "tests/data/pointclouds/room_scan1.pcd"))
    parser.add_argument("--out", default="open3d_out", help="folder for kept.ply and path.ply")
    parser.add_argument("--radius", type=float, default=0.2, help="robot radius (m)")
    args = parser.parse_args()

    pcd = o3d.io.read_point_cloud(args.cloud)
    points = np.asarray(pcd.points)  # a view of Open3D's buffer: (N, 3) float64
    tree = aoctomap.Tree(points, leaf_size=0.1)  # read in place, no copy

    low, high = tree.bounds
    rng = np.random.default_rng(0)
    margin = args.radius + 0.1
    start = free_point(tree, rng, low + margin, high - margin, margin)
    goal = free_point(tree, rng, low + margin, high - margin, margin)
    result = aoctomap.plan(tree, start, goal, radius=args.radius)

    # Back to Open3D: the hull-downsampled cloud (kept rows of the input) and the path as a line set.
    kept = aoctomap.hull_downsample(aoctomap.Tree(points, depth=7))
    downsampled = pcd.select_by_index(kept.tolist())
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    o3d.io.write_point_cloud(str(out / "kept.ply"), downsampled)
    if result.found:
        lines = o3d.geometry.LineSet(points=o3d.utility.Vector3dVector(result.path),
                                     lines=o3d.utility.Vector2iVector([[i, i + 1] for i in range(len(result.path) - 1)]))
        o3d.io.write_line_set(str(out / "path.ply"), lines)
    print(json.dumps({"points": len(points), "kept": len(downsampled.points), "status": result.status,
                      "length": result.length if result.found else None, "waypoints": len(result.path),
                      "out": str(out)}))
    return 0 if result.found else 1


if __name__ == "__main__":
    raise SystemExit(main())
