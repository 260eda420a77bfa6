"""The Python API refuses what the command line refuses (issue 24): the same checks of the
run options (core/app/run_request.h), the case relations after overrides, and a TypeError
naming the argument for a wrong type."""
import math
import os
import subprocess

import pytest

import drogue
from conftest import REPO, SAMPLE

CLI = os.environ.get("DROGUE_CLI", os.path.join(REPO, "build", "tools", "drogue", "drogue"))


@pytest.mark.parametrize("integrator", ["rk4", "dopri5"])
@pytest.mark.parametrize("option,value", [("rtol", -1e-8), ("atol", -1e-8), ("rtol", 0.0),
                                          ("atol", math.inf), ("rtol", math.nan)])
def test_run_refuses_a_tolerance_the_cli_refuses(fast_case, integrator, option, value):
    # Today's code ran these (DP5(4) with rtol < 0 returned TENS 21 % off as a success).
    with pytest.raises(drogue.InputError, match=rf"^{option} = .*: must be a positive finite"):
        drogue.run(fast_case, model="quaternion", integrator=integrator, **{option: value})


def test_run_refuses_a_negative_dt1_as_the_cli_does(fast_case):
    with pytest.raises(drogue.InputError, match=r"^dt1 = -0.001: must be a positive finite"):
        drogue.run(fast_case, model="legacy", dt1=-0.001)
    cli = subprocess.run([CLI, "run", SAMPLE, "--dt1", "-0.001"], capture_output=True, text=True)
    assert cli.returncode == 2 and "--dt1" in cli.stderr, cli.stderr


def test_compare_refuses_what_drogue_compare_refuses(fast_case):
    with pytest.raises(drogue.InputError, match=r"^error_factor = 1: must be a finite number above 1"):
        drogue.compare(fast_case, error_factor=1.0)
    with pytest.raises(drogue.InputError, match=r"^dt1 = -1: must be a positive finite"):
        drogue.compare(fast_case, dt1=-1.0)


def test_override_ttt_not_after_to_is_refused_as_the_case_reader_does(fast_case):
    # Today's code returned a one-row "successful" run; the readers refuse such a case file.
    t0 = fast_case.value("control.TO")
    with pytest.raises(drogue.InputError, match=r"^TTT = .* must be greater than TO = "):
        fast_case.override({"control.TTT": t0})
    with pytest.raises(drogue.InputError, match=r"^TTT = .* must be greater than TO = "):
        fast_case.override({"control.TTT": t0 - 0.1})


def test_override_wrong_types_raise_type_error_naming_the_key(fast_case):
    with pytest.raises(TypeError, match=r"overrides\['control.TTT'\]: '0.6' is not a number"):
        fast_case.override({"control.TTT": "0.6"})
    with pytest.raises(TypeError, match=r"overrides\['control.TTT'\]: True is not a number"):
        fast_case.override({"control.TTT": True})
    with pytest.raises(TypeError, match=r"overrides: key 7 is not a str"):
        fast_case.override({7: 0.6})


def test_override_takes_numpy_numbers(fast_case):
    np = pytest.importorskip("numpy")
    assert fast_case.override({"control.TTT": np.float64(0.5)}).value("control.TTT") == 0.5
    assert fast_case.override({"control.TTT": np.int64(1)}).value("control.TTT") == 1.0


@pytest.mark.parametrize("kwargs,name", [
    ({"rtol": "1e-8"}, "rtol"), ({"atol": None}, "atol"), ({"dt1": "0.01"}, "dt1"),
    ({"model": 1}, "model"), ({"integrator": None}, "integrator"),
    ({"double_trig": 1}, "double_trig"), ({"euler": 0}, "euler"),
    ({"added_mass_terms": ["complete"]}, "added_mass_terms"),
])
def test_run_wrong_types_raise_type_error_naming_the_argument(fast_case, kwargs, name):
    with pytest.raises(TypeError, match=rf"^{name}: expected"):
        drogue.run(fast_case, **kwargs)


def test_wrong_case_types_raise_type_error_naming_the_argument(fast_case):
    with pytest.raises(TypeError, match=r"^case: expected a drogue.Case"):
        drogue.run(42)
    with pytest.raises(TypeError, match=r"^case: expected a drogue.Case"):
        drogue.compare("not a case")
    with pytest.raises(TypeError, match=r"^path: expected a path"):
        drogue.load_case(3)
    with pytest.raises(TypeError, match=r"^case: expected an int"):
        drogue.load_case(SAMPLE, case="1")
    with pytest.raises(TypeError, match=r"^at: expected a number"):
        drogue.linearize(fast_case, at="0.5")


@pytest.mark.parametrize("kwargs,name", [({"threads": "2"}, "threads"), ({"model": None}, "model"),
                                         ({"keep": 1.5}, "keep"), ({"envelopes": "no"}, "envelopes")])
def test_sweep_wrong_types_raise_type_error_naming_the_argument(kwargs, name):
    from conftest import FAST_SWEEP
    with pytest.raises(TypeError, match=rf"^{name}: expected"):
        drogue.sweep(FAST_SWEEP, **kwargs)
