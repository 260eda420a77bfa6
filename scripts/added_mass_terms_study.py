#!/usr/bin/env python3
"""The quaternion formulation's added-mass approximations shared with the 1974 program,
each switched alone to its complete form and all together (`drogue run --added-mass-terms`),
in both apparent-mass-rate modes, against the listing's forms: the change of the overall
peak TENS, of the snatch peak (T <= 1 s) and the largest forebody and decelerator attitude
differences (the angle of the relative rotation of the rows' quaternions).

Usage: scripts/added_mass_terms_study.py DROGUE CASE [CASE...] [--integrator rk4|dopri5]
Prints one markdown table per case (case units: TENS in the case's force unit).
Standard library only.
"""
import csv
import math
import os
import subprocess
import sys
import tempfile

TERMS = ["coupling", "density-rate", "inertia-rates", "complete"]
SNATCH_END = 1.0  # [s] the snatch window of the sample (the first peak at ~0.5 s)


def run(drogue, case, terms, rates, integrator, out_dir):
    path = os.path.join(out_dir, f"{os.path.basename(case)}_{rates}_{terms}.csv")
    subprocess.run([drogue, "run", case, "--model", "quaternion", "--integrator", integrator,
                    "--apparent-mass-rates", rates, "--added-mass-terms", terms, "-o", path,
                    "--allow-any-table-path"], check=True, stdout=subprocess.DEVNULL)
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return rows


def angle_deg(ra, rb, prefix):
    qa = [float(ra[f"{prefix}{i}"]) for i in range(4)]
    qb = [float(rb[f"{prefix}{i}"]) for i in range(4)]
    dot = min(1.0, abs(sum(a * b for a, b in zip(qa, qb))))
    return math.degrees(2.0 * math.acos(dot))


def peaks(rows):
    tens = [(float(r["TENS"]), float(r["T"])) for r in rows]
    overall = max(tens)
    snatch = max(t for t in tens if t[1] <= SNATCH_END)
    return overall, snatch


def main(argv):
    integrator = "rk4"
    if "--integrator" in argv:
        i = argv.index("--integrator")
        integrator = argv[i + 1]
        del argv[i:i + 2]
    drogue, cases = argv[1], argv[2:]
    with tempfile.TemporaryDirectory() as out_dir:
        for case in cases:
            print(f"\n{case} ({integrator})\n")
            print("| rates | terms | peak TENS | change | snatch peak | change | forebody max | "
                  "decelerator max |")
            print("| --- | --- | --- | --- | --- | --- | --- | --- |")
            for rates in ("legacy", "kirchhoff"):
                base = run(drogue, case, "listing", rates, integrator, out_dir)
                (p0, tp0), (s0, ts0) = peaks(base)
                print(f"| {rates} | listing | {p0:.0f} (T = {tp0:.3f}) | | {s0:.0f} "
                      f"(T = {ts0:.3f}) | | | |")
                for terms in TERMS:
                    if terms == "inertia-rates" and rates == "legacy":
                        continue  # no inertia rates in the listing's mass-flux mode
                    rows = run(drogue, case, terms, rates, integrator, out_dir)
                    n = min(len(rows), len(base))
                    assert all(rows[k]["T"] == base[k]["T"] for k in range(n))
                    (p, tp), (s, ts) = peaks(rows)
                    fb = max(angle_deg(rows[k], base[k], "Q") for k in range(n))
                    dc = max(angle_deg(rows[k], base[k], "QP") for k in range(n))
                    print(f"| {rates} | {terms} | {p:.0f} (T = {tp:.3f}) | {p - p0:+.0f} "
                          f"({100 * (p - p0) / p0:+.3f} %) | {s:.0f} | {s - s0:+.0f} "
                          f"({100 * (s - s0) / s0:+.3f} %) | {fb:.3g} deg | {dc:.3g} deg |")


if __name__ == "__main__":
    main(list(sys.argv))
