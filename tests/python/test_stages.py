"""A [[stage]] list through the Python module: stages=[...] runs what the same tables in a
scenario file run through the CLI (the same state), the run walks the list stage by stage,
and a bad table raises the CLI's message as ValueError."""
import json

import pytest

import pendular
from conftest import SMALL, cli, set_args

DRY = {k: v for k, v in SMALL.items() if not k.startswith("capillary.")}
DRY["capillary.mode"] = "dry"
STAGES = [{"kind": "growth"}, {"kind": "friction"}, {"kind": "isotropic"},
          {"kind": "oedometric", "strain": 0.002},
          {"kind": "triaxial", "axis": "x", "strain": -0.002}]


def test_stage_list_module_equals_cli(tmp_path):
    run = pendular.Run(str(tmp_path / "module"), threads=1, stages=STAGES, **DRY)
    seen = []
    while not run.complete:
        seen.append(run.run_stage())
    assert seen == ["growth", "friction", "isotropic", "oedometric", "triaxial"]
    summary = run.finish()
    assert summary["stages"] == seen
    assert 0.0 < summary["k0"] < 1.0
    scenario = tmp_path / "stages.toml"
    with open(scenario, "w") as f:
        for stage in STAGES:
            f.write("[[stage]]\n")
            for k, v in stage.items():
                f.write(f"{k} = {json.dumps(v)}\n")
    r = cli("run", scenario, "--quiet", "--no-figures", "--threads", 1, *set_args(DRY),
            "-o", tmp_path / "cli")
    assert r.returncode == 0, r.stderr
    with open(tmp_path / "cli" / "summary.json") as f:
        assert json.load(f)["state_hash"] == summary["state_hash"]
    # The figures of a run with a list: its stress path, and the paper's figures from its
    # triaxial stage.
    r = cli("figures", tmp_path / "module")
    assert r.returncode == 0, r.stderr
    figures = tmp_path / "module" / "figures"
    assert (figures / "stress_path.png").stat().st_size > 10000
    with open(figures / "stress_path.csv") as f:
        rows = f.read().splitlines()
    assert rows[0].startswith("stage_index,step,p,q")
    assert {row.split(",")[0] for row in rows[1:]} == {"1", "2", "3"}  # isotropic, oedometric,
    assert (figures / "deviator_volumetric.png").exists()              # triaxial


def test_bad_stage_raises_value_error_naming_the_table(tmp_path):
    with pytest.raises(ValueError, match=r"stage\[2\]\.strain.*not read by a \"hold\" stage"):
        pendular.Run(str(tmp_path / "bad"), stages=[{"kind": "isotropic"},
                                                    {"kind": "hold", "strain": 0.1}], **DRY)
    with pytest.raises(ValueError, match=r"stage\[1\]\.kind"):
        pendular.Run(str(tmp_path / "bad2"), stages=[{"kind": "shear"}], **DRY)
