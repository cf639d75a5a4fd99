"""Checkpoint and restart through the CLI: a run killed with SIGKILL and resumed ends in the
state of an uninterrupted run (same thread count), its series has no duplicated or missing
rows, at an imposed suction and with constant bridge volumes; SIGINT stops after a checkpoint; a damaged checkpoint is refused with a clear message;
a write past the file size limit stops the run cleanly and resumably."""
import json
import shutil
import signal
import subprocess
import time
from pathlib import Path

import pytest

from conftest import BINARY, SMALL, cli, set_args

SCENARIO = dict(SMALL, **{"output.checkpoint.every": 2000, "output.checkpoint.keep": 100})
VOLUME_SCENARIO = dict(SCENARIO, **{"capillary.mode": "volume"})
COMMON = ["--quiet", "--no-figures", "--threads", "1"]


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    out = tmp_path_factory.mktemp("ref")
    r = cli("run", *COMMON, *set_args(SCENARIO), "-o", out)
    assert r.returncode == 0, r.stderr
    return out


@pytest.fixture(scope="module")
def volume_reference(tmp_path_factory):
    out = tmp_path_factory.mktemp("ref-volume")
    r = cli("run", *COMMON, *set_args(VOLUME_SCENARIO), "-o", out)
    assert r.returncode == 0, r.stderr
    return out


