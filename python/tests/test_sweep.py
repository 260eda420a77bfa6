"""drogue.sweep (the C++ engine in-process), index ranges, chunk pickling, the CLI's files,
envelopes, sensitivities and kept trajectories."""
import os
import pickle
import subprocess

import pandas as pd
import pytest

import drogue
from conftest import FAST_SWEEP, REPO


# psi, phi unwrapped about two different means: a few units of the last place of angles up
# to 360 deg, far below the 10-digit precision any report reads.
CIRCULAR_UNWRAP_RTOL = 1e-13


@pytest.fixture(scope="module")
def whole():
    return drogue.sweep(FAST_SWEEP, threads=2)


def test_sweep_samples_and_summary(whole):
    samples, summary, _ = whole
    assert len(samples) == 240
    assert list(samples["index"]) == list(range(240))
    assert (samples["status"] == "ok").all()
    assert "quaternion.peak_TENS" in samples and "inflation.TR0" in samples
    assert summary["samples"] == 240 and summary["failed"] == 0
    assert summary["metrics"]["quaternion.peak_TENS"]["unit"] == "lbf"
    assert summary["metrics"]["quaternion.peak_TENS"]["max"] == samples["quaternion.peak_TENS"].max()


def test_envelopes(whole):
    samples, _, envelopes = whole
    assert list(envelopes.columns[:6]) == ["T", "n", "TENS_min", "TENS_P50", "TENS_P99", "TENS_max"]
    assert envelopes["T"].iloc[0] == 0 and envelopes["T"].iloc[-1] == pytest.approx(0.6)
    assert (envelopes["n"] == len(samples)).all()
    assert (envelopes["TENS_min"] <= envelopes["TENS_max"]).all()
    # Over the run, the largest tension any sample reached is the largest peak_TENS.
    assert envelopes["TENS_max"].max() == samples["quaternion.peak_TENS"].max()
    assert drogue.sweep(FAST_SWEEP, indices=(0, 3), envelopes=False).envelopes is None


def test_a_range_is_the_same_samples(whole):
    samples, _, _ = whole
    part, part_summary, _ = drogue.sweep(FAST_SWEEP, indices=range(100, 130))
    assert list(part["index"]) == list(range(100, 130))
    assert part_summary["samples"] == 30
    expected = samples.iloc[100:130].reset_index(drop=True)
    # The runs are the same; the outputs unwrap psi and phi about the reported samples'
    # circular mean (core/sweep/sweep_report.h), which differs between the part and the
    # whole, so those agree to the rounding of mu + (v - mu), not bit for bit.
    circular = [c for c in samples if c.split(".")[-1].startswith(("PSIE_", "PHIE_"))]
    assert circular
    pd.testing.assert_frame_equal(part.drop(columns=circular), expected.drop(columns=circular),
                                  check_exact=True)
    pd.testing.assert_frame_equal(part[circular], expected[circular], check_exact=False,
                                  rtol=CIRCULAR_UNWRAP_RTOL)


def test_chunks_pickle_bit_exactly():
    chunk = drogue.sweep_chunks(FAST_SWEEP, "both", 3, 6)
    back = pickle.loads(pickle.dumps(chunk))
    assert back.first == 3 and len(back) == 3
    assert back.state() == chunk.state()
    # The divergence metrics and the envelope traces travel too.
    assert "compare.div_tension" in drogue.sweep_frames(FAST_SWEEP, "both", [back]).samples
    assert drogue.sweep_frames(FAST_SWEEP, "both", [back]).envelopes.equals(
        drogue.sweep_frames(FAST_SWEEP, "both", [chunk]).envelopes)


