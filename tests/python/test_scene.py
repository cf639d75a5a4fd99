"""pendular.Scene: a run on spheres given as NumPy arrays, stages appended, Python called every
n steps. The scene's run is the CLI's run on the packing it writes (the same state), a
callback can change the running stage's target or end the run (and a checkpoint taken after
the change resumes with it), and bad arrays or keys raise the CLI's messages as ValueError."""
import csv
import json
import os
import subprocess
import sys

import numpy as np
import pytest

import pendular
from conftest import cli

R = 1e-4  # mean radius, m
SPACING = 2.4 * R
N = 5  # a 5 x 5 x 5 jittered lattice: 125 spheres, none touching


def lattice(seed=1):
    rng = np.random.default_rng(seed)
    g = np.stack(np.meshgrid(*[np.arange(N)] * 3, indexing="ij"), -1).reshape(-1, 3)
    x = (g + 0.5) * SPACING + rng.uniform(-0.1, 0.1, g.shape) * R
    radii = R * rng.uniform(0.8, 1.0, len(x))
    return x, radii, [[0.0, 0.0, 0.0], [N * SPACING] * 3]


def dry_scene(outdir, **kw):
    x, radii, box = lattice()
    scene = pendular.Scene(str(outdir), x, radii, box=box, threads=1, capillary__mode="dry", **kw)
    scene.add_stage("growth", stress=1e4)
    scene.add_stage("friction", stress=1e4)
    scene.add_stage("isotropic", stress=2e4)
    scene.add_stage("triaxial", lateral_stress=2e4, strain=0.01)
    return scene


def test_scene_is_the_cli_run_of_its_packing(tmp_path):
    x, radii, box = lattice()
    v = np.zeros_like(x)
    v[:, 2] = np.linspace(-1e-3, 1e-3, len(x))
    scene = pendular.Scene(str(tmp_path / "scene"), x, radii, velocities=v, box=box, threads=1,
                           capillary__mode="dry")
    for kind, keys in [("growth", {"stress": 1e4}), ("friction", {"stress": 1e4}),
                       ("isotropic", {"stress": 2e4}),
                       ("triaxial", {"lateral_stress": 2e4, "strain": 0.004})]:
        scene.add_stage(kind, **keys)
    assert scene.stages == ["growth", "friction", "isotropic", "triaxial"]
    # Before any step: the engine's spheres are the given ones, in the order `order` gives.
    order = scene.order
    assert sorted(order) == list(range(len(x)))
    assert np.array_equal(scene.positions, x[order])
    assert np.array_equal(scene.radii, radii[order])
    assert np.array_equal(scene.velocities, v[order])
    summary = scene.run()
    assert summary["complete"] and summary["stages"] == scene.stages
    r = cli("run", tmp_path / "scene" / "scenario.resolved.toml", "--quiet", "--no-figures",
            "--threads", 2, "-o", tmp_path / "cli")
    assert r.returncode == 0, r.stderr
    with open(tmp_path / "cli" / "summary.json") as f:
        assert json.load(f)["state_hash"] == summary["state_hash"]


def test_callbacks_run_every_n_steps_and_can_retarget_the_running_stage(tmp_path):
    scene = dry_scene(tmp_path / "retarget")
    calls, in_shear = [], []

    def callback(s):
        calls.append(s.step)
        if s.stage_index == 3:
            in_shear.append(s.step)
            if len(in_shear) == 3:  # shear to 0.4 % instead of 1 %, at a higher lateral stress
                s.set_stage(3, strain=0.004, lateral_stress=3e4)

    scene.every(50, callback)
    summary = scene.run()
    assert calls and all(step % 50 == 0 for step in calls)
    assert calls == list(range(50, 50 * len(calls) + 1, 50))
    # The stage ended at the new target (its rows are checked every 50 steps: within one
    # check interval of strain past 0.4 %), not at 1 %.
    assert 0.004 <= summary["eps_axial_final"] < 0.005
    assert summary["confining_pressure"] == 3e4
    walls = np.array(scene.walls["stress"])
    assert np.all(np.abs(walls[[0, 1, 4, 5]] - 3e4) < 0.1 * 3e4)  # the lateral walls followed
    with open(tmp_path / "retarget" / "scenario.resolved.toml") as f:
        text = f.read()
    assert "strain = 0.004" in text and "lateral_stress = 30000.0" in text


