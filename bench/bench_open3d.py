"""Open3D's voxel_down_sample against the hull downsampling, in the same run, on the real scans.

    PYTHONPATH=build/python python3 bench/bench_open3d.py [--data DIR] [--depth 7] [--repeats 5] [--csv OUT]
        [--png OUT] [--from-csv CSV (only draw the picture of an earlier run)]

Per scan: the tree at `depth` fixes the leaf edge s; Open3D's voxel grid runs at voxel size s (its
grid starts at the cloud's minimum corner, the tree's at its own origin: the cells differ by a shift),
Open3D again at the voxel size that keeps as many points as the hull method (retention matched),
the hull downsampling on the tree's leaves (timed with and without building the tree), and the
tree's own voxel baseline (leaf centroids). Time is the median of the repeats; retention is kept /
input; the Chamfer and Hausdorff distances are exact (aoctomap.cloud_distances).
"""

import argparse
import csv
import os
import pathlib
import statistics
import sys
import time

import numpy as np
import open3d as o3d

import aoctomap

ROOT = pathlib.Path(__file__).resolve().parents[1]
SCANS = ["room_scan1.pcd", "office1.pcd", "capture0001.pcd", "capture0002.pcd", "redwood_livingroom_fragment.pcd",
         "frag_115.ply", "octomap_scan.dat", "geb079.bt"]


def median_ms(call, repeats):
    times, result = [], None
    for _ in range(repeats):
        begin = time.perf_counter()
        result = call()
        times.append(1e3 * (time.perf_counter() - begin))
    return statistics.median(times), result


def matched_voxel_size(pcd, target):
    """The voxel size at which Open3D keeps about `target` points (bisection on a log scale, 0.5%)."""
    low, high = 1e-5, float(np.max(pcd.get_max_bound() - pcd.get_min_bound()))
    for _ in range(60):
        middle = (low * high) ** 0.5
        count = len(pcd.voxel_down_sample(middle).points)
        if abs(count - target) <= 0.005 * target:
            return middle
        low, high = (middle, high) if count > target else (low, middle)
    return (low * high) ** 0.5


def draw(rows, path):
    """Per scan: time on a log axis, and the Chamfer distance at the hull method's retention."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    scans = list(dict.fromkeys(row[0] for row in rows))
    def series(prefix, column):
        return [float(next(r for r in rows if r[0] == scan and r[3].startswith(prefix))[column]) for scan in scans]

    x = np.arange(len(scans))
    fig, (left, right) = plt.subplots(1, 2, figsize=(14, 5.5))
    width = 0.27
    for k, (prefix, label, colour) in enumerate((("open3d voxel_down_sample,", "Open3D voxel, hull's retention", "#d9822b"),
                                                 ("open3d voxel_down_sample", "Open3D voxel, leaf edge", "#f0c080"),
                                                 ("hull (tree build", "hull (tree build + hull)", "#1e5ad6"))):
        left.bar(x + (k - 1) * width, series(prefix, 4), width, label=label, color=colour)
    left.set_yscale("log")
    left.set_ylabel("time (ms, log)")
    left.set_title("Downsampling time, median of the repeats")
    for k, (prefix, label, colour) in enumerate((("open3d voxel_down_sample,", "Open3D voxel, hull's retention", "#d9822b"),
                                                 ("hull (tree build", "hull", "#1e5ad6"))):
        right.bar(x + (k - 0.5) * width, series(prefix, 7), width, label=label, color=colour)
    right.set_yscale("log")
    right.set_ylabel("Chamfer distance to the input (mm, log)")
    right.set_title("Geometry lost at the same retention")
    for axis in (left, right):
        low, high = axis.get_ylim()
        axis.set_ylim(low, high * 4)  # room for the legend above the bars
        axis.set_xticks(x)
        axis.set_xticklabels([s.rsplit(".", 1)[0].replace("_livingroom_fragment", "") for s in scans], rotation=30, ha="right")
        axis.legend(loc="upper left")
        axis.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--data", default=os.environ.get("AOCTOMAP_DATA_DIR", str(ROOT.parent / "shared/data")))
    parser.add_argument("--depth", type=int, default=7)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--csv")
    parser.add_argument("--png")
    parser.add_argument("--from-csv")
    args = parser.parse_args()
    if args.from_csv:
        with open(args.from_csv) as f:
            draw(list(csv.reader(f))[1:], args.png)
        return
    rows = []
    for i, name in enumerate(SCANS):
        sys.stderr.write(f"\rscan {i + 1}/{len(SCANS)}: {name}            ")
        sys.stderr.flush()
        points = aoctomap.read_cloud(pathlib.Path(args.data) / "pointclouds" / name)
        pcd = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(points))
        tree = aoctomap.Tree(points, depth=args.depth)
        s = tree.leaf_size
        o3d_ms, voxels = median_ms(lambda: pcd.voxel_down_sample(s), args.repeats)
        build_ms, _ = median_ms(lambda: aoctomap.Tree(points, depth=args.depth), args.repeats)
        hull_ms, kept = median_ms(lambda: aoctomap.hull_downsample(tree), args.repeats)
        centroid_ms, centroids = median_ms(lambda: aoctomap.voxel_downsample(tree, points), args.repeats)
        matched = matched_voxel_size(pcd, len(kept))
        matched_ms, matched_voxels = median_ms(lambda: pcd.voxel_down_sample(matched), args.repeats)
        for method, ms, sample in (("open3d voxel_down_sample", o3d_ms, np.asarray(voxels.points)),
                                   (f"open3d voxel_down_sample, size {matched:.4f} (hull's count)", matched_ms,
                                    np.asarray(matched_voxels.points)),
                                   ("hull (tree build + hull)", build_ms + hull_ms, points[kept]),
                                   ("hull (on a built tree)", hull_ms, points[kept]),
                                   ("tree voxel centroids (on a built tree)", centroid_ms, centroids)):
            d = aoctomap.cloud_distances(points, sample)
            rows.append([name, len(points), f"{s:.4f}", method, f"{ms:.2f}", len(sample),
                         f"{100 * len(sample) / len(points):.1f}", f"{d['chamfer'] * 1e3:.4g}",
                         f"{d['hausdorff'] * 1e3:.4g}"])
    sys.stderr.write("\n")
    header = ["scan", "points", "leaf_m", "method", "ms", "kept", "kept_pct", "chamfer_mm", "hausdorff_mm"]
    print(f"machine: {os.cpu_count()} cores; depth {args.depth}; medians of {args.repeats}; Open3D {o3d.__version__}")
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for row in rows:
        print("| " + " | ".join(str(v) for v in row) + " |")
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(header)
            writer.writerows(rows)
    if args.png:
        draw(rows, args.png)


if __name__ == "__main__":
    main()
