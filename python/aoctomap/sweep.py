"""Experiment sweeps on Dask distributed.

    python3 -m aoctomap.sweep experiment --maps N [--seed0 S] [--cells 2.6,2.8,...] [--radius R]
        --scheduler ADDRESS|local [--workers W] [--shard K] --csv OUT

Runs the paper's planning experiment (what `aoctomap experiment perlin` runs) as dask.distributed
tasks: the seeds are cut into shards (K maps each, or by default of decreasing size, 25 maps
down to 1, so that no worker waits long for the other at the end), each shard one task (one map
after another on one thread, aoctomap.experiment_rows), and the rows are merged in seed order
into the CSV that `aoctomap experiment perlin --csv` writes for the same maps (the same rows,
time columns aside).
`local` starts a LocalCluster of W single-threaded worker processes; an address (tcp://host:8786)
joins a running scheduler, whose workers must be able to import aoctomap. A task whose worker dies
is run again on another (the scheduler's allowed-failures, 3 by default); one that raises is retried
twice. Progress goes to stderr.
"""

import argparse
import json
import math
import sys
import time
import uuid


_malloc_tuned = False


def _undo_nanny_malloc_trim():
    """Dask's nanny starts workers with MALLOC_TRIM_THRESHOLD_=65536. Setting it also pins glibc's
    mmap threshold at 128 KiB, so every large buffer a plan allocates is mmap'd and unmapped again,
    page-faulting anew each time: the experiment ran 2.2x slower. Once per worker process, glibc's
    thresholds are set back to its dynamic maximums (32 MiB mmap, 128 MiB trim)."""
    global _malloc_tuned
    if _malloc_tuned:
        return
    _malloc_tuned = True
    try:
        import ctypes

        libc = ctypes.CDLL("libc.so.6")
        m_trim_threshold, m_mmap_threshold = -1, -3  # glibc's malloc.h
        libc.mallopt(m_mmap_threshold, 32 << 20)
        libc.mallopt(m_trim_threshold, 128 << 20)
    except OSError:  # not glibc: nothing to undo
        pass


def _import_aoctomap():
    import aoctomap  # noqa: F401

    _undo_nanny_malloc_trim()


def experiment_task(seeds, cells, radius):
    """The experiment's CSV rows for these seeds, on the worker that runs the task."""
    import aoctomap

    _undo_nanny_malloc_trim()
    # One thread: the worker is single-threaded, the other cores are other workers'.
    return aoctomap.experiment_rows(list(seeds), list(cells), radius, threads=1)


def _progress(done, total, started):
    width = 30
    filled = int(width * done / total) if total else width
    elapsed = time.monotonic() - started
    sys.stderr.write(f"\rmaps {done}/{total} [{'#' * filled}{'.' * (width - filled)}] {elapsed:.1f} s")
    sys.stderr.flush()


def guided_shards(seeds, workers, largest=25):
    """Shards of decreasing size (guided scheduling): each a quarter of the remaining seeds' share
    per worker, at most `largest`, so the last tasks are single maps and no worker waits long for
    the other at the end. Dask runs tasks in about the order they were submitted."""
    shards, i = [], 0
    while i < len(seeds):
        size = max(1, min(largest, math.ceil((len(seeds) - i) / (4 * workers))))
        shards.append(seeds[i:i + size])
        i += size
    return shards


def run_experiment(client, seeds, cells, radius, shard=None, progress=True):
    """Submits the shards (of `shard` maps, or guided_shards) to the client and returns the CSV
    text (header and rows, in seed order)."""
    from distributed import as_completed

    run = uuid.uuid4().hex[:8]
    if shard:
        shards = [seeds[i:i + shard] for i in range(0, len(seeds), shard)]
    else:
        shards = guided_shards(seeds, max(1, len(client.scheduler_info()["workers"])))
    futures = [client.submit(experiment_task, chunk, cells, radius, key=f"aoctomap-experiment-{run}-{chunk[0]}",
                             retries=2, pure=False) for chunk in shards]
    sizes = {future.key: len(chunk) for future, chunk in zip(futures, shards)}
    rows = {}
    done = 0
    started = time.monotonic()
    for future in as_completed(futures):
        rows[future.key] = future.result()
        done += sizes[future.key]
        if progress:
            _progress(done, len(seeds), started)
    if progress:
        sys.stderr.write("\n")
    from aoctomap import EXPERIMENT_CSV_HEADER

    return EXPERIMENT_CSV_HEADER + "\n" + "".join(rows[f.key] for f in futures)


