"""Chung and Ooi's (2011) particle-impact benchmarks as the engine runs them: the force-time
curves of tests 1 (two like spheres) and 2 (a sphere on a rigid wall) against Hertz's, and the
oblique rebounds of test 4 (tangential velocity and spin against the incidence angle) against
rigid-body impulse theory and the published curve. Input: the CSV files that
build/tests/test_impact_benchmarks writes with PENDULAR_IMPACT_CSV_DIR set (docs/testing.md).
Usage:
python3 -m pendular_figures.impact_benchmarks CSV_DIR OUT_DIR
(draws OUT_DIR/impact_force_time.png and OUT_DIR/impact_oblique.png)
"""
import math
import os
import sys

from pendular_figures._csv import read_columns
from pendular_figures.style import new_figure, save

MU = 0.092  # test 4's friction coefficient


def force_time(csv_dir, png):
    fig = new_figure(8.0, 3.2)[0]
    fig.clf()
    panels = [
        ("test 1: two like spheres, 10 m/s each", [("test1-glass", "glass"),
                                                     ("test1-limestone", "limestone")]),
        ("test 2: sphere (R = 0.1 m) on a rigid wall, 0.2 m/s", [("test2-al-alloy", "Al alloy"),
                                                                 ("test2-mg-alloy", "Mg alloy")]),
    ]
    for k, (title, cases) in enumerate(panels):
        ax = fig.add_subplot(1, 2, k + 1)
        for c, (name, label) in enumerate(cases):
            col = read_columns(os.path.join(csv_dir, f"impact_force_time_{name}.csv"))
            t_us = [t * 1e6 for t in col["t_s"]]
            ax.plot(t_us, [f / 1e3 for f in col["hertz_force_N"]], "-", color=f"C{c}", lw=1.0,
                    label=f"{label}, Hertz")
            every = max(1, len(t_us) // 25)
            ax.plot(t_us[::every], [f / 1e3 for f in col["force_N"]][::every], "o", ms=3,
                    mfc="none", color=f"C{c}", label=f"{label}, pendular")
        ax.set_xlabel("time since contact (us)")
        ax.set_ylabel("normal force (kN)")
        ax.set_title(title, fontsize=8)
        ax.legend(fontsize=6)
    save(fig, png)


def oblique(csv_dir, png):
    fig = new_figure(8.0, 3.2)[0]
    fig.clf()
    laws = [("hertz-mindlin", "Hertz-Mindlin", "o"), ("linear-coulomb", "linear-Coulomb", "x")]
    cols = {law: read_columns(os.path.join(csv_dir, f"impact_oblique_{law}.csv"))
            for law, _, _ in laws}
    published = read_columns(os.path.join(csv_dir, "impact_oblique_published.csv"))
    threshold = math.degrees(math.atan(7.0 * MU))  # tan theta = 7 mu (1 + e) / 2, e = 1
    angles = [0.5 * k for k in range(1, 180)]
    sliding_vt = [math.sin(math.radians(a)) - 2 * MU * math.cos(math.radians(a)) for a in angles]
    sliding_w = [5 * MU * math.cos(math.radians(a)) for a in angles]  # w' R / v, e = 1
    rolling_vt = [5.0 / 7.0 * math.sin(math.radians(a)) for a in angles]
    rolling_w = [5.0 / 7.0 * math.sin(math.radians(a)) for a in angles]
    panels = [("vt_over_v", "rebound tangential velocity v_t' / v", sliding_vt, rolling_vt),
              ("spin_r_over_v", "rebound spin w' R / v", sliding_w, rolling_w)]
    for k, (key, ylabel, slide, roll) in enumerate(panels):
        ax = fig.add_subplot(1, 2, k + 1)
        above = [i for i, a in enumerate(angles) if a >= threshold]
        below = [i for i, a in enumerate(angles) if a <= threshold]
        ax.plot([angles[i] for i in above], [slide[i] for i in above], "-", color="k", lw=1.0,
                label="rigid body, gross sliding")
        ax.plot([angles[i] for i in below], [slide[i] for i in below], ":", color="k", lw=1.0)
        ax.plot([angles[i] for i in below], [roll[i] for i in below], "--", color="0.5", lw=1.0,
                label="rigid body, rolling (5/7 v_t)")
        for c, (law, label, marker) in enumerate(laws):
            ax.plot(cols[law]["theta_deg"], cols[law][key], marker, ms=3.5, mfc="none",
                    color=f"C{c}", label=f"pendular, {label}")
        ax.plot(published["theta_deg"], published[key], "s", ms=4, color="k",
                label="Chung and Ooi 2011, alumina")
        ax.axvline(threshold, color="0.7", lw=0.8)
        ax.set_xlabel("incidence angle from the normal (deg)")
        ax.set_ylabel(ylabel)
        ax.set_title(f"test 4: alumina, 3.9 m/s, mu = {MU}; sliding above {threshold:.1f} deg",
                     fontsize=8)
        ax.legend(fontsize=6)
    save(fig, png)


def main(argv):
    csv_dir, out_dir = argv[0], argv[1]
    force_time(csv_dir, os.path.join(out_dir, "impact_force_time.png"))
    oblique(csv_dir, os.path.join(out_dir, "impact_oblique.png"))


if __name__ == "__main__":
    main(sys.argv[1:])
