"""drogue.load_case and overrides: values in case units, errors naming the key and value."""
import pytest

import drogue
from conftest import SAMPLE, SAMPLE_DECK


def test_load_toml_and_deck_alike():
    toml = drogue.load_case(SAMPLE)
    deck = drogue.load_case(SAMPLE_DECK, case=1)
    assert toml.units == deck.units == "english"
    assert toml.has_decelerator
    assert toml.value("forebody.WT") == deck.value("forebody.WT")


def test_override_returns_a_new_case_in_case_units():
    base = drogue.load_case(SAMPLE)
    heavier = base.override({"forebody.WT": 170000, "scale.decelerator.CCAP": 1.1})
    assert heavier.value("forebody.WT") == 170000  # lbf in, lbf out
    assert base.value("forebody.WT") != 170000     # the base is untouched
    assert heavier.with_overrides({}).value("forebody.WT") == 170000


def test_bad_case_path_raises_input_error_naming_the_file():
    with pytest.raises(drogue.InputError, match="no_such_case.toml"):
        drogue.load_case("no_such_case.toml")


def test_stacked_deck_index_out_of_range():
    with pytest.raises(drogue.InputError, match="case 7 requested"):
        drogue.load_case(SAMPLE_DECK, case=7)


def test_bad_override_value_names_key_and_value():
    base = drogue.load_case(SAMPLE)
    with pytest.raises(drogue.InputError, match=r"forebody\.WT = -5"):
        base.override({"forebody.WT": -5})
    assert issubclass(drogue.InputError, ValueError)


def test_unknown_override_key_names_the_key():
    with pytest.raises(drogue.InputError, match=r"forebody\.NOPE"):
        drogue.load_case(SAMPLE).override({"forebody.NOPE": 1.0})
