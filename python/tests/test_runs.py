"""drogue.run, compare, linearize against the engine's own outputs."""
import numpy as np
import pytest

import drogue


def test_run_quaternion_dataframe_has_1974_columns_and_units(fast_case):
    df = drogue.run(fast_case, model="quaternion")
    assert list(df.columns[:4]) == ["T", "X", "XD", "XDD"]
    assert "TENS" in df and "THEE" in df and "Q0" in df
    assert df.attrs["units"]["TENS"] == "lbf"
    assert df.attrs["units"]["THEE"] == "deg"
    assert df["T"].iloc[-1] == pytest.approx(0.6, abs=0.02)
    assert df["TENS"].max() > 0  # line stretch and the snatch are inside 0.6 s
    assert df.attrs["summary"]["end"] == "time"


def test_run_legacy_numpy_and_both(fast_case):
    arrays = drogue.run(fast_case, model="legacy", as_numpy=True)
    assert isinstance(arrays["TENS"], np.ndarray)
    both = drogue.run(fast_case, model="both")
    assert set(both) == {"legacy", "quaternion"}
    np.testing.assert_array_equal(both["legacy"]["TENS"].to_numpy(), arrays["TENS"])


def test_run_dopri5_differs_from_rk4_but_little(fast_case):
    rk4 = drogue.run(fast_case, model="quaternion")
    dp = drogue.run(fast_case, model="quaternion", integrator="dopri5", rtol=1e-9, atol=1e-9)
    assert dp.attrs["summary"]["integrator"] == "DP5(4)"
    assert len(dp) == len(rk4)
    peak_rk4, peak_dp = rk4["TENS"].max(), dp["TENS"].max()
    assert peak_rk4 != peak_dp
    assert peak_dp == pytest.approx(peak_rk4, rel=0.05)


def test_run_bad_option_raises_input_error(fast_case):
    with pytest.raises(drogue.InputError, match="integrator 'euler'"):
        drogue.run(fast_case, integrator="euler")
    with pytest.raises(drogue.InputError, match="model 'lagrange'"):
        drogue.run(fast_case, model="lagrange")


def test_compare_report_and_differences(fast_case):
    report, diffs = drogue.compare(fast_case, rtol=1e-8, atol=1e-8)
    assert isinstance(report, dict) and report
    assert "T[s]" in diffs.columns and len(diffs) > 10
    assert any(c.startswith("attitude[") for c in diffs.columns)
    assert diffs["T[s]"].iloc[-1] == pytest.approx(0.6, abs=0.02)


def test_compare_bad_threshold_names_it(fast_case):
    with pytest.raises(drogue.InputError, match="wobble"):
        drogue.compare(fast_case, thresholds={"wobble": 1.0})


def test_linearize_jacobian_and_modes(fast_case):
    jac, modes = drogue.linearize(fast_case, at=0.5)
    assert jac.shape == (24, 24)
    assert np.all(np.isfinite(jac))
    assert modes["oscillatory"].any()
    assert modes.attrs["t"] <= 0.5


def test_linearize_outside_the_case_is_an_input_error(fast_case):
    with pytest.raises(drogue.InputError, match=r"--at 9"):
        drogue.linearize(fast_case, at=9.0)


def test_linearize_at_nan_names_the_keyword(fast_case):
    # core/app/linearize_request.h: the check `drogue linearize --at nan` gets, in Python's words.
    with pytest.raises(drogue.InputError, match=r"^at nan: must be a finite number"):
        drogue.linearize(fast_case, at=float("nan"))


def test_run_euler_branch_and_decelerator_damping_options(fast_case):
    # The sample's drogue starts at THEPE = 275 deg: the continuous branch keeps the case's
    # angle, the principal one reads the same axis as -85 deg.
    continuous = drogue.run(fast_case, model="quaternion")
    principal = drogue.run(fast_case, model="quaternion", euler="principal")
    assert continuous["THEPE"].iloc[0] == pytest.approx(275.0, abs=1e-9)
    assert principal["THEPE"].iloc[0] == pytest.approx(-85.0, abs=1e-9)
    # The listing's damping law differs from the roll-invariant default once the drogue
    # pitches against the tether (TENS first differs at 0.48 s on the sample).
    listing = drogue.run(fast_case, model="quaternion", decelerator_damping="listing")
    assert not np.array_equal(listing["TENS"].to_numpy(), continuous["TENS"].to_numpy())
    np.testing.assert_array_equal(listing["TENS"].to_numpy()[:40],
                                  continuous["TENS"].to_numpy()[:40])
    with pytest.raises(drogue.InputError, match="euler 'nearest'"):
        drogue.run(fast_case, euler="nearest")
    with pytest.raises(drogue.InputError, match="decelerator damping 'viscous'"):
        drogue.run(fast_case, decelerator_damping="viscous")


def test_run_added_mass_terms_option(fast_case):
    # The listing's forms are the default; the complete ones change the quaternion run (the
    # coupling block acts as soon as the drogue pitches with lateral added mass).
    listing = drogue.run(fast_case, model="quaternion")
    same = drogue.run(fast_case, model="quaternion", added_mass_terms="listing")
    complete = drogue.run(fast_case, model="quaternion", added_mass_terms="complete",
                          apparent_mass_rates="kirchhoff")
    np.testing.assert_array_equal(same["TENS"].to_numpy(), listing["TENS"].to_numpy())
    assert not np.array_equal(complete["TENS"].to_numpy(), listing["TENS"].to_numpy())
    with pytest.raises(drogue.InputError, match="'viscous' is none of"):
        drogue.run(fast_case, added_mass_terms="coupling,viscous")