def test_same_files_as_the_cli(whole, tmp_path):
    drogue.sweep(FAST_SWEEP, threads=2, output_dir=str(tmp_path / "py"))
    cli = os.path.join(REPO, "build", "tools", "drogue", "drogue")
    cli = os.environ.get("DROGUE_CLI", cli)
    subprocess.run([cli, "sweep", FAST_SWEEP, "-o", str(tmp_path / "cli"), "--threads", "2",
                    "-q", "--progress", "never", "--no-plots"], check=True)
    for name in ("samples.csv", "summary.json", "summary.txt", "envelopes.csv"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()


def test_sensitivities_and_kept_trajectories(tmp_path):
    args = [FAST_SWEEP, "-o", str(tmp_path / "cli"), "-q", "--progress", "never", "--no-plots",
            "--sensitivities", "--keep", "2", "--keep-index", "5"]
    cli = os.environ.get("DROGUE_CLI", os.path.join(REPO, "build", "tools", "drogue", "drogue"))
    subprocess.run([cli, "sweep"] + args, check=True)
    _, summary, _ = drogue.sweep(FAST_SWEEP, threads=2, output_dir=str(tmp_path / "py"),
                                 sensitivities=True, keep=2, keep_index=[5])
    kept = sorted(os.path.basename(p) for p in summary["kept"])
    assert "sample_5_quaternion.csv" in kept and len(kept) >= 2  # 5 may be among the top 2
    files = sorted(os.listdir(tmp_path / "py" / "trajectories"))
    assert files == sorted(os.listdir(tmp_path / "cli" / "trajectories"))
    assert set(kept) <= set(files)
    assert "sensitivities" in (tmp_path / "py" / "summary.json").read_text()
    for name in ["summary.json", "summary.txt"] + [os.path.join("trajectories", f) for f in files]:
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    with pytest.raises(drogue.InputError, match="keep -1"):
        drogue.sweep(FAST_SWEEP, indices=(0, 2), keep=-1)


def test_sensitivities_at_all_samples(tmp_path):
    # --sensitivities all-samples from Python: summary.txt and summary.json byte-identical to
    # the CLI's (2 threads there, 1 here), the importance per metric beside rho.
    cli = os.environ.get("DROGUE_CLI", os.path.join(REPO, "build", "tools", "drogue", "drogue"))
    subprocess.run([cli, "sweep", FAST_SWEEP, "-o", str(tmp_path / "cli"), "-q", "--progress",
                    "never", "--no-plots", "--sensitivities", "all-samples", "--threads", "2"],
                   check=True)
    _, summary, _ = drogue.sweep(FAST_SWEEP, output_dir=str(tmp_path / "py"),
                                 sensitivities="all-samples")
    for name in ["summary.json", "summary.txt"]:
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    tens = summary["sample_sensitivities"]["metrics"]["peak_TENS"]
    assert abs(sum(d["importance"] for d in tens["d_d"].values()) - 1.0) < 1e-12
    with pytest.raises(drogue.InputError, match="all-samples': only for the whole sweep"):
        drogue.sweep(FAST_SWEEP, indices=(0, 2), sensitivities="all-samples")
    with pytest.raises(drogue.InputError, match="only for the whole sweep"):
        drogue.sweep(FAST_SWEEP, indices=(0, 2), keep=1, output_dir=str(tmp_path / "part"))
    with pytest.raises(drogue.InputError, match="sensitivities 'every': expected False, True or "
                                                "'all-samples'"):
        drogue.sweep(FAST_SWEEP, sensitivities="every")


def test_bad_spec_and_bad_range():
    with pytest.raises(drogue.InputError, match="no_such_spec.toml"):
        drogue.sweep("no_such_spec.toml")
    with pytest.raises(drogue.InputError, match=r"samples \[200, 300\)"):
        drogue.sweep(FAST_SWEEP, indices=(200, 300))
    with pytest.raises(drogue.InputError, match="model 'all'"):
        drogue.sweep(FAST_SWEEP, model="all", indices=(0, 1))


def test_too_many_threads_is_refused_not_an_abort():
    # Issue 24: 1000 threads' stacks could not all be created; std::thread threw and the
    # interpreter aborted. The thread count is capped (InputError naming it).
    with pytest.raises(drogue.InputError, match="threads 1000"):
        drogue.sweep(FAST_SWEEP, threads=1000, indices=(0, 2))


def _wilks_order(n, p, confidence):
    """The largest r with P(Bin(n, 1 - p) >= r) >= confidence, summed exactly (math.comb, in
    rationals), or None: independent of the C++ log-space sum."""
    from fractions import Fraction
    import math
    q = Fraction(1) - Fraction(p)
    tail = Fraction(0)
    best = None
    for r in range(n, 0, -1):  # tail = P(Bin >= r), growing as r falls
        tail += math.comb(n, r) * q**r * (1 - q)**(n - r)
        if tail >= Fraction(confidence) and best is None:
            best = r
    return best


def test_design_bound_is_the_order_statistic_the_binomial_picks(whole):
    # 240 samples: no order statistic bounds P99.865 (1 - 0.99865^240 = 0.28 < 0.9); P99 at
    # 90 % is the r-th largest for the exact r; at 95 % P99 needs 299 samples, so P95's bound.
    samples, summary, _ = whole
    stats = summary["metrics"]["quaternion.peak_TENS"]
    values = sorted(samples.loc[samples["status"] == "ok", "quaternion.peak_TENS"], reverse=True)
    n = len(values)
    assert n == stats["count"] == 240
    assert _wilks_order(n, "0.99865", "0.9") is None
    value, percentile = drogue.design_bound(stats, "90%")
    r = _wilks_order(n, "0.99", "0.9")
    assert (percentile, value) == ("P99", values[r - 1])
    assert _wilks_order(n, "0.99", "0.95") is None
    value, percentile = drogue.design_bound(stats, "95%")
    assert (percentile, value) == ("P95", values[_wilks_order(n, "0.95", "0.95") - 1])


SEQUENCE_SWEEP = os.path.join(REPO, "data", "sweeps", "sequence_release_dispersion.toml")


def test_a_sequence_sweep_is_the_cli_s(tmp_path):
    # Issue 21: a sequence spec from Python, by the command line's stages (core/app): the same
    # bytes, envelopes of every link, kept trajectories, central-difference sensitivities.
    cli = os.environ.get("DROGUE_CLI", os.path.join(REPO, "build", "tools", "drogue", "drogue"))
    subprocess.run([cli, "sweep", SEQUENCE_SWEEP, "-o", str(tmp_path / "cli"), "--threads", "2",
                    "-q", "--progress", "never", "--no-plots", "--keep", "1"], check=True)
    samples, summary, envelopes = drogue.sweep(SEQUENCE_SWEEP, threads=2, keep=1,
                                               output_dir=str(tmp_path / "py"))
    assert len(samples) == 24 and summary["model"] == "sequence"
    for name in ("samples.csv", "summary.json", "summary.txt", "envelopes.csv"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    assert list(envelopes.columns[:2]) == ["T", "n"]
    assert "drogue_riser.T_max" in envelopes and "main_riser.T_max" in envelopes
    kept = os.listdir(tmp_path / "py" / "trajectories")
    assert kept == os.listdir(tmp_path / "cli" / "trajectories") and len(kept) == 2  # + .units
    with pytest.raises(drogue.InputError, match="formulation only"):
        drogue.sweep(SEQUENCE_SWEEP, model="legacy")
    with pytest.raises(drogue.InputError, match="runs whole"):
        drogue.sweep(SEQUENCE_SWEEP, indices=(0, 2))


def test_a_sequence_sweep_takes_added_mass_terms(tmp_path):
    # Issue 22: a sequence sweep's canopies take --added-mass-terms as `drogue run` does
    # (density-rate adds m_a*rho_dot/rho to the apparent mass's rate), from the CLI and Python
    # alike; a pair sweep refuses anything but the listing's terms.
    spec = tmp_path / "spec.toml"
    base = os.path.join(REPO, "data", "sequences", "reefed_main_inflation.toml")
    spec.write_text(f'[sweep]\nbase = "{base}"\nsamples = 2\nseed = 1\n'
                    '[sweep.set]\n"bodies.main.apparent_mass_coefficient" = 1.0\n'
                    '[[sweep.parameters]]\nkey = "bodies.main.fill_constant"\n'
                    'distribution = "uniform"\nmin = 5.0\nmax = 7.0\n')
    cli = os.environ.get("DROGUE_CLI", os.path.join(REPO, "build", "tools", "drogue", "drogue"))
    subprocess.run([cli, "sweep", str(spec), "-o", str(tmp_path / "cli"), "-q", "--progress",
                    "never", "--no-plots", "--added-mass-terms", "density-rate"], check=True)
    rate, _, _ = drogue.sweep(str(spec), added_mass_terms="density-rate",
                              output_dir=str(tmp_path / "py"))
    listing, _, _ = drogue.sweep(str(spec))
    for name in ("samples.csv", "summary.json"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    column = "sequence.peak_tension.main_riser"
    assert (rate[column] != listing[column]).all()
    with pytest.raises(drogue.InputError, match="pair sweep runs the listing"):
        drogue.sweep(FAST_SWEEP, added_mass_terms="density-rate")


def test_a_sequence_sweep_takes_resolve_risers(tmp_path):
    # Issue 25: `drogue sweep --resolve-risers` and drogue.sweep(resolve_risers=True) resolve
    # every sample's beaded risers throughout, as `drogue run --resolve-risers` does (with the
    # SRB example's risers reduced when settled the main riser's peak differs by ~1e-6 of
    # itself: a change of the option shows); a pair sweep refuses it.
    spec = tmp_path / "spec.toml"
    base = os.path.join(REPO, "data", "sequences", "srb_recovery.toml")
    spec.write_text(f'[sweep]\nbase = "{base}"\nsamples = 2\nseed = 3\n'
                    '[[sweep.parameters]]\nkey = "events.main_deploy.value"\n'
                    'distribution = "uniform"\nmin = 5900.0\nmax = 6100.0\n')
    cli = os.environ.get("DROGUE_CLI", os.path.join(REPO, "build", "tools", "drogue", "drogue"))
    subprocess.run([cli, "sweep", str(spec), "-o", str(tmp_path / "cli"), "-q", "--progress",
                    "never", "--no-plots", "--no-envelopes", "--resolve-risers"], check=True)
    resolved, _, _ = drogue.sweep(str(spec), resolve_risers=True, envelopes=False,
                                  output_dir=str(tmp_path / "py"))
    reduced, _, _ = drogue.sweep(str(spec), envelopes=False)
    for name in ("samples.csv", "summary.json"):
        assert (tmp_path / "py" / name).read_bytes() == (tmp_path / "cli" / name).read_bytes()
    column = "sequence.peak_tension.main_riser"
    assert (resolved[column] != reduced[column]).all()
    with pytest.raises(drogue.InputError, match="resolve_risers: for a sequence sweep's risers"):
        drogue.sweep(FAST_SWEEP, resolve_risers=True)
