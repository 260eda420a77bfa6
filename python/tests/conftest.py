import os

import pytest

REPO = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
SAMPLE = os.path.join(REPO, "data", "sample", "sample_54ft_drogue.toml")
SAMPLE_DECK = os.path.join(REPO, "data", "sample", "sample_54ft_drogue.deck")
FAST_SWEEP = os.path.join(REPO, "python", "tests", "data", "fast_sweep.toml")


@pytest.fixture(scope="session")
def fast_case():
    """The sample to 0.6 s: past line stretch and the first snatch, ~0.02 s a run."""
    import drogue
    return drogue.load_case(SAMPLE).override({"control.TTT": 0.6})
