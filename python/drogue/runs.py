"""Runs of one case: run (either formulation or both), compare, linearize."""

import io
import json

from drogue import _args, _drogue
from drogue._interpreter import require
from drogue.sequences import SequenceCase, load_case, run_sequence

# numpy and pandas are imported where used: `import drogue` works without them.

# drogue.run's options of the 1974 pair and their defaults: a sequence case refuses any that
# is given another value, as `drogue run` refuses them on the command line.
_PAIR_DEFAULTS = {"dt1": None, "double_trig": False, "integrator": "rk4",
                  "apparent_mass_rates": "legacy", "euler": "continuous",
                  "decelerator_damping": "roll-invariant", "added_mass_terms": "listing"}


def output_units(case):
    """{column: unit} of the output columns in the case's units (angles in degrees)."""
    return dict(_drogue.output_columns(case.units))


def _frame(result, case, as_numpy, check):
    pd = require("pandas")

    summary = result["summary"]
    if check and summary["end"] == "error":
        raise _drogue.RunError(summary["model"] + ": " + summary["error"])
    columns = _drogue.output_columns(case.units)
    rows = result["rows"]
    if as_numpy:
        return {name: rows[:, i].copy() for i, (name, _) in enumerate(columns)}
    df = pd.DataFrame(rows, columns=[name for name, _ in columns])
    df.attrs["units"] = {name: unit for name, unit in columns}
    df.attrs["summary"] = summary
    return df


def run(case, model="quaternion", integrator="rk4", rtol=1e-8, atol=1e-8, dt1=None,
        double_trig=False, apparent_mass_rates="legacy", as_numpy=False, check=True,
        decelerator_damping="roll-invariant", euler="continuous", added_mass_terms="listing",
        resolve_risers=False):
    """Runs `case` (a drogue.Case, a drogue.SequenceCase or a case file's path) like `drogue run`.

    model: "quaternion", "legacy" or "both" (a dict {"legacy": …, "quaternion": …}).
    integrator, rtol, atol, apparent_mass_rates, decelerator_damping ("roll-invariant" or the
    1974 "listing"), euler (the rows' Euler angles: "continuous", nearest the previous row's,
    or "principal"), added_mass_terms ("listing", "complete" or a comma-separated set of
    "coupling", "density-rate", "inertia-rates", as `drogue run --added-mass-terms`): the
    quaternion model's options; dt1 the step
    override of either model; double_trig the legacy trigonometry in double precision.
    Each is checked as the command line checks it (drogue.InputError naming it; a wrong type
    is a TypeError naming it).
    Returns a pandas DataFrame of the output rows, 1974 column names, case units
    (df.attrs["units"]: {column: unit}; df.attrs["summary"]: how the run ended), or with
    as_numpy a dict {column: numpy array}. A run that fails part-way raises drogue.RunError
    (check=False returns the rows written before the failure instead).

    A sequence case runs in the multibody formulation (rtol, atol and added_mass_terms apply,
    this as `drogue run` applies it to the canopies' apparent mass; the pair's other options
    are refused): the columns of its CSV, attrs as drogue.sequences.run_sequence says.
    resolve_risers (a sequence case only, as `drogue run --resolve-risers`): every beaded
    riser resolved throughout, without the quasi-static reduction of settled risers.
    """
    if isinstance(case, (str, bytes)) or hasattr(case, "__fspath__"):
        case = load_case(case)
    rtol = _args.number("rtol", rtol)
    atol = _args.number("atol", atol)
    as_numpy = _args.flag("as_numpy", as_numpy)
    check = _args.flag("check", check)
    model = _args.text("model", model)
    resolve_risers = _args.flag("resolve_risers", resolve_risers)
    pair = {"dt1": _args.optional_number("dt1", dt1),
            "double_trig": _args.flag("double_trig", double_trig),
            "integrator": _args.text("integrator", integrator),
            "apparent_mass_rates": _args.text("apparent_mass_rates", apparent_mass_rates),
            "euler": _args.text("euler", euler),
            "decelerator_damping": _args.text("decelerator_damping", decelerator_damping),
            "added_mass_terms": _args.text("added_mass_terms", added_mass_terms)}
    if isinstance(case, SequenceCase):
        # added_mass_terms reaches the canopies' apparent mass, as `drogue run`'s option does.
        given = [key for key, value in pair.items()
                 if value != _PAIR_DEFAULTS[key] and key != "added_mass_terms"]
        _drogue.refuse_pair_options(case.path, "legacy" if model in ("legacy", "both") else "",
                                    given)
        return run_sequence(case, rtol, atol, as_numpy, check, pair["added_mass_terms"],
                            resolve_risers)
    if not isinstance(case, _drogue.Case):
        raise TypeError(f"case: expected a drogue.Case, a drogue.SequenceCase or a path, got "
                        f"{case!r} ({type(case).__name__})")
    _drogue.refuse_sequence_options(f"case '{case.title}'", resolve_risers)
    if model == "both":
        return {m: run(case, m, integrator, rtol, atol, dt1, double_trig, apparent_mass_rates,
                       as_numpy, check, decelerator_damping, euler, added_mass_terms)
                for m in ("legacy", "quaternion")}
    require("numpy")  # the rows are a numpy array
    result = _drogue.run(case, model, pair["integrator"], rtol, atol, pair["dt1"],
                         pair["double_trig"], pair["apparent_mass_rates"],
                         pair["decelerator_damping"], pair["euler"], pair["added_mass_terms"])
    return _frame(result, case, as_numpy, check)


