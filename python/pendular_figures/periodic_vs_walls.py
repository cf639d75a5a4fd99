"""The walled and the periodic triaxial test: q and eps_vol against the axial strain.

Reads RESULTS_DIR/walls and RESULTS_DIR/periodic (examples/periodic/compare_walls.sh), draws
OUT_DIR/periodic_vs_walls.png and prints a markdown table: porosity at the start of the
shear, the peak deviator and its peak friction angle asin((s1 - s3) / (s1 + s3)) with the
stresses the servo holds (the walls', the cell's Love-Weber sigma_aa), eps_vol at the end,
and the largest dilatancy rate -d eps_vol / d eps_axial over a sliding 1 % window.

Usage: python3 -m pendular_figures.periodic_vs_walls RESULTS_DIR OUT_DIR
"""
import json
import math
import os
import sys

import matplotlib.pyplot as plt

from . import style  # the Agg backend first
from ._csv import read_columns

CASES = [("walls", "six servo walls", "k"), ("periodic", "periodic cell", "tab:red")]
WINDOW = 0.01


def shear_rows(series):
    idx = [i for i, s in enumerate(series["stage"]) if s == "triaxial"]
    return {k: [v[i] for i in idx] for k, v in series.items()}


def dilatancy(eps_a, eps_v):
    best = 0.0
    for i in range(len(eps_a)):
        js = [j for j in range(i, len(eps_a)) if eps_a[j] - eps_a[i] <= WINDOW]
        if len(js) < 5 or eps_a[js[-1]] - eps_a[i] < 0.8 * WINDOW:
            continue
        xs, ys = [eps_a[j] for j in js], [eps_v[j] for j in js]
        mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
        sxx = sum((x - mx) ** 2 for x in xs)
        if sxx > 0:
            best = max(best, -sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx)
    return best


def main(argv):
    results, out = argv[1], argv[2]
    os.makedirs(out, exist_ok=True)
    fig, (ax_q, ax_v) = plt.subplots(1, 2, figsize=(10, 4))
    print("| boundary | spheres | porosity at the shear | q peak (kPa) | peak friction angle "
          "(deg) | eps_vol at the end | max dilatancy rate | steps |")
    print("|---|---|---|---|---|---|---|---|")
    for case, label, colour in CASES:
        s = shear_rows(read_columns(os.path.join(results, case, "series.csv")))
        summary = json.load(open(os.path.join(results, case, "summary.json")))
        ea = [100 * x for x in s["eps_axial"]]
        ax_q.plot(ea, [q / 1e3 for q in s["q"]], colour, label=label)
        ax_v.plot(ea, [100 * v for v in s["eps_vol"]], colour, label=label)
        k = max(range(len(s["q"])), key=lambda i: s["q"][i])
        s1, s3 = s["wall_yy"][k], 0.5 * (s["wall_xx"][k] + s["wall_zz"][k])
        phi = math.degrees(math.asin((s1 - s3) / (s1 + s3)))
        print(f"| {label} | {summary.get('spheres', '')} | {s['porosity'][0]:.4f} | "
              f"{s['q'][k] / 1e3:.1f} | {phi:.1f} | {s['eps_vol'][-1]:.4f} | "
              f"{dilatancy(s['eps_axial'], s['eps_vol']):.2f} | {summary.get('steps', '')} |")
    ax_q.set_xlabel("axial strain (%)")
    ax_q.set_ylabel("q (kPa)")
    ax_v.set_xlabel("axial strain (%)")
    ax_v.set_ylabel("volumetric strain (%, contraction > 0)")
    ax_q.legend()
    fig.suptitle("Dry triaxial test at 15 kPa, 2 000 spheres: walls and periodic cell")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "periodic_vs_walls.png"), dpi=120)


if __name__ == "__main__":
    main(sys.argv)
