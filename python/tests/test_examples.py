"""The notebook python/examples/sequence_loads.py, run as a script with the Agg backend into
a temporary folder: every cell runs and writes its figure."""
import os
import subprocess
import sys

import pytest

from conftest import REPO

pytest.importorskip("matplotlib")


def test_sequence_loads_notebook_runs(tmp_path):
    script = os.path.join(REPO, "python", "examples", "sequence_loads.py")
    env = dict(os.environ, MPLBACKEND="Agg")
    done = subprocess.run([sys.executable, script, str(tmp_path)], capture_output=True,
                          text=True, env=env, cwd=tmp_path, timeout=240)
    assert done.returncode == 0, done.stderr
    for name in ("sample_tension.png", "srb_tensions.png", "dispersion_histogram.png"):
        assert (tmp_path / name).stat().st_size > 10_000, name  # a drawn figure, not empty
    assert "drogue_deploy" in done.stdout and "P99 bound at 90 % confidence" in done.stdout
