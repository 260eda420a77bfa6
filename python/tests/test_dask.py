"""A sweep on a 2-process Dask LocalCluster, bit-identical to the in-process sweep."""
import os
import subprocess
import sys

import pandas as pd
import pytest

import drogue
from conftest import FAST_SWEEP

distributed = pytest.importorskip("distributed")


@pytest.fixture(scope="module")
def client():
    # Worker processes forked rather than spawned (Dask's default): they inherit the imported
    # modules instead of importing distributed afresh, which halves the cluster's start-up
    # (~3 s instead of ~6 s on a loaded 2-core machine). Still 2 separate processes.
    import dask
    with dask.config.set({"distributed.worker.multiprocessing-method": "fork"}):
        cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                           dashboard_address=":0")
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def test_dask_sweep_is_bit_identical_to_in_process(client, tmp_path):
    local, local_summary, local_envelopes = drogue.sweep(FAST_SWEEP, threads=1)
    assert len(local) >= 200
    remote, remote_summary, remote_envelopes = drogue.dask_sweep(
        FAST_SWEEP, client, chunk_size=37, output_dir=str(tmp_path))
    pd.testing.assert_frame_equal(remote, local, check_exact=True)
    pd.testing.assert_frame_equal(remote_envelopes, local_envelopes, check_exact=True)
    assert remote_summary == local_summary
    assert remote.attrs["summary_text"] == local.attrs["summary_text"]
    # Two separate worker processes.
    assert len(client.nthreads()) == 2
    assert len({pid for pid in client.run(os.getpid).values()}) == 2
    assert (tmp_path / "samples.csv").exists()


def test_dask_sweep_command_line(client, tmp_path):
    address = client.scheduler.address
    out = tmp_path / "cli"
    r = subprocess.run([sys.executable, "-m", "drogue.dask_sweep", FAST_SWEEP, "--scheduler",
                        address, "-o", str(out), "-q", "--chunk-size", "120"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    local, _, _ = drogue.sweep(FAST_SWEEP)
    gathered = pd.read_csv(out / "samples.csv", float_precision="round_trip",
                           keep_default_na=False, na_values=[""])
    gathered["error"] = gathered["error"].fillna("").astype(str)
    pd.testing.assert_frame_equal(gathered, local, check_exact=True)
