#!/usr/bin/env python3
"""Log-log plot (SVG, no dependencies) of the convergence study of docs/convergence.md:
final decelerator position error against derivative evaluations, one line per integrator
and event choice, from the CSV that tests/benchmarks/tethered_pair_convergence writes.

Usage: scripts/plot_convergence_svg.py CONVERGENCE.csv OUT.svg"""

import csv
import math
import sys

EVENTS = {0: "none", 1: "stretch", 2: "stretch + clamp"}
COLOURS = {("DP5(4)", 0): "#1f77b4", ("DP5(4)", 1): "#6baed6", ("DP5(4)", 2): "#08306b",
           ("RK4", 0): "#d62728", ("RK4", 1): "#fc9272", ("RK4", 2): "#67000d"}
W, H, L, R, T, B = 720, 480, 70, 190, 20, 50  # size and margins [px]


def main(src, dst):
    series = {}
    with open(src) as f:
        for row in csv.DictReader(f):
            key = (row["integrator"], int(row["events"]))
            series.setdefault(key, []).append((float(row["evaluations"]), float(row["error_m"])))
    xs = [math.log10(e) for s in series.values() for e, _ in s]
    ys = [math.log10(max(err, 1e-12)) for s in series.values() for _, err in s]
    x0, x1, y0, y1 = math.floor(min(xs)), math.ceil(max(xs)), math.floor(min(ys)), math.ceil(max(ys))
    px = lambda v: L + (math.log10(v) - x0) / (x1 - x0) * (W - L - R)
    py = lambda v: T + (y1 - math.log10(max(v, 1e-12))) / (y1 - y0) * (H - T - B)
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="12">',
           f'<rect width="{W}" height="{H}" fill="white"/>']
    for d in range(x0, x1 + 1):
        x = px(10 ** d)
        out.append(f'<line x1="{x:.1f}" y1="{T}" x2="{x:.1f}" y2="{H - B}" stroke="#ddd"/>')
        out.append(f'<text x="{x:.1f}" y="{H - B + 16}" text-anchor="middle">1e{d}</text>')
    for d in range(y0, y1 + 1):
        y = py(10 ** d)
        out.append(f'<line x1="{L}" y1="{y:.1f}" x2="{W - R}" y2="{y:.1f}" stroke="#ddd"/>')
        out.append(f'<text x="{L - 6}" y="{y + 4:.1f}" text-anchor="end">1e{d}</text>')
    y6 = py(1e-6)
    out.append(f'<line x1="{L}" y1="{y6:.1f}" x2="{W - R}" y2="{y6:.1f}" stroke="black" stroke-dasharray="4 3"/>')
    out.append(f'<text x="{(L + W - R) / 2}" y="{H - 12}" text-anchor="middle">derivative evaluations</text>')
    out.append(f'<text x="16" y="{(T + H - B) / 2}" transform="rotate(-90 16 {(T + H - B) / 2})" '
               'text-anchor="middle">final decelerator position error [m]</text>')
    for i, (key, pts) in enumerate(sorted(series.items())):
        c = COLOURS.get(key, "gray")
        path = " ".join(f"{px(e):.1f},{py(err):.1f}" for e, err in sorted(pts))
        out.append(f'<polyline points="{path}" fill="none" stroke="{c}" stroke-width="1.8"/>')
        for e, err in pts:
            out.append(f'<circle cx="{px(e):.1f}" cy="{py(err):.1f}" r="2.5" fill="{c}"/>')
        ly = T + 14 + 18 * i
        out.append(f'<line x1="{W - R + 10}" y1="{ly}" x2="{W - R + 30}" y2="{ly}" stroke="{c}" stroke-width="2"/>')
        out.append(f'<text x="{W - R + 36}" y="{ly + 4}">{key[0]}, {EVENTS[key[1]]}</text>')
    out.append("</svg>")
    with open(dst, "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
