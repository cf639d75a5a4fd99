"""The stress path of a run with a [[stage]] list (docs/stress-paths.md): q against p over the
stages after the preparation, q and eps_vol against the axial strain of each loading stage
(cyclic loops included), and for an oedometric stage the lateral against the axial stress
with its K0. Written as OUTDIR/figures/stress_path.png and its CSV.
Usage: python3 -m pendular_figures.stress_path OUTDIR"""
import os
import sys

import numpy as np

from . import style
from .series import read_series, write_csv

KPA = 1e-3
PREPARATION = ("growth", "friction", "wetting")
LOADING = ("triaxial", "oedometric", "constant_p", "true_triaxial", "cyclic")
AXIS = {"x": 0, "y": 1, "z": 2}


def stage_runs(cols):
    """Consecutive runs of rows with one stage label: list of (label, row indices)."""
    runs, start = [], 0
    stages = cols["stage"]
    for k in range(1, len(stages) + 1):
        if k == len(stages) or stages[k] != stages[start]:
            runs.append((stages[start], np.arange(start, k)))
            start = k
    return runs


def axial_lateral(cols, rows):
    """The axial (largest |q| contribution) and mean lateral wall stress of a stage's rows,
    the axis found from q = s_a - (s_b + s_c) / 2 (the stage's axis)."""
    walls = np.vstack([cols["wall_xx"][rows], cols["wall_yy"][rows], cols["wall_zz"][rows]])
    best, best_err = 1, np.inf
    for a in range(3):
        q = walls[a] - 0.5 * (walls[(a + 1) % 3] + walls[(a + 2) % 3])
        err = np.max(np.abs(q - cols["q"][rows])) if len(rows) else 0.0
        if err < best_err:
            best, best_err = a, err
    lateral = 0.5 * (walls[(best + 1) % 3] + walls[(best + 2) % 3])
    return walls[best], lateral


def draw(outdir, figdir):
    """Draws stress_path.png; returns False when the run has no stage past the preparation."""
    cols = read_series(outdir)
    runs = [(s, r) for s, r in stage_runs(cols) if s not in PREPARATION]
    if not any(s in LOADING or s in ("unload", "hold") for s, _ in runs):
        return False
    oedometric = [(s, r) for s, r in runs if s == "oedometric"]
    fig, axes = style.plt.subplots(1, 4 if oedometric else 3, figsize=(16 if oedometric else 12, 3.8))
    ax_pq, ax_q, ax_v = axes[0], axes[1], axes[2]
    for k, (stage, rows) in enumerate(runs):
        color = f"C{k % 10}"
        ax_pq.plot(cols["p"][rows] * KPA, cols["q"][rows] * KPA, "-", color=color,
                   label=f"{k + 1}. {stage}")
        if stage in LOADING:
            eps = 100 * cols["eps_axial"][rows]
            ax_q.plot(eps, cols["q"][rows] * KPA, "-", color=color, label=f"{k + 1}. {stage}")
            ax_v.plot(eps, 100 * cols["eps_vol"][rows], "-", color=color)
    ax_pq.set_xlabel("p (kPa)")
    ax_pq.set_ylabel("q (kPa)")
    ax_pq.set_title("stress path", fontsize=9)
    ax_pq.legend(fontsize=7)
    ax_q.set_xlabel("axial strain of the stage (%)")
    ax_q.set_ylabel("q (kPa)")
    ax_q.set_title("loading stages", fontsize=9)
    if any(stage in LOADING for stage, _ in runs):
        ax_q.legend(fontsize=7)
    ax_v.set_xlabel("axial strain of the stage (%)")
    ax_v.set_ylabel("volumetric strain (%), contraction > 0")
    for ax in (ax_pq, ax_q):
        ax.axhline(0.0, color="0.8", lw=0.6)
    if oedometric:
        ax_k = axes[3]
        for stage, rows in oedometric:
            axial, lateral = axial_lateral(cols, rows)
            ax_k.plot(axial * KPA, lateral * KPA, "-", color="C0", label="oedometric")
            k0 = lateral[-1] / axial[-1]
            top = axial.max() * KPA
            ax_k.plot([0, top], [0, k0 * top], ":", color="k", label=f"K0 = {k0:.3f} (last row)")
        ax_k.set_xlabel("axial stress (kPa)")
        ax_k.set_ylabel("lateral stress (kPa)")
        ax_k.set_title("oedometric: K0", fontsize=9)
        ax_k.legend(fontsize=7)
    style.save(fig, os.path.join(figdir, "stress_path.png"))
    keep = np.concatenate([r for _, r in runs])
    index = np.concatenate([np.full(len(r), k + 1) for k, (_, r) in enumerate(runs)])
    write_csv(os.path.join(figdir, "stress_path.csv"),
              {"stage_index": index, "step": cols["step"][keep], "p": cols["p"][keep], "q": cols["q"][keep],
               "eps_axial": cols["eps_axial"][keep], "eps_vol": cols["eps_vol"][keep],
               "wall_xx": cols["wall_xx"][keep], "wall_yy": cols["wall_yy"][keep],
               "wall_zz": cols["wall_zz"][keep]})
    return True


def main(argv):
    if len(argv) != 1:
        print("usage: python3 -m pendular_figures.stress_path OUTDIR", file=sys.stderr)
        return 2
    figdir = os.path.join(argv[0], "figures")
    os.makedirs(figdir, exist_ok=True)
    if not draw(argv[0], figdir):
        print(f"{argv[0]}: no stage past the preparation in series.csv", file=sys.stderr)
        return 1
    print(f"figures written to {figdir}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
