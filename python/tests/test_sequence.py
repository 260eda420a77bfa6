"""A sequence case from Python: drogue.load_case and drogue.run on data/sequences/*.toml
give what `drogue run CASE -o OUT.csv` gives (the same code, core/app/sequence_case_run.h)."""
import os
import subprocess

import pandas as pd
import pytest

import drogue
from conftest import REPO

CLI = os.environ.get("DROGUE_CLI", os.path.join(REPO, "build", "tools", "drogue", "drogue"))
SRB = os.path.join(REPO, "data", "sequences", "srb_recovery.toml")


@pytest.fixture(scope="module")
def srb():
    return drogue.run(SRB)


def test_load_case_of_a_sequence_case(srb):
    seq = drogue.load_case(SRB)
    assert isinstance(seq, drogue.SequenceCase) and seq.path == SRB
    with pytest.raises(drogue.InputError, match="holds one case"):
        drogue.load_case(SRB, case=2)


def test_sequence_rows_are_the_cli_csv_bit_for_bit(srb, tmp_path):
    out = tmp_path / "srb.csv"
    cli = subprocess.run([CLI, "run", SRB, "-o", str(out)], capture_output=True, text=True)
    assert cli.returncode == 0, cli.stderr
    expected = pd.read_csv(out, float_precision="round_trip", keep_default_na=False,
                           na_values=[""], dtype={"event": str})
    expected["event"] = expected["event"].fillna("")
    pd.testing.assert_frame_equal(srb, expected, check_exact=True)
    # The summary `drogue run` prints, and the events in it.
    assert srb.attrs["summary_text"] == cli.stdout
    assert srb.attrs["summary"]["end"] == "t_end" or srb.attrs["summary"]["end"] == "floor altitude"
    for e in srb.attrs["events"]:
        assert e["name"] in cli.stdout and e["name"] in set(srb["event"])
    assert srb.attrs["units"]["t"] == "s"
    assert [p["link"] for p in srb.attrs["peaks"]]


def test_sequence_peaks_are_found_on_the_integration(srb):
    """issue 22 item 5: each link's peak overall and per phase, from the integration. The pilot
    bridle is released at its own line stretch and carries nothing (main reported its
    damper's c*Ldot there, 9118 lbf); the drogue riser's snatch lies between output rows, so
    its peak exceeds every row's tension."""
    peaks = {p["link"]: p for p in srb.attrs["peaks"]}
    bridle = peaks["pilot_bridle"]
    assert bridle["present"] and bridle["tension"] == 0.0
    assert [ph["phase"] for ph in bridle["phases"]] == ["start"]
    seg = peaks["drogue_riser/seg1"]
    assert seg["tension"] > srb["drogue_riser/seg1.T"].max()
    # the riser exists from the drogue's deployment: its phases are the events after it and
    # the drogue's reefing cutter (its 1974 disreef at TR1)
    assert [ph["phase"] for ph in seg["phases"]] == ["drogue_deploy", "drogue_inflate", "drogue.cutter1"]
    assert max(ph["tension"] for ph in seg["phases"]) == seg["tension"]
    assert not peaks["main1_lines"]["phases"][0]["t"] < peaks["main1_lines"]["phases"][0]["t_begin"]


def test_sequence_body_peaks_are_found_on_the_integration(srb):
    """issue 22 item 5: each body's peak |aerodynamic force| and |body load| (every external
    load but the weight), overall and per phase; the riser beads are not bodies. The drogue
    is carried in its bag with no drag until its riser stretches, and the booster's load
    exceeds its largest riser row (it carries the riser and its own drag)."""
    bodies = {b["body"]: b for b in srb.attrs["body_peaks"]}
    assert set(bodies) == {"booster", "pilot", "drogue", "confluence", "main1", "main2", "main3"}
    drogue_pack = bodies["drogue"]
    assert drogue_pack["phases"][0]["phase"] == "drogue_deploy" and drogue_pack["phases"][0]["aero"] == 0.0
    for b in bodies.values():
        assert max(ph["aero"] for ph in b["phases"]) == b["aero"]
        assert max(ph["load"] for ph in b["phases"]) == b["load"]
    assert bodies["booster"]["load"] > srb["main_riser/seg1.T"].max()


