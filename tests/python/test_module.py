"""The Python module: CLI-identical validation, stage-by-stage runs, zero-copy arrays,
analyses, the bridge solver and the microstructural model."""
import numpy as np
import pytest

import pendular
from conftest import SMALL, cli


def small(**extra):
    return dict(SMALL, **extra)


def test_validation_message_is_the_cli_one(tmp_path):
    r = cli("run", "--quiet", "--no-figures", "--set", "contact.damping=1.5", "-o", tmp_path)
    assert r.returncode == 2
    cli_message = r.stderr.strip().removeprefix("pendular: error: ")
    with pytest.raises(ValueError) as e:
        pendular.scenario(contact__damping=1.5)
    assert str(e.value) == cli_message
    with pytest.raises(ValueError, match="sample.spheres"):
        pendular.Run(str(tmp_path), **{"sample.spheres": 1})
    assert "sample.spheres" in pendular.keys()


def test_stage_by_stage_and_zero_copy_views(tmp_path):
    run = pendular.Run(str(tmp_path / "run"), threads=1, **small())
    assert run.stages == ["growth", "friction", "wetting", "isotropic", "triaxial"]
    assert run.run_stage() == "growth"
    assert run.stage == "friction"
    x = run.positions
    assert x.shape == (150, 3) and x.dtype == np.float64
    assert np.shares_memory(x, run.positions), "positions is a view, not a copy"
    assert x.base is not None
    r = run.radii
    assert r.shape == (150,) and np.all(r > 0)
    assert run.velocities.shape == (150, 3) and run.forces.shape == (150, 3)
    run.run_stage()  # friction
    run.run_stage()  # wetting: bridges form
    n = len(run.pair_i)
    assert n > 0 and run.pair_j.shape == (n,) and run.normals.shape == (n, 3)
    assert np.all(run.pair_i < run.pair_j)
    np.testing.assert_allclose(np.linalg.norm(run.normals, axis=1), 1.0, rtol=1e-12)
    b = run.branches
    # Geometry of the last force computation: positions have moved by one step since.
    np.testing.assert_allclose(b, run.positions[run.pair_j] - run.positions[run.pair_i],
                               rtol=0, atol=1e-3 * run.radii.mean())
    bridged = run.bridges.astype(bool)
    assert bridged.sum() > 0
    assert np.all(run.capillary_forces[bridged] > 0)
    assert np.all(run.bridge_volumes[bridged] > 0)
    assert run.contact_forces.shape == (n, 3)
    st = run.state()
    assert 0.3 < st["porosity"] < 0.6 and st["saturation"] > 0 and st["n_menisci"] == bridged.sum()
    s = run.stress()
    assert s["capillary"].shape == (3, 3) and np.trace(s["capillary"]) < 0  # tensile
    assert np.all(s["wall"] > 0)
    f = run.fabric(bins=9)
    assert f["contacts"]["total"] == st["n_contacts"]
    assert len(f["menisci"]["density"]) == 9
    before = run.step
    assert run.run_steps(100) == pendular.RunEnd.steps
    assert run.step == before + 100
    summary = run.run()
    assert run.complete and summary["spheres"] == 150 and summary["q_peak"] > 0


def test_bridge_solver_and_model():
    s = pendular.solve_bridge(r1=1e-4, r2=1e-4, gap=1e-6, suction=1e4, model="rabinovich")
    assert s["exists"] and s["force"] > 0 and s["volume"] > 0
    far = pendular.solve_bridge(r1=1e-4, r2=1e-4, gap=1e-3, suction=1e4, model="rabinovich")
    assert not far["exists"]
    with pytest.raises(ValueError, match="r1"):
        pendular.solve_bridge(r1=-1, r2=1e-4, gap=0, suction=1e4)
    m = pendular.run_model()
    q = m["series"]["q"]
    # rows are every output_every-th increment; the peak is over all increments
    assert len(q) > 10 and q.max() <= m["summary"]["q_peak"] < 1.001 * q.max()
    assert m["summary"]["q_peak"] == pytest.approx(51.6e3, rel=2e-3)  # docs/model.md: wet default


def test_toml_file_like_the_cli(tmp_path):
    good = tmp_path / "good.toml"
    good.write_text("[sample]\nspheres = 321\n[capillary]\nmode = \"volume\"\n")
    resolved = pendular.scenario(str(good), protocol__confining_pressure=3e4)
    assert "spheres = 321" in resolved and "30000" in resolved
    bad = tmp_path / "bad.toml"
    bad.write_text("[sample]\nspherez = 3\n")
    r = cli("run", bad, "--quiet", "--no-figures", "-o", tmp_path / "o")
    assert r.returncode == 2
    with pytest.raises(ValueError) as e:
        pendular.scenario(str(bad))
    assert str(e.value) == r.stderr.strip().removeprefix("pendular: error: ")


def uninterrupted(tmp_path):
    """The small run from start to end in one go: the reference of the resume tests."""
    ref = pendular.Run(str(tmp_path / "reference"), threads=1, **small())
    return ref, ref.run()


