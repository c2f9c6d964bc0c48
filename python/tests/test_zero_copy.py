"""A tree from a 1.2M-point array makes no second copy of the points (peak memory, in fresh processes)."""

import subprocess
import sys
import textwrap

SCRIPT = textwrap.dedent("""
    import resource, sys
    import numpy as np
    import aoctomap
    n = 1_200_000
    points = np.random.default_rng(0).uniform(0, 100, size=(n, 3))
    if sys.argv[1] == "float32":
        points = points.astype(np.float32)
    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    if sys.argv[1] == "copied":
        # The control: what one more copy of the points costs.
        tree = aoctomap.Tree(points.copy(), leaf_size=0.5)
    else:
        tree = aoctomap.Tree(points, leaf_size=0.5)
    after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    print((after - before) * 1024, tree.memory_bytes, points.nbytes)
""")


def peak_growth(mode):
    out = subprocess.run([sys.executable, "-c", SCRIPT, mode], capture_output=True, text=True, check=True).stdout.split()
    return [int(value) for value in out]


def test_no_second_copy_of_the_points():
    growth, tree_bytes, array_bytes = peak_growth("in_place")
    copied, _, _ = peak_growth("copied")
    # The build's peak: the tree plus its temporaries (keys, sort buffers), not another copy of the
    # array. The control run with one copy of the array shows the measurement sees a copy.
    assert copied - growth > 0.8 * array_bytes, (growth, copied, array_bytes)
    # float32 is read as it is, not converted into a float64 copy first.
    growth32, _, _ = peak_growth("float32")
    assert growth32 < growth + 0.5 * array_bytes, (growth32, growth, array_bytes)
