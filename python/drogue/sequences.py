"""Sequence cases (bodies, links and events: docs/multibody-case.md) from Python: load_case
tells them from 1974-pair cases, and drogue.run runs them as `drogue run CASE` does (the same
code, core/app/sequence_case_run.h): the rows are the columns of its CSV."""

import os
import tempfile

from drogue import _args, _drogue
from drogue._interpreter import require


class SequenceCase:
    """A sequence case file, as drogue.load_case returns it; drogue.run(seq) runs it."""

    def __init__(self, path, allow_any_table_path=False):
        self.path = os.path.abspath(_args.path("path", path))
        self.allow_any_table_path = _args.flag("allow_any_table_path", allow_any_table_path)

    def __repr__(self):
        return f"<drogue.SequenceCase '{self.path}'>"


def load_case(path, case=1, allow_any_table_path=False):
    """The case-th (1-based) case of a deck (*.deck) or TOML case (*.toml), a drogue.Case; a
    sequence case file gives a drogue.SequenceCase. A TOML case's table files must stay in
    its folder unless allow_any_table_path (the CLI's --allow-any-table-path)."""
    path = _args.path("path", path)
    case = _args.integer("case", case)
    allow_any_table_path = _args.flag("allow_any_table_path", allow_any_table_path)
    if _drogue.is_sequence_case(path):
        if case != 1:
            raise _drogue.InputError(f"{path}: case {case} requested, a sequence case file holds "
                                     "one case")
        return SequenceCase(path, allow_any_table_path)
    return _drogue.load_case(path, case, allow_any_table_path)


def run_sequence(seq, rtol, atol, as_numpy, check, added_mass_terms="listing",
                 resolve_risers=False):
    """drogue.run of a SequenceCase: a DataFrame of the sequence CSV's columns (t, event, each
    node's NAME.x … and each link's LINK.T, case units; empty where a node or link does not
    exist in that row's phase); attrs "units" {column: unit}, "summary" (how the run ended),
    "events" [{name, t, trigger}], "peaks" [{link, present, tension, t, phases}],
    "body_peaks" [{body, present, aero, t_aero, load, t_load, phases}] (|aerodynamic force| and
    |body load|, every external load but the weight, on the integration) and "summary_text"
    (what `drogue run` prints). added_mass_terms: `drogue run --added-mass-terms` of a
    sequence ("listing" or "density-rate", for the canopies' apparent mass); resolve_risers:
    `drogue run --resolve-risers` (every beaded riser resolved throughout, no quasi-static
    reduction: docs/riser.md)."""
    pd = require("pandas")
    with tempfile.TemporaryDirectory(prefix="drogue-sequence-") as tmp:
        csv = os.path.join(tmp, "sequence.csv")
        result = _drogue.run_sequence(seq.path, csv, rtol, atol, seq.allow_any_table_path,
                                      added_mass_terms, resolve_risers)
        if os.path.exists(csv):  # written from the first row on
            df = pd.read_csv(csv, float_precision="round_trip", keep_default_na=False,
                             na_values=[""], dtype={"event": str})
            units = pd.read_csv(csv + ".units", keep_default_na=False)
            units = dict(zip(units["column"], units["unit"]))
        else:
            df, units = pd.DataFrame(), {}
    if "event" in df:
        df["event"] = df["event"].fillna("")
    summary = result["summary"]
    if check and summary["end"] == "error":
        raise _drogue.RunError("multibody: " + summary["error"])
    if as_numpy:
        return {name: df[name].to_numpy() for name in df.columns}
    df.attrs["units"] = units
    df.attrs["summary"] = summary
    df.attrs["events"] = result["events"]
    df.attrs["peaks"] = result["peaks"]
    df.attrs["body_peaks"] = result["body_peaks"]
    df.attrs["summary_text"] = result["text"]
    return df
