"""WorkerPool and start_ray: where parallel jobs run and at what priority."""

import os
import subprocess
import sys

import pytest

from symco_sumo.errors import ConfigError
from symco_sumo.parallel import WorkerPool


def _square(x):
    return x * x


def test_pool_returns_results_in_job_order_here_and_in_processes():
    jobs = [(i,) for i in range(5)]
    with WorkerPool(1) as here, WorkerPool(2) as spawned:
        assert here.in_process and not spawned.in_process
        assert here.map(_square, jobs) == spawned.map(_square, jobs) == [0, 1, 4, 9, 16]


@pytest.mark.parametrize("bad", [0, -1, 1.5, True, "2"])
def test_pool_rejects_a_bad_worker_count(bad):
    with pytest.raises(ConfigError, match="workers"):
        WorkerPool(bad)


def test_local_ray_workers_keep_the_drivers_niceness():
    """Ray's default runs task workers at nice 15, which starves a trial beside any busy
    process; a local Ray started by symco keeps the driver's priority."""
    pytest.importorskip("ray")
    code = (
        "import os\n"
        "from symco_sumo.parallel import start_ray\n"
        "ray = start_ray('local')\n"
        "nice = ray.get(ray.remote(num_cpus=1)(lambda: os.nice(0)).remote())\n"
        "print(os.nice(0), nice); ray.shutdown()\n"
    )
    env = {k: v for k, v in os.environ.items() if k != "RAY_worker_niceness"}
    r = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=240, env=env
    )
    assert r.returncode == 0, r.stderr
    driver, worker = r.stdout.split()[-2:]
    assert worker == driver, r.stdout