def test_a_callback_ends_the_run_and_a_changed_stage_resumes(tmp_path):
    def change_then(stop):
        seen = []

        def callback(s):
            if s.stage_index == 3:
                seen.append(s.step)
                if len(seen) == 2:
                    s.set_stage(3, strain=0.003)
                    if stop:
                        return False
            return None
        return callback

    whole = dry_scene(tmp_path / "whole")
    whole.every(100, change_then(False))
    reference = whole.run()

    stopped = dry_scene(tmp_path / "stopped")
    stopped.every(100, change_then(True))
    summary = stopped.run()
    assert not summary["complete"] and summary["stages_completed"] == 3
    stopped.checkpoint()
    resumed = pendular.Run.resume(str(tmp_path / "stopped"), threads=1)
    assert resumed.stage == "triaxial"
    final = resumed.run()
    assert final["complete"]
    assert final["state_hash"] == reference["state_hash"]


def test_set_stage_refusals(tmp_path):
    scene = dry_scene(tmp_path / "refusals")
    with pytest.raises(ValueError, match=r"stage\[4\]\.strian: unknown key"):
        scene.set_stage(3, strian=0.1)
    scene.run_stage()  # growth done
    with pytest.raises(ValueError, match=r"stage 0 \('growth'\) is complete"):
        scene.set_stage(0, stress=2e4)
    scene.run_steps(10)  # the friction stage runs
    with pytest.raises(ValueError, match=r"stage\[2\]\.kind: the running stage is a 'friction'"):
        scene.set_stage(1, kind="isotropic")
    with pytest.raises(ValueError, match=r"allowed index in \[0, 3\]"):
        scene.set_stage(4, stress=1e4)
    with pytest.raises(ValueError, match="has started"):
        scene.add_stage("hold", steps=10)
    paper = pendular.Run(str(tmp_path / "paper"), sample__spheres=100, capillary__mode="dry")
    with pytest.raises(ValueError, match="paper's protocol"):
        paper.set_stage(0, stress=1e4)


def test_bad_arrays_raise_value_errors_naming_them(tmp_path):
    x, radii, box = lattice()
    out = str(tmp_path / "bad")
    with pytest.raises(ValueError, match=r"radii: radii\[4\] = -1e-05 m must be > 0"):
        r = radii.copy()
        r[4] = -1e-5
        pendular.Scene(out, x, r)
    with pytest.raises(ValueError, match=r"positions: expected shape \(N, 3\)"):
        pendular.Scene(out, x[:, :2], radii)
    with pytest.raises(ValueError, match=r"radii: expected shape \(125,\)"):
        pendular.Scene(out, x, radii[:-1])
    with pytest.raises(ValueError, match="positions: row 3 holds nan"):
        y = x.copy()
        y[3, 1] = np.nan
        pendular.Scene(out, y, radii)
    with pytest.raises(ValueError, match="positions: spheres 3 and 7 have the same centre"):
        y = x.copy()
        y[7] = y[3]
        pendular.Scene(out, y, radii)
    with pytest.raises(ValueError, match="positions: sphere 0 .* lies outside the box"):
        pendular.Scene(out, x + 1.0, radii, box=box)
    with pytest.raises(ValueError, match=r"velocities: expected shape \(125, 3\)"):
        pendular.Scene(out, x, radii, velocities=np.zeros((3, 3)))
    with pytest.raises(ValueError, match="sample.packing_file: a Scene's spheres"):
        pendular.Scene(out, x, radii, sample__packing_file="p.txt")
    with pytest.raises(ValueError, match="contact.law"):
        pendular.Scene(out, x, radii, contact__law="hooke")
    scene = pendular.Scene(out, x, radii, box=box)
    with pytest.raises(ValueError, match=r"every: n = 0 steps: allowed n >= 1"):
        scene.every(0, print)
    scene.add_stage("hold", strain=0.1)
    with pytest.raises(ValueError, match=r"stage\[1\]\.strain.*not read by a \"hold\" stage"):
        scene.run()
    assert not os.path.exists(os.path.join(out, "series.csv"))