def _parse_cells(text):
    try:
        cells = [float(item) for item in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"--cells expects comma-separated numbers, got '{text}'")
    if not cells or any(not (c > 0) or not math.isfinite(c) for c in cells):
        raise argparse.ArgumentTypeError(f"--cells must be positive numbers, got '{text}'")
    return cells


def _positive_int(text):
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got '{text}'")
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected a positive integer, got {value}")
    return value


def _parser():
    parser = argparse.ArgumentParser(prog="python3 -m aoctomap.sweep", description=__doc__.split("\n\n")[0])
    commands = parser.add_subparsers(dest="command", required=True)
    experiment = commands.add_parser("experiment", help="the paper's planning experiment on Perlin maps")
    experiment.add_argument("--maps", type=_positive_int, required=True, help="number of maps")
    experiment.add_argument("--seed0", type=int, default=0, help="seed of the first map")
    experiment.add_argument("--cells", type=_parse_cells, default=[2.6, 2.8, 3.0, 3.2, 3.4], help="base cell sizes (m)")
    experiment.add_argument("--radius", type=float, default=0.2, help="robot radius the paths are checked with (m)")
    experiment.add_argument("--scheduler", required=True, help="'local', or the address of a running scheduler")
    experiment.add_argument("--workers", type=_positive_int, default=2, help="worker processes of a local cluster")
    experiment.add_argument("--shard", type=_positive_int, help="maps per task (default: guided, 25 maps down to 1)")
    experiment.add_argument("--csv", required=True, help="where to write the rows")
    experiment.add_argument("--quiet", action="store_true", help="no progress bar")
    return parser


def main(argv=None):
    args = _parser().parse_args(argv)
    if args.seed0 < 0:
        _parser().error("--seed0 must be >= 0")
    if not (args.radius >= 0) or not math.isfinite(args.radius):
        _parser().error("--radius must be finite and >= 0")
    from distributed import Client, LocalCluster

    cluster = None
    if args.scheduler == "local":
        import dask

        # No MALLOC_TRIM_THRESHOLD_ for our own workers (see _undo_nanny_malloc_trim).
        environ = dict(dask.config.get("distributed.nanny.pre-spawn-environ", {}))
        environ.pop("MALLOC_TRIM_THRESHOLD_", None)
        dask.config.set({"distributed.nanny.pre-spawn-environ": environ})
        # Fewer wake-ups of the parts that do not compute (event-loop ticks, the system and memory
        # monitors, the workers' statistical profiler every 10 ms): on a 2-core machine they take
        # from the two workers' compute (0.08 of a core on an idle cluster, 0.02 after).
        dask.config.set({"distributed.admin.tick.interval": "500ms", "distributed.admin.system-monitor.interval": "2s",
                         "distributed.worker.memory.monitor-interval": "1s", "distributed.worker.profile.enabled": False})
        cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    else:
        client = Client(args.scheduler)
    try:
        workers = max(1, len(client.scheduler_info()["workers"]))
        # Import the module on every worker before the clock starts (part of the cluster's start-up).
        client.run(_import_aoctomap)
        seeds = list(range(args.seed0, args.seed0 + args.maps))
        started = time.monotonic()
        text = run_experiment(client, seeds, args.cells, args.radius, args.shard, progress=not args.quiet)
        seconds = time.monotonic() - started
        with open(args.csv, "w") as out:
            out.write(text)
        print(json.dumps({"maps": args.maps, "workers": workers, "shard": args.shard or "guided",
                          "seconds": round(seconds, 3), "maps_per_second": round(args.maps / seconds, 3),
                          "csv": args.csv}))
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
