"""The six example paths of examples/paths/run_paths.sh in one figure: oedometric (lateral
against axial stress, K0), triaxial extension along X (q and eps_vol), constant p and true
triaxial (the principal wall stresses against the axial strain), strain cycles (q against
the axial strain) and unloading-hold-reloading (q against the axial strain of the sample).
Usage: python3 -m pendular_figures.paths_overview RUNS_DIR OUT_PNG (and OUT_PNG's CSV)"""
import os
import sys

import numpy as np

from . import style
from .series import read_series, read_summary, write_csv

KPA = 1e-3


def rows_of(cols, *stages):
    mask = np.isin(cols["stage"], stages)
    return {k: v[mask] for k, v in cols.items()}


def main(argv):
    if len(argv) != 2:
        print("usage: python3 -m pendular_figures.paths_overview RUNS_DIR OUT_PNG", file=sys.stderr)
        return 2
    runs, png = argv
    fig, axes = style.plt.subplots(2, 3, figsize=(13, 7.5))
    data = {}

    o = rows_of(read_series(os.path.join(runs, "oedometric")), "oedometric")
    k0 = read_summary(os.path.join(runs, "oedometric"))["k0"]
    ax = axes[0, 0]
    lateral = 0.5 * (o["wall_xx"] + o["wall_zz"])
    ax.plot(o["wall_yy"] * KPA, lateral * KPA, "-", label="oedometric, Y")
    top = o["wall_yy"].max() * KPA
    ax.plot([0, top], [0, k0 * top], "k:", label=f"K0 = {k0:.3f}")
    ax.set_xlabel("axial stress s_yy (kPa)")
    ax.set_ylabel("lateral stress (kPa)")
    ax.set_title("oedometric: lateral walls fixed", fontsize=9)
    ax.legend(fontsize=7)
    data["oedometric"] = o

    e = rows_of(read_series(os.path.join(runs, "extension")), "triaxial")
    ax = axes[0, 1]
    ax.plot(100 * e["eps_axial"], e["q"] * KPA, label="q = s_xx - (s_yy + s_zz) / 2")
    ax.plot(100 * e["eps_axial"], e["wall_xx"] * KPA, "--", label="s_xx")
    ax.plot(100 * e["eps_axial"], 0.5 * (e["wall_yy"] + e["wall_zz"]) * KPA, ":",
            label="lateral (held 15 kPa)")
    ax2 = ax.twinx()
    ax2.plot(100 * e["eps_axial"], 100 * e["eps_vol"], color="0.5", lw=0.8)
    ax2.set_ylabel("eps_vol (%), grey", fontsize=8)
    ax.set_xlabel("axial strain along X (%)")
    ax.set_ylabel("stress (kPa)")
    ax.set_title("triaxial extension along X", fontsize=9)
    ax.legend(fontsize=7)
    data["extension"] = e

    for col, (name, stage, title) in enumerate(
            [("constant_p", "constant_p", "constant p = 15 kPa"),
             ("true_triaxial", "true_triaxial", "true triaxial, b = 0.5, constant p")]):
        t = rows_of(read_series(os.path.join(runs, name)), stage)
        ax = axes[0, 2] if col == 0 else axes[1, 0]
        eps = 100 * t["eps_axial"]
        ax.plot(eps, t["wall_yy"] * KPA, label="s1 (Y)")
        ax.plot(eps, t["wall_zz"] * KPA, "--", label="s2 (Z)")
        ax.plot(eps, t["wall_xx"] * KPA, ":", label="s3 (X)")
        ax.plot(eps, t["p"] * KPA, "k-", lw=0.8, label="p")
        if stage == "true_triaxial":
            b = (t["wall_zz"] - t["wall_xx"]) / np.maximum(t["wall_yy"] - t["wall_xx"], 1e-9)
            ax2 = ax.twinx()
            ok = t["wall_yy"] - t["wall_xx"] > 0.3 * t["p"]
            ax2.plot(eps[ok], b[ok], color="0.5", lw=0.8)
            ax2.set_ylim(0, 2)
            ax2.set_ylabel("b (grey, this axis)", fontsize=8)
        ax.set_xlabel("axial strain along Y (%)")
        ax.set_ylabel("wall stress (kPa)")
        ax.set_title(title, fontsize=9)
        ax.legend(fontsize=7)
        data[name] = t

    c = rows_of(read_series(os.path.join(runs, "cyclic")), "cyclic")
    ax = axes[1, 1]
    ax.plot(100 * c["eps_axial"], c["q"] * KPA, lw=0.8)
    ax.set_xlabel("axial strain along Y (%)")
    ax.set_ylabel("q (kPa)")
    ax.set_title("strain cycles, +-0.5 %, 3 cycles, 15 kPa lateral", fontsize=9)
    data["cyclic"] = c

    u = read_series(os.path.join(runs, "unload_hold"))
    ax = axes[1, 2]
    # Each loading stage's strain counts from its own start: both loadings start at 0.
    tri = np.flatnonzero(u["stage"] == "triaxial")
    split = np.flatnonzero(np.diff(tri) > 1)
    load1, load2 = (tri[:split[0] + 1], tri[split[0] + 1:]) if len(split) else (tri, tri[:0])
    ax.plot(100 * u["eps_axial"][load1], u["q"][load1] * KPA, label="first loading")
    ax.plot(100 * u["eps_axial"][load2], u["q"][load2] * KPA,
            label="reloading (after unload and hold)")
    ax.set_xlabel("axial strain of the stage, along Y (%)")
    ax.set_ylabel("q (kPa)")
    ax.set_title("loading, unloading to 15 kPa, hold, reloading", fontsize=9)
    ax.legend(fontsize=7)
    data["unload_hold"] = u

    style.save(fig, png)
    style.shrink(png)
    rows = {"path": [], "step": [], "eps_axial": [], "eps_vol": [], "q": [], "p": [],
            "wall_xx": [], "wall_yy": [], "wall_zz": []}
    for k, (name, t) in enumerate(data.items()):
        n = len(t["step"])
        rows["path"] += [k + 1] * n
        for col in list(rows)[1:]:
            rows[col] += list(t[col])
    write_csv(os.path.splitext(png)[0] + ".csv", rows)
    print(f"overview written to {png} (paths numbered in the CSV: "
          + ", ".join(f"{k + 1} {n}" for k, n in enumerate(data)) + ")")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