def test_the_yade_style_example_runs_on_a_small_sample(tmp_path):
    out = tmp_path / "example"
    script = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "python",
                          "triaxial_script.py")
    r = subprocess.run([sys.executable, script, "--spheres", "200",
                        "--strain", "0.01", "--model", "rabinovich", "--every", "100",
                        "--threads", "1", "--outdir", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    with open(out / "history.csv") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) > 10
    eps = [float(row["eps_axial"]) for row in rows]
    assert eps == sorted(eps) and 0.009 < eps[-1] < 0.0125
    with open(out / "summary.json") as f:
        summary = json.load(f)
    assert summary["complete"] and "wetting" in summary["stages"]
    assert summary["n_menisci_initial"] > 0
    assert max(float(row["q"]) for row in rows) > 0.0
    assert (out / "history.png").stat().st_size > 10000


def test_every_stage_kind_runs_in_a_periodic_cell(tmp_path):
    """The same lattice in a periodic cell through every stage kind: each stage ends, the
    servo'd components hold their targets (the cell's Love-Weber stress, within the stress
    tolerance of the stages that end on it), the strain-controlled ones follow their rule, and
    the scene's run is the CLI's run of its resolved scenario."""
    x, radii, box = lattice()
    scene = pendular.Scene(str(tmp_path / "cell"), x, radii, box=box, threads=1,
                           capillary__mode="dry", boundary__kind="periodic")
    stages = [("growth", {"stress": 1e4}), ("friction", {"stress": 1e4}),
              ("isotropic", {"stress": 2e4}), ("triaxial", {"lateral_stress": 2e4, "strain": 0.004}),
              ("unload", {"stress": 2e4, "lateral_stress": 2e4}), ("hold", {"steps": 2000}),
              ("oedometric", {"strain": 0.002}), ("unload", {"stress": 2e4, "lateral_stress": 2e4}),
              ("constant_p", {"strain": 0.004}), ("true_triaxial", {"b": 0.5, "strain": 0.004}),
              ("cyclic", {"amplitude": 0.002, "cycles": 1, "rate": 0.5})]
    for kind, keys in stages:
        scene.add_stage(kind, **keys)
    rows = []
    scene.every(100, lambda s: rows.append((s.stage_index, s.record(), s.stress()["wall"])) or None)
    summary = scene.run()
    assert summary["complete"] and summary["stages"] == [k for k, _ in stages]
    by_stage = {}
    for index, row, wall in rows:
        by_stage.setdefault(index, []).append((row, wall))
    # Triaxial: the lateral faces at 20 kPa (the servo's target) while the axial stress grows.
    lateral = [w[0] for _, w in by_stage[3][len(by_stage[3]) // 2:]]
    assert max(abs(s - 2e4) for s in lateral) < 0.05 * 2e4
    assert max(w[1] for _, w in by_stage[3]) > 1.2 * 2e4
    # Constant p: the mean stress stays at the stage's start value within a few %.
    ps = [r["p"] for r, _ in by_stage[8]]
    assert max(ps) - min(ps) < 0.1 * ps[0]
    final = scene.stress()
    assert final["wall"] == pytest.approx(np.diag(final["contact"]), rel=1e-2)
    r = cli("run", tmp_path / "cell" / "scenario.resolved.toml", "--quiet", "--no-figures",
            "--threads", 2, "-o", tmp_path / "cli")
    assert r.returncode == 0, r.stderr
    with open(tmp_path / "cli" / "summary.json") as f:
        assert json.load(f)["state_hash"] == summary["state_hash"]