def test_resume_from_a_checkpoint_at_a_given_step_is_bitwise_exact(tmp_path):
    # Stop by steps (deterministic), checkpoint, resume in a new Run: the end state must be the
    # uninterrupted run's bit for bit (state_hash covers every array; positions compared too).
    ref, ref_summary = uninterrupted(tmp_path)
    out = tmp_path / "stopped"
    run = pendular.Run(str(out), threads=1, **small())
    assert run.run_steps(1500) == pendular.RunEnd.steps
    assert run.step == 1500
    run.checkpoint()
    del run
    resumed = pendular.Run.resume(str(out), threads=1)
    assert resumed.step == 1500
    summary = resumed.run()
    assert summary["steps"] == ref_summary["steps"]
    assert summary["state_hash"] == ref_summary["state_hash"]
    assert np.array_equal(resumed.positions, ref.positions)
    assert np.array_equal(resumed.velocities, ref.velocities)


def test_ctrl_c_stops_after_a_checkpoint_and_resume_goes_on(tmp_path):
    import os
    import signal
    import threading

    ref, ref_summary = uninterrupted(tmp_path)
    out = tmp_path / "interrupted"
    run = pendular.Run(str(out), threads=1, **small())
    threading.Timer(0.3, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
    with pytest.raises(KeyboardInterrupt, match="resume"):
        run.run()
    stopped_at = run.step
    assert 0 < stopped_at < ref_summary["steps"]
    assert list(out.glob("checkpoint_*.pndl"))
    resumed = pendular.Run.resume(str(out), threads=1)
    assert resumed.step == stopped_at
    # Wherever the timer stopped it, the resumed run ends in the uninterrupted run's state.
    summary = resumed.run()
    assert summary["steps"] == ref_summary["steps"]
    assert summary["state_hash"] == ref_summary["state_hash"]
    assert np.array_equal(resumed.positions, ref.positions)


def test_bad_keys_and_types_raise_value_error_naming_the_key(tmp_path):
    with pytest.raises(ValueError, match="sample.spherez"):
        pendular.scenario(sample__spherez=3)
    with pytest.raises(ValueError, match="sample.spherez"):
        pendular.Run(str(tmp_path / "r"), **{"sample.spherez": 3})
    with pytest.raises(ValueError, match="sample.spheres"):
        pendular.scenario(sample__spheres="many")  # a string for an integer
    with pytest.raises(ValueError, match="sample.spheres"):
        pendular.scenario(sample__spheres=2.5)  # a fraction for an integer
    with pytest.raises(ValueError, match="cannot convert a dict"):
        pendular.scenario(sample__spheres={"n": 3})
    with pytest.raises(ValueError, match="cannot convert a NoneType"):
        pendular.scenario(capillary__model=None)
    assert not (tmp_path / "r").exists() or not list((tmp_path / "r").iterdir())


def test_resume_of_an_empty_or_missing_folder_is_a_clear_error(tmp_path):
    (tmp_path / "empty").mkdir()
    with pytest.raises(ValueError, match="no checkpoint"):
        pendular.Run.resume(str(tmp_path / "empty"))
    with pytest.raises(ValueError, match="no checkpoint"):
        pendular.Run.resume(str(tmp_path / "missing"))


def test_views_after_a_reallocation(tmp_path):
    """Particle arrays keep their buffer (N is fixed): a view taken before a run call shows
    the new values after it. The pair arrays grow while the spheres grow (rebuilds
    reallocate them): views taken again after the call have the new length and agree with
    each other and with the computed copies."""
    run = pendular.Run(str(tmp_path / "views"), threads=1, **small())
    x = run.positions
    pairs_before = len(run.pair_i)
    run.run_stage()  # growth: the contact network forms
    assert np.shares_memory(x, run.positions)
    np.testing.assert_array_equal(x, run.positions)
    n = len(run.pair_i)
    assert n != pairs_before, "the growth stage must change the pair count"
    for view in (run.pair_j, run.gaps, run.capillary_forces, run.bridge_volumes, run.bridges):
        assert view.shape == (n,)
    assert run.normals.shape == (n, 3) and run.contact_forces.shape == (n, 3)
    # Geometry of the last force computation: gap = |branch| - r_i - r_j, normal = branch /
    # |branch| (the same numbers, rounded differently: 1e-9 of a radius).
    b = run.branches
    r = run.radii
    gap = np.linalg.norm(b, axis=1) - r[run.pair_i] - r[run.pair_j]
    np.testing.assert_allclose(run.gaps, gap, rtol=0, atol=1e-9 * r.mean())
    np.testing.assert_allclose(run.normals, b / np.linalg.norm(b, axis=1)[:, None], atol=1e-12)


def test_unwritable_output_raises_os_error_naming_the_file(tmp_path):
    out = tmp_path / "full"
    run = pendular.Run(str(out), threads=1, **small(**{"output.vtk.every": 100}))
    frame = out / "vtk" / "spheres_0000000100.vtp"
    frame.symlink_to("/dev/full")  # every write to it fails: No space left on device
    with pytest.raises(OSError, match="cannot write %s: No space left on device" % frame):
        run.run_steps(200)
