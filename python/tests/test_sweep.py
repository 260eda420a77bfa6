"""drogue.sweep (the C++ engine in-process), index ranges, chunk pickling, the CLI's files."""
import os
import pickle
import subprocess

import pandas as pd
import pytest

import drogue
from conftest import FAST_SWEEP, REPO


@pytest.fixture(scope="module")
def whole():
    return drogue.sweep(FAST_SWEEP, threads=2)


def test_sweep_samples_and_summary(whole):
    samples, summary = whole
    assert len(samples) == 240
    assert list(samples["index"]) == list(range(240))
    assert (samples["status"] == "ok").all()
    assert "quaternion.peak_TENS" in samples and "inflation.TR0" in samples
    assert summary["samples"] == 240 and summary["failed"] == 0
    assert summary["metrics"]["quaternion.peak_TENS"]["unit"] == "lbf"
    assert summary["metrics"]["quaternion.peak_TENS"]["max"] == samples["quaternion.peak_TENS"].max()


def test_a_range_is_the_same_samples(whole):
    samples, _ = whole
    part, part_summary = drogue.sweep(FAST_SWEEP, indices=range(100, 130))
    assert list(part["index"]) == list(range(100, 130))
    assert part_summary["samples"] == 30
    expected = samples.iloc[100:130].reset_index(drop=True)
    pd.testing.assert_frame_equal(part, expected, check_exact=True)


def test_chunks_pickle_bit_exactly():
    chunk = drogue.sweep_chunks(FAST_SWEEP, "both", 3, 6)
    back = pickle.loads(pickle.dumps(chunk))
    assert back.first == 3 and len(back) == 3
    assert back.state() == chunk.state()


def test_same_files_as_the_cli(whole, tmp_path):
    drogue.sweep(FAST_SWEEP, threads=2, output_dir=str(tmp_path / "py"))
    cli = os.path.join(REPO, "build", "tools", "drogue", "drogue")
    cli = os.environ.get("DROGUE_CLI", cli)
    subprocess.run([cli, "sweep", FAST_SWEEP, "-o", str(tmp_path / "cli"), "--threads", "2",
                    "-q", "--progress", "never"], check=True)
    for name in ("samples.csv", "summary.json", "summary.txt"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()


def test_bad_spec_and_bad_range():
    with pytest.raises(drogue.InputError, match="no_such_spec.toml"):
        drogue.sweep("no_such_spec.toml")
    with pytest.raises(drogue.InputError, match=r"samples \[200, 300\)"):
        drogue.sweep(FAST_SWEEP, indices=(200, 300))
    with pytest.raises(drogue.InputError, match="model 'all'"):
        drogue.sweep(FAST_SWEEP, model="all", indices=(0, 1))
