"""The Dask sweep: the same rows as `aoctomap experiment perlin`, also when a worker dies mid-sweep."""

import csv
import io
import os
import signal
import subprocess
import sys
import threading
import time

import pytest

import aoctomap
from aoctomap import sweep
from conftest import BIN_DIR

distributed = pytest.importorskip("distributed")

TIME_COLUMNS = ("time_ms", "grid_ms")


def without_times(text):
    rows = list(csv.DictReader(io.StringIO(text)))
    for row in rows:
        for column in TIME_COLUMNS:
            del row[column]
    return rows


def cli_csv(tmp_path, maps, seed0, cells):
    out = tmp_path / "cli.csv"
    subprocess.run([str(BIN_DIR / "aoctomap"), "experiment", "perlin", "--maps", str(maps), "--seed0", str(seed0),
                    "--cells", cells, "--threads", "2", "--csv", str(out)], check=True, capture_output=True)
    return out.read_text()


@pytest.fixture(scope="module")
def cluster():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as c:
        with distributed.Client(c) as client:
            yield c, client


def test_sweep_cli_on_a_local_cluster_equals_the_experiment(tmp_path):
    out = tmp_path / "sweep.csv"
    result = subprocess.run([sys.executable, "-m", "aoctomap.sweep", "experiment", "--maps", "4", "--seed0", "10",
                             "--cells", "3.0", "--scheduler", "local", "--workers", "2", "--csv", str(out)],
                            capture_output=True, text=True, env=dict(os.environ))
    assert result.returncode == 0, result.stderr
    assert "maps 4/4" in result.stderr
    assert without_times(out.read_text()) == without_times(cli_csv(tmp_path, 4, 10, "3.0"))
    header = out.read_text().splitlines()[0]
    assert header == aoctomap.EXPERIMENT_CSV_HEADER


def test_a_killed_worker_is_replaced_and_its_task_rerun(cluster, tmp_path):
    c, client = cluster
    workers = client.run(os.getpid)  # address -> pid
    assert len(workers) == 2
    victim, pid = next(iter(workers.items()))
    killed = []

    def kill_a_busy_worker():
        # Once the victim is running a task, kill its process outright (as an OOM killer would).
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline and not client.processing().get(victim):
            time.sleep(0.05)
        time.sleep(0.2)
        os.kill(pid, signal.SIGKILL)
        killed.append(pid)

    killer = threading.Thread(target=kill_a_busy_worker)
    killer.start()
    text = sweep.run_experiment(client, list(range(20, 26)), [3.0], 0.2, shard=1, progress=False)
    killer.join()
    assert killed
    assert without_times(text) == without_times(cli_csv(tmp_path, 6, 20, "3.0"))
    # The nanny started a new worker process in the dead one's place.
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline and pid in client.run(os.getpid).values():
        time.sleep(0.2)
    assert pid not in client.run(os.getpid).values()


def test_guided_shards_cover_the_seeds_in_order():
    for maps, workers in ((1, 1), (7, 2), (1000, 2), (333, 5)):
        seeds = list(range(100, 100 + maps))
        shards = sweep.guided_shards(seeds, workers)
        assert [s for shard in shards for s in shard] == seeds
        sizes = [len(shard) for shard in shards]
        assert sizes == sorted(sizes, reverse=True) and sizes[-1] == 1 and max(sizes) <= 25


def test_bad_arguments_exit_2(tmp_path):
    for args in (["--maps", "0"], ["--maps", "2", "--cells", "3,x"], ["--maps", "2", "--radius", "-1"]):
        result = subprocess.run([sys.executable, "-m", "aoctomap.sweep", "experiment", *args, "--scheduler", "local",
                                 "--csv", str(tmp_path / "x.csv")], capture_output=True, text=True)
        assert result.returncode == 2 and "error" in result.stderr, args
