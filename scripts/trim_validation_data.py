#!/usr/bin/env python3
"""Regenerates data/validation/reference/ from the originals of the external validation data
(NASA NESC TM-2015-218675 check cases, US Standard Atmosphere tables, torque-free references;
data/validation/reference/README.md lists them).

Usage: scripts/trim_validation_data.py VALIDATION_DIR

The tests read these copies, never the originals. Each file listed below is copied with
only the columns the tests read (cell text unchanged, so every value keeps its printed
digits) and, for the NESC files, only the rows on the 0.1 s grid that every participating
simulation shares (SIM 05 writes every 0.01 s; the tests compare at the 0.1 s rows of the
other simulations). Files listed with columns=None are copied byte for byte. Line endings
become LF; a duplicated column name keeps its first occurrence (as the tests' CSV reader).
The originals are only read. Run it and `git diff --stat data/validation/reference` shows
nothing when the copies are current.
"""

import hashlib
import math
import pathlib
import sys

REPO = pathlib.Path(__file__).resolve().parent.parent
OUT = REPO / "data" / "validation" / "reference"

NESC_DROP = ["time", "altitudeMsl_ft", "feVelocity_ft_s_Z"]
NESC_ATTITUDE = [
    "time",
    "bodyAngularRateWrtEi_deg_s_Roll", "bodyAngularRateWrtEi_deg_s_Pitch",
    "bodyAngularRateWrtEi_deg_s_Yaw",
    "eulerAngle_deg_Yaw", "eulerAngle_deg_Pitch", "eulerAngle_deg_Roll",
]
NESC_WIND = ["time", "altitudeMsl_ft",
             "feVelocity_ft_s_X", "feVelocity_ft_s_Y", "feVelocity_ft_s_Z"]
TORQUE_FREE = ["time_s", "p_rad_s", "q_rad_s", "r_rad_s",
               "quat0_body_to_inertial", "quat1", "quat2", "quat3"]
NESC_GRID = 0.1  # [s] the output interval of SIM 01-04, 06
GRID_MATCH = 1e-6  # [s] SIM 05's times are single precision (0.0999999977...)

# (folder, files, columns or None = whole file, rows on the NESC grid only)
SETS = [
    ("nesc_atmos01_dropped_sphere_no_drag",
     [f"Atmos_01_sim_0{i}.csv" for i in (1, 2, 3, 4, 5, 6)], NESC_DROP, True),
    ("nesc_atmos02_tumbling_brick_no_damping",
     [f"Atmos_02_sim_0{i}.csv" for i in (1, 2, 4, 5, 6)], NESC_ATTITUDE, True),
    ("nesc_atmos03_tumbling_brick_with_damping",
     [f"Atmos_03_sim_0{i}.csv" for i in (1, 2, 4, 5, 6)], NESC_ATTITUDE, True),
    ("nesc_atmos04_sphere_drag_round_nonrotating_earth",
     [f"Atmos_04_sim_0{i}.csv" for i in (4, 5, 6)],
     NESC_DROP + ["eulerAngle_deg_Yaw", "eulerAngle_deg_Pitch", "eulerAngle_deg_Roll"], True),
    # Cases 6-8 (rotating WGS-84 Earth): the tests compare what the wind changes, case 7 or 8
    # minus case 6 of the same simulation, in the Earth-relative velocity and the altitude.
    ("nesc_atmos06_sphere_drag_ellipsoidal_earth",
     [f"Atmos_06_sim_0{i}.csv" for i in (1, 2, 3, 4, 5, 6)], NESC_WIND, True),
    ("nesc_atmos07_sphere_drag_steady_wind",
     [f"Atmos_07_sim_0{i}.csv" for i in (1, 2, 3, 4, 5, 6)], NESC_WIND, True),
    ("nesc_atmos08_sphere_drag_wind_shear",
     [f"Atmos_08_sim_0{i}.csv" for i in (1, 2, 3, 4, 5, 6)], NESC_WIND, True),
    ("torque_free_rigid_body",
     ["brick_torque_free_reference_nesc_case2_inertia.csv",
      "asymmetric_top_near_intermediate_axis_reference_jsbsim_case.csv"], TORQUE_FREE, False),
    # Every column is read (position, velocity, rates, quaternion): a whole copy.
    ("torque_free_rigid_body",
     ["axisymmetric_cylinder_free_body_reference_drake_case.csv"], None, False),
    # A few kB in all; atmosphere_test indexes their columns by position.
    ("us_standard_atmosphere",
     ["poliastro_coesa62_report_testpoints_T_p_rho.csv", "poliastro_coesa62_layer_base_table.csv",
      "pdas_us1976_SI_geometric_-2_to_86km_step2km.csv",
      "pdas_us1976_US_geometric_-1_to_65kft_step1kft.csv"], None, False),
]


def trim(src: pathlib.Path, columns, on_grid: bool) -> str:
    lines = src.read_text().splitlines()
    header = [h.strip() for h in lines[0].split(",")]
    first = {}
    for i, h in enumerate(header):
        first.setdefault(h, i)
    missing = [c for c in columns if c not in first]
    if missing:
        raise SystemExit(f"{src}: no column(s) {missing}")
    index = [first[c] for c in columns]
    out = [",".join(columns)]
    for line in lines[1:]:
        if not line.strip():
            continue
        cells = line.split(",")
        if on_grid:
            t = float(cells[first[columns[0]]])
            if abs(t / NESC_GRID - round(t / NESC_GRID)) * NESC_GRID > GRID_MATCH:
                continue
        out.append(",".join(cells[i] for i in index))
    return "\n".join(out) + "\n"


def times(text: str):
    return [float(l.split(",")[0]) for l in text.splitlines()[1:]]


def main() -> None:
    if len(sys.argv) != 2:
        raise SystemExit("usage: scripts/trim_validation_data.py VALIDATION_DIR")
    shared = pathlib.Path(sys.argv[1])
    if not shared.is_dir():
        raise SystemExit(f"no validation folder at {shared}")
    total_in = total_out = 0
    for folder, files, columns, on_grid in SETS:
        (OUT / folder).mkdir(parents=True, exist_ok=True)
        grid = None
        for name in files:
            src = shared / folder / name
            data = src.read_bytes()
            text = data.decode() if columns is None else trim(src, columns, on_grid)
            if on_grid:
                # Every simulation of a case must now share one time column (the tests index
                # the files by row).
                t = times(text)
                if grid is None:
                    grid = t
                elif len(t) != len(grid) or any(
                        not math.isclose(a, b, abs_tol=GRID_MATCH) for a, b in zip(t, grid)):
                    raise SystemExit(f"{src}: rows not on the case's common 0.1 s grid")
            dst = OUT / folder / name
            dst.write_bytes(text.encode() if columns is not None else data)
            total_in += len(data)
            total_out += dst.stat().st_size
            sha = hashlib.sha256(data).hexdigest()[:16]
            print(f"{folder}/{name}: {len(data)} -> {dst.stat().st_size} bytes (source sha256 {sha})")
    print(f"total {total_in} -> {total_out} bytes")


if __name__ == "__main__":
    main()
