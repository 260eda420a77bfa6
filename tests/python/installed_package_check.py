"""Run by pip_install_test.sh with the interpreter of a fresh virtual environment that
`pip install .` installed drogue into, from a folder outside the repository and with no
PYTHONPATH: the documented functions of the installed package, a pair case and a sequence
case, and its version against CMakeLists.txt's.

Usage: ENV/bin/python installed_package_check.py REPO EXPECTED_VERSION ENV"""

import os
import sys

repo, expected_version, env = sys.argv[1:4]
assert "PYTHONPATH" not in os.environ, "the check must run without PYTHONPATH"

import drogue  # noqa: E402

here = os.path.realpath(drogue.__file__)
assert here.startswith(os.path.realpath(env) + os.sep), f"drogue imported from {here}, not {env}"
assert drogue.__version__ == expected_version, (drogue.__version__, expected_version)

# The 1974 sample (its deck, as the report gives it) to 0.6 s in both formulations.
case = drogue.load_case(os.path.join(repo, "data", "sample", "sample_54ft_drogue.deck"))
fast = case.override({"control.TTT": 0.6})
both = drogue.run(fast, model="both")
for model, df in both.items():
    assert df.attrs["summary"]["end"] != "error", (model, df.attrs["summary"])
    assert df["T"].iloc[-1] > 0.59, (model, df["T"].iloc[-1])
report, differences = drogue.compare(fast)
assert "divergence" in report or report, report
jacobian, modes = drogue.linearize(fast, at=0.5)
assert jacobian.shape[0] == jacobian.shape[1] and len(modes) > 0

# A sequence case: the SRB example's rows and events.
seq = drogue.run(os.path.join(repo, "data", "sequences", "srb_recovery.toml"))
assert seq.attrs["summary"]["end"] != "error", seq.attrs["summary"]
assert list(seq.columns[:2]) == ["t", "event"], list(seq.columns[:3])
assert len(seq.attrs["events"]) > 0 and len(seq) > 100, (len(seq.attrs["events"]), len(seq))

# A small sweep in-process (the Python tests' spec, 240 samples of ~0.02 s).
samples, summary, envelopes = drogue.sweep(
    os.path.join(repo, "python", "tests", "data", "fast_sweep.toml"), threads=2)
assert summary["samples"] == len(samples) == 240 and envelopes is not None

# Errors: the engine's InputError, a ValueError.
try:
    drogue.run(fast, rtol=-1.0)
except drogue.InputError as e:
    assert "rtol" in str(e), e
else:
    raise AssertionError("rtol = -1 ran")
print(f"installed drogue {drogue.__version__} at {os.path.dirname(here)}: pair, sequence, "
      f"compare, linearize and sweep run")