def test_sequence_refuses_the_pair_options():
    seq = drogue.load_case(SRB)
    with pytest.raises(drogue.InputError, match="dt1 does not apply"):
        drogue.run(seq, dt1=0.01)
    with pytest.raises(drogue.InputError, match="integrator does not apply"):
        drogue.run(seq, integrator="dopri5")
    with pytest.raises(drogue.InputError, match="model legacy cannot run a sequence case"):
        drogue.run(seq, model="legacy")
    with pytest.raises(drogue.InputError, match=r"^rtol = -1: must be a positive finite"):
        drogue.run(seq, rtol=-1.0)


REEFED = os.path.join(REPO, "data", "sequences", "reefed_main_inflation.toml")


def test_sequence_added_mass_terms_are_the_cli_option(tmp_path):
    # The reefed main with apparent mass (k_a = 0.5): added_mass_terms="density-rate" gives
    # the rows `drogue run --added-mass-terms density-rate` writes, and not the listing form's
    # (dm_a/dt gains m_a*rho'/rho in the 1962 atmosphere); coupling is refused as by the CLI.
    text = open(REEFED).read().replace("canopy = { diameter = 25.0,",
                                       "canopy = { diameter = 25.0, apparent_mass_coefficient = 0.5,")
    assert "apparent_mass_coefficient" in text
    case = tmp_path / "reefed_apparent_mass.toml"
    case.write_text(text)
    out = tmp_path / "cli.csv"
    cli = subprocess.run([CLI, "run", str(case), "--added-mass-terms", "density-rate", "-o",
                          str(out)], capture_output=True, text=True)
    assert cli.returncode == 0, cli.stderr
    expected = pd.read_csv(out, float_precision="round_trip", keep_default_na=False,
                           na_values=[""], dtype={"event": str})
    expected["event"] = expected["event"].fillna("")
    rate = drogue.run(str(case), added_mass_terms="density-rate")
    pd.testing.assert_frame_equal(rate, expected, check_exact=True)
    listing = drogue.run(str(case))
    assert not rate["main.vz"].equals(listing["main.vz"])
    with pytest.raises(drogue.InputError, match="added_mass_terms coupling does not apply"):
        drogue.run(str(case), added_mass_terms="coupling")


SAMPLE_SEQUENCE = os.path.join(REPO, "data", "sequences", "sample_drogue_1974.toml")


def test_compare_of_a_sequence_case_is_its_1974_pair_as_the_cli(tmp_path):
    """issue 21 item 4: compare applies to a sequence case's 1974 pair, from Python as from the
    command line (one loading: core/app/case_loading.h LoadComparedCases)."""
    import json
    report, differences = drogue.compare(drogue.load_case(SAMPLE_SEQUENCE))
    out = tmp_path / "cmp"
    cli = subprocess.run([CLI, "compare", SAMPLE_SEQUENCE, "-o", str(out), "--no-plots"],
                         capture_output=True, text=True)
    assert cli.returncode == 0, cli.stderr
    expected = json.loads((out / "report.json").read_text())
    assert report["quantities"] == expected["quantities"]
    assert report["verdict"] == expected["verdict"]
    assert report["compared_rows"] == expected["compared_rows"] == len(differences)
    with pytest.raises(drogue.InputError, match="without a 1974 pair"):
        drogue.compare(drogue.load_case(SRB))


def test_resolve_risers_is_the_cli_option(tmp_path):
    """issue 25: `drogue run --resolve-risers` from Python: every beaded riser resolved
    throughout (more steps than the reduced run, the CLI's rows bit for bit); refused for a
    pair case, naming the option."""
    resolved = drogue.run(SRB, resolve_risers=True)
    out = tmp_path / "srb_resolved.csv"
    cli = subprocess.run([CLI, "run", SRB, "--resolve-risers", "-o", str(out)],
                         capture_output=True, text=True)
    assert cli.returncode == 0, cli.stderr
    assert resolved.attrs["summary_text"] == cli.stdout
    assert "resolved throughout" in cli.stdout
    expected = pd.read_csv(out, float_precision="round_trip", keep_default_na=False,
                           na_values=[""], dtype={"event": str})
    expected["event"] = expected["event"].fillna("")
    pd.testing.assert_frame_equal(resolved, expected, check_exact=True)
    with pytest.raises(drogue.InputError, match="resolve_risers applies to a sequence case"):
        drogue.run(os.path.join(REPO, "data", "sample", "sample_54ft_drogue.deck"), resolve_risers=True)
