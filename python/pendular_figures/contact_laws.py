"""Contact-law study: q and eps_vol against axial strain for every case, and the table.

Reads the runs that examples/contact/run_contact_laws.sh leaves under RESULTS_DIR (one
folder per case, each with series.csv and summary.json), draws
OUT_DIR/contact_laws_triaxial.png (two panels: deviator stress, volumetric strain) and
prints a markdown table of q_peak, the peak friction angle, eps_vol at the end (15 %), the
largest dilatancy rate, the run's steps and wall time; the table is also written to
RESULTS_DIR/contact_laws_table.md.

  peak friction angle  max over the triaxial rows of asin((s1 - s3) / (s1 + s3)), with
                       s1 = wall_yy, s3 = (wall_xx + wall_zz) / 2 (the walls' stresses: for
                       wet cases an apparent angle, capillary cohesion included); the same
                       with the contact stress (cont_yy, (cont_xx + cont_zz) / 2), the
                       intergranular angle, in its own column
  1 % mean             the same peaks of the series averaged over a centred 1 % window of
                       axial strain (the recorded q of a 2000-sphere sample jumps by a few
                       kPa at slip events: the raw maximum is one such jump)
  residual q           mean q over the last 2 % of axial strain
  dilatancy rate       max of -d eps_vol / d eps_axial (eps_vol contraction positive), by
                       least squares over a sliding 1 % window of axial strain

Usage: python3 -m pendular_figures.contact_laws RESULTS_DIR OUT_DIR
"""
import json
import math
import os
import sys

import matplotlib.pyplot as plt

from . import style  # the Agg backend first
from ._csv import read_columns

# Case folder -> (label, colour, line style), in the order of the table and the legend.
CASES = [
    ("dry_linear", "linear-coulomb, dry", "k", "-"),
    ("dry_hertz", "hertz-mindlin, dry", "tab:blue", "-"),
    ("dry_hertz_rr005", "hertz-mindlin + mu_r 0.05, dry", "tab:green", "-"),
    ("dry_hertz_rr01", "hertz-mindlin + mu_r 0.1, dry", "tab:red", "-"),
    ("wet_linear", "linear-coulomb, wet 10 kPa", "k", "--"),
    ("wet_hertz", "hertz-mindlin, wet 10 kPa", "tab:blue", "--"),
    ("wet_hertz_rr005", "hertz-mindlin + mu_r 0.05, wet 10 kPa", "tab:green", "--"),
    ("wet_hertz_rr01", "hertz-mindlin + mu_r 0.1, wet 10 kPa", "tab:red", "--"),
]

DILATANCY_WINDOW = 0.01  # axial strain over which the slope d eps_vol / d eps_axial is fitted
SMOOTHING_WINDOW = 0.01  # axial strain of the centred running mean of the smoothed peaks
RESIDUAL_WINDOW = 0.02  # axial strain at the end over which the residual q is averaged


def triaxial_rows(series):
    """The columns restricted to the triaxial stage."""
    idx = [i for i, s in enumerate(series["stage"]) if s == "triaxial"]
    return {k: [v[i] for i in idx] for k, v in series.items()}


def friction_angle(s1, s3):
    """asin((s1 - s3) / (s1 + s3)) in degrees."""
    return math.degrees(math.asin(max(-1.0, min(1.0, (s1 - s3) / (s1 + s3)))))


def running_mean(ea, values, window=SMOOTHING_WINDOW):
    """Mean of the values whose axial strain is within window / 2 of each row's."""
    out = []
    for e in ea:
        sel = [v for x, v in zip(ea, values) if abs(x - e) <= 0.5 * window]
        out.append(sum(sel) / len(sel))
    return out


def max_dilatancy_rate(ea, ev, window=DILATANCY_WINDOW):
    """Largest -d eps_vol / d eps_axial, least-squares slope over a sliding window."""
    best, j0 = -math.inf, 0
    for i in range(len(ea)):
        while ea[i] - ea[j0] > window:
            j0 += 1
        if ea[i] - ea[j0] < 0.9 * window:
            continue
        xs, ys = ea[j0:i + 1], ev[j0:i + 1]
        mx, my = sum(xs) / len(xs), sum(ys) / len(ys)
        sxx = sum((x - mx) ** 2 for x in xs)
        if sxx <= 0.0:
            continue
        slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
        best = max(best, -slope)
    return best