def compare(case, rtol=1e-10, atol=1e-10, error_factor=100.0, double_trig=False, dt1=None,
            thresholds=None, case_path=""):
    """Both formulations on `case`, like `drogue compare` (end time and EPSI: override
    "control.TTT", "control.EPSI" on the case).

    thresholds: {quantity: value} in the report's units ("attitude": 0.2 …).
    A drogue.SequenceCase compares its 1974 pair, as `drogue compare` does (report["note"]
    names what of the sequence is left out); one without a 1974 pair raises InputError
    saying why.
    Returns (report, differences): report.json as a dict, differences.csv as a DataFrame
    (T, FROZEN and one column per quantity, headed "<key>[<unit>]").
    """
    pd = require("pandas")
    note = ""
    if isinstance(case, SequenceCase):
        case, note = _drogue.compared_case(case.path, case.allow_any_table_path)
    if not isinstance(case, _drogue.Case):
        raise TypeError(f"case: expected a drogue.Case or drogue.SequenceCase, got {case!r} "
                        f"({type(case).__name__})")
    rtol = _args.number("rtol", rtol)
    atol = _args.number("atol", atol)
    error_factor = _args.number("error_factor", error_factor)
    double_trig = _args.flag("double_trig", double_trig)
    dt1 = _args.optional_number("dt1", dt1)
    case_path = _args.text("case_path", case_path)
    specs = [f"{_args.text('thresholds key', k)}={_args.number(f'thresholds[{k!r}]', v)!r}"
             for k, v in (thresholds or {}).items()]
    report_json, differences_csv, _failed = _drogue.compare(
        case, case_path, rtol, atol, error_factor, double_trig, dt1, specs)
    report = json.loads(report_json)
    if note:
        report["note"] = note
    differences = pd.read_csv(io.StringIO(differences_csv), float_precision="round_trip")
    return report, differences


def linearize(case, at):
    """The tangent-space Jacobian (numpy, SI) of the quaternion model at the last output row
    at or before `at` [s], like `drogue linearize`, and its modes (a DataFrame: real, imag,
    frequency, natural_frequency, damping_ratio, oscillatory, tether_stretch_share).
    df.attrs["t"] is the linearization time."""
    np = require("numpy")
    pd = require("pandas")
    if not isinstance(case, _drogue.Case):
        raise TypeError(f"case: expected a drogue.Case, got {case!r} ({type(case).__name__})")
    result = _drogue.linearize(case, _args.number("at", at))
    modes = pd.DataFrame(result["modes"], columns=[
        "real", "imag", "frequency", "natural_frequency", "damping_ratio", "oscillatory",
        "tether_stretch_share"])
    modes.attrs["t"] = result["t"]
    return np.asarray(result["jacobian"]), modes