def start(out, scenario=SCENARIO):
    return subprocess.Popen([BINARY, "run", *COMMON, *set_args(scenario), "-o", str(out)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def wait_for_checkpoints(out, proc, n):
    """Waits until OUTDIR holds n checkpoints while the run is still going."""
    deadline = time.time() + 120
    while time.time() < deadline:
        if len(list(out.glob("checkpoint_*.pndl"))) >= n:
            return
        assert proc.poll() is None, "the run ended before it could be interrupted"
        time.sleep(0.02)
    raise AssertionError("no checkpoint appeared")


def summary(out):
    return json.loads((out / "summary.json").read_text())


def steps_of(series):
    return [int(line.split(",")[0]) for line in series.read_text().splitlines()[1:]]


def test_sigkill_then_resume_is_bitwise_identical(reference, tmp_path):
    out = tmp_path / "cut"
    proc = start(out)
    wait_for_checkpoints(out, proc, 20)  # in the triaxial stage: bridges exist
    assert proc.poll() is None
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    killed_rows = len((out / "series.csv").read_text().splitlines())
    r = cli("run", "--resume", out, "--quiet", "--no-figures", "--threads", "1")
    assert r.returncode == 0, r.stderr
    ref, res = summary(reference), summary(out)
    assert res["state_hash"] == ref["state_hash"]
    assert res["steps"] == ref["steps"]
    assert res["q_peak"] == ref["q_peak"]
    assert res["neighbor_rebuilds"] == ref["neighbor_rebuilds"]
    # Same rows, no duplicates, none missing.
    assert (out / "series.csv").read_text() == (reference / "series.csv").read_text()
    steps = steps_of(out / "series.csv")
    assert steps == sorted(set(steps))
    assert killed_rows < len(steps) + 1, "the kill came before the end"


def first_step_of(series, stage):
    """Step of the first row of `stage` in a series.csv."""
    lines = series.read_text().splitlines()
    column = lines[0].split(",").index("stage")
    return next(int(row.split(",")[0]) for row in lines[1:] if row.split(",")[column] == stage)


def test_volume_mode_sigkill_then_resume_is_bitwise_identical(volume_reference, tmp_path):
    """The whole pipeline with constant-volume bridges: killed in the triaxial stage (its law
    states hold each bridge's volume and curve), resumed, same state and series."""
    assert summary(volume_reference)["capillary_mode"] == "volume"
    out = tmp_path / "cut-volume"
    proc = start(out, VOLUME_SCENARIO)
    shearing = first_step_of(volume_reference / "series.csv", "triaxial")
    wait_for_checkpoints(out, proc, shearing // 2000 + 2)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    newest = sorted(out.glob("checkpoint_*.pndl"))[-1]
    assert int(newest.stem.split("_")[1]) > shearing, "killed in the triaxial stage"
    r = cli("run", "--resume", out, "--quiet", "--no-figures", "--threads", "1")
    assert r.returncode == 0, r.stderr
    assert summary(out)["state_hash"] == summary(volume_reference)["state_hash"]
    assert summary(out)["steps"] == summary(volume_reference)["steps"]
    assert (out / "series.csv").read_text() == (volume_reference / "series.csv").read_text()


def test_sigint_writes_a_checkpoint_and_resume_continues(reference, tmp_path):
    out = tmp_path / "int"
    proc = start(out)
    wait_for_checkpoints(out, proc, 22)
    proc.send_signal(signal.SIGINT)
    stdout, _ = proc.communicate(timeout=60)
    assert proc.returncode == 130, stdout
    assert "--resume" in stdout
    r = cli("run", "--resume", out, "--quiet", "--no-figures", "--threads", "1")
    assert r.returncode == 0, r.stderr
    assert summary(out)["state_hash"] == summary(reference)["state_hash"]
    assert (out / "series.csv").read_text() == (reference / "series.csv").read_text()


def test_damaged_or_foreign_checkpoint_is_refused(reference, tmp_path):
    out = tmp_path / "bad"
    shutil.copytree(reference, out)
    newest = sorted(out.glob("checkpoint_*.pndl"))
    for extra in newest[:-1]:
        extra.unlink()
    data = bytearray(newest[-1].read_bytes())
    data[len(data) // 2] ^= 0xFF
    newest[-1].write_bytes(bytes(data))
    r = cli("run", "--resume", out, "--quiet", "--no-figures")
    assert r.returncode == 2
    assert "checksum mismatch" in r.stderr, r.stderr
    data = bytearray(newest[-1].read_bytes())
    data[8] = 99  # format version
    newest[-1].write_bytes(bytes(data))
    r = cli("run", "--resume", out, "--quiet", "--no-figures")
    assert r.returncode == 2
    assert "format version 99" in r.stderr, r.stderr


def test_file_size_limit_stops_cleanly_and_resume_goes_on(reference, tmp_path):
    """A write past `ulimit -f` fails (pendular ignores SIGXFSZ, which would kill it): the
    run stops with exit code 4 and one line naming the file, its last checkpoint intact, no
    temporary file left; once the limit is lifted, --resume ends in the uninterrupted state.
    The limit (120 KiB) passes the dry checkpoints (56-93 kB) and the series (112 kB at the
    end of the run) but not the first wet one (177 kB, at step 34000: the bridges' state)."""
    out = tmp_path / "limited"
    cmd = [BINARY, "run", *COMMON, *set_args(SCENARIO), "-o", str(out)]
    r = subprocess.run(["bash", "-c", 'ulimit -f 120 && exec "$@"', "bash", *cmd],
                       capture_output=True, text=True)
    assert r.returncode == 4, (r.returncode, r.stderr)
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1, r.stderr
    failed = out / "checkpoint_000000034000.pndl.tmp"
    last = out / "checkpoint_000000032000.pndl"
    assert lines[0] == (
        "pendular: error: cannot write %s: File too large; the run stopped at step 34000, its "
        "last checkpoint %s is intact: `pendular run --resume %s` continues from it once there "
        "is space" % (failed, last, out)), lines[0]
    assert not list(out.glob("*.tmp")), "the incomplete checkpoint is removed"
    assert sorted(out.glob("checkpoint_*.pndl"))[-1] == last
    assert not (out / "summary.json").exists()
    r = cli("run", "--resume", out, *COMMON)
    assert r.returncode == 0, r.stderr
    assert summary(out)["state_hash"] == summary(reference)["state_hash"]
    assert (out / "series.csv").read_text() == (reference / "series.csv").read_text()