def case_row(folder):
    """Headline numbers of one run."""
    t = triaxial_rows(read_columns(os.path.join(folder, "series.csv")))
    with open(os.path.join(folder, "summary.json")) as f:
        summary = json.load(f)
    s3 = [(a + b) / 2 for a, b in zip(t["wall_xx"], t["wall_zz"])]
    c3 = [(a + b) / 2 for a, b in zip(t["cont_xx"], t["cont_zz"])]
    ea = t["eps_axial"]
    k_peak = max(range(len(t["q"])), key=lambda k: t["q"][k])
    q_mean = running_mean(ea, t["q"])
    k_mean = max(range(len(q_mean)), key=lambda k: q_mean[k])
    s1_mean, s3_mean = running_mean(ea, t["wall_yy"]), running_mean(ea, s3)
    tail = [q for e, q in zip(ea, t["q"]) if e >= ea[-1] - RESIDUAL_WINDOW]
    return {
        "q_peak": max(t["q"]),
        "eps_at_peak": ea[k_peak],
        "q_peak_mean": q_mean[k_mean],
        "eps_at_peak_mean": ea[k_mean],
        "q_residual": sum(tail) / len(tail),
        "phi_peak": max(friction_angle(a, b) for a, b in zip(t["wall_yy"], s3)),
        "phi_peak_mean": max(friction_angle(a, b) for a, b in zip(s1_mean, s3_mean)),
        "phi_cont_peak": max(friction_angle(a, b) for a, b in zip(t["cont_yy"], c3)),
        "eps_vol_end": t["eps_vol"][-1],
        "eps_axial_end": t["eps_axial"][-1],
        "dilatancy_max": max_dilatancy_rate(t["eps_axial"], t["eps_vol"]),
        "steps": summary["steps"],
        "wall_seconds": summary["wall_seconds"],
        "unbalanced_max_shear": summary.get("unbalanced_max_shear", float("nan")),
        "series": t,
    }


def table(rows):
    """The markdown table of the cases found."""
    lines = [
        "| case | q_peak (kPa) | at eps_a (%) | q_peak, 1 % mean (kPa) | at eps_a (%) "
        "| phi_peak (deg) | phi_peak, 1 % mean (deg) | phi'_peak, contacts (deg) "
        "| residual q (kPa) | eps_vol at 15 % (%) | max -d eps_v / d eps_a | steps | wall (s) |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for label, r in rows:
        # A run shorter than the fitting window has no dilatancy rate.
        dilatancy = f"{r['dilatancy_max']:.2f}" if math.isfinite(r["dilatancy_max"]) else "-"
        lines.append(
            f"| {label} | {1e-3 * r['q_peak']:.1f} | {100 * r['eps_at_peak']:.2f} "
            f"| {1e-3 * r['q_peak_mean']:.1f} | {100 * r['eps_at_peak_mean']:.1f} "
            f"| {r['phi_peak']:.1f} | {r['phi_peak_mean']:.1f} | {r['phi_cont_peak']:.1f} "
            f"| {1e-3 * r['q_residual']:.1f} | {100 * r['eps_vol_end']:.2f} "
            f"| {dilatancy} | {r['steps']} | {r['wall_seconds']:.0f} |")
    return "\n".join(lines) + "\n"


def main(argv):
    results, outdir = argv[1], argv[2]
    os.makedirs(outdir, exist_ok=True)
    found = []
    for folder, label, colour, dash in CASES:
        path = os.path.join(results, folder)
        if os.path.isfile(os.path.join(path, "summary.json")):
            found.append((label, colour, dash, case_row(path)))
    if not found:
        sys.exit(f"contact_laws: no case under {results}")
    fig, (ax_q, ax_v) = plt.subplots(1, 2, figsize=(11, 4.4), dpi=100)
    for label, colour, dash, r in found:
        t = r["series"]
        ea = [100 * e for e in t["eps_axial"]]
        ax_q.plot(ea, [1e-3 * q for q in t["q"]], color=colour, ls=dash, lw=1.1)
        ax_v.plot(ea, [100 * e for e in t["eps_vol"]], color=colour, ls=dash, lw=1.1, label=label)
    ax_q.set_ylabel("q (kPa)")
    ax_v.set_ylabel("eps_vol (%, contraction > 0)")
    for ax in (ax_q, ax_v):
        ax.set_xlabel("axial strain (%)")
        ax.grid(alpha=0.3)
        ax.set_xlim(left=0)
    ax_q.set_ylim(bottom=0)
    ax_v.legend(fontsize=7.5, loc="lower left")
    fig.suptitle("Triaxial compression at 15 kPa: contact laws and rolling resistance",
                 fontsize=10)
    png = os.path.join(outdir, "contact_laws_triaxial.png")
    style.save(fig, png)
    style.shrink(png)
    md = table([(label, r) for label, _, _, r in found])
    with open(os.path.join(results, "contact_laws_table.md"), "w") as f:
        f.write(md)
    print(md, end="")


if __name__ == "__main__":
    main(sys.argv)
