"""bench/tile_packing.py: a prepared packing tiled 2 x 1 x 1 has twice the spheres, the box
doubled along x and the copy shifted by exactly one box length; `pendular run` loads it and
recompacts it (servo walls hold the stress until equilibrium, at low friction) into a packing
it writes."""
import csv
import json
import subprocess
import sys
from pathlib import Path

from conftest import cli

BENCH = Path(__file__).resolve().parents[2] / "bench"
TILER = BENCH / "tile_packing.py"
sys.path.insert(0, str(BENCH))
from packing_text import read_packing as read  # noqa: E402

PREPARE = ["--quiet", "--no-figures", "--threads", "1", "--set", "sample.spheres=150",
           "--set", 'capillary.mode="dry"', "--set", "protocol.final_axial_strain=1e-4"]


def test_tiled_packing_is_shifted_copies_and_recompacts(tmp_path):
    packing = tmp_path / "p150.txt"
    r = cli("run", *PREPARE, "--set", 'output.packing_file="%s"' % packing, "-o", tmp_path / "a")
    assert r.returncode == 0, r.stderr
    tiled = tmp_path / "p300.txt"
    subprocess.run(["/usr/bin/python3", str(TILER), str(packing), str(tiled), "2", "1", "1"],
                   check=True, capture_output=True)
    box, spheres = read(packing)
    tbox, tspheres = read(tiled)
    assert len(tspheres) == 2 * len(spheres) == 300
    length = box[3] - box[0]
    assert tbox[3] - tbox[0] == (box[3] - box[0]) + length
    assert tbox[1:3] + tbox[4:] == box[1:3] + box[4:]
    for a, b in zip(spheres, tspheres[len(spheres):]):
        assert abs(b[0] - (a[0] + length)) <= 1e-15 * abs(a[0] + length)
        assert b[1:] == a[1:]
    out = tmp_path / "b"
    again = tmp_path / "p300_recompacted.txt"
    r = cli("run", *PREPARE[:4], "--set", 'sample.packing_file="%s"' % tiled, *PREPARE[6:],
            "--set", "contact.friction_angle=0.2", "--set", 'output.packing_file="%s"' % again,
            "-o", out)
    assert r.returncode == 0, r.stderr
    source = json.loads((tmp_path / "a" / "summary.json").read_text())
    summary = json.loads((out / "summary.json").read_text())
    assert summary["spheres"] == 300
    assert len(read(again)[1]) == 300
    # Recompacted at 15 kPa and low friction: at least as dense and as connected as the source
    # (a tiling that relaxed or blew apart would have lost its contacts; at 30 deg the seams
    # keep fewer of them).
    assert summary["porosity_initial"] < source["porosity_initial"] + 0.005
    assert summary["coordination_initial"] > 0.9 * source["coordination_initial"]


def test_tiler_rejects_bad_counts(tmp_path):
    r = subprocess.run(["/usr/bin/python3", str(TILER), "in", str(tmp_path / "o"), "0", "1", "1"],
                       capture_output=True, text=True)
    assert r.returncode != 0 and "tile counts" in r.stderr


HOLD = """[capillary]
mode = "dry"
[[stage]]
kind = "friction"
stress = 1.5e4
[[stage]]
kind = "hold"
steps = 200
"""


def test_periodic_tiling_is_the_same_sample_on_a_larger_cell(tmp_path):
    # A sample prepared in a periodic cell, tiled 2 x 1 x 1 with --periodic, meets itself at the
    # seams as the cell meets its images: held at the same stress, the tiling keeps twice the
    # contacts of the tile, at the same stress, porosity and unbalanced force. The tiles'
    # copies differ from the tile only by the rounding of x + L (about 1e-16 relative), which
    # 200 steps of a resting sample leave far below the 1e-6 asserted; a seam that lost or
    # gained contacts would change the count and the stress at once.
    packing = tmp_path / "cell150.txt"
    r = cli("run", *PREPARE, "--set", 'boundary.kind="periodic"',
            "--set", 'output.packing_file="%s"' % packing, "-o", tmp_path / "prep")
    assert r.returncode == 0, r.stderr
    box, spheres = read(packing)
    assert any(not box[a] <= s[a] < box[a + 3] for s in spheres for a in range(3)), \
        "the cell's positions are never wrapped: some centres lie beyond it"
    tiled = tmp_path / "cell300.txt"
    subprocess.run(["/usr/bin/python3", str(TILER), "--periodic", str(packing), str(tiled),
                    "2", "1", "1"], check=True, capture_output=True)
    tbox, tspheres = read(tiled)
    assert len(tspheres) == 300
    assert all(tbox[a] <= s[a] < tbox[a + 3] for s in tspheres for a in range(3))
    hold = tmp_path / "hold.toml"
    hold.write_text(HOLD)
    rows = {}
    for name, path in (("tile", packing), ("tiling", tiled)):
        out = tmp_path / name
        r = cli("run", str(hold), "--quiet", "--no-figures", "--threads", "1",
                "--set", 'boundary.kind="periodic"',
                "--set", 'sample.packing_file="%s"' % path, "-o", out)
        assert r.returncode == 0, r.stderr
        rows[name] = list(csv.DictReader(open(out / "series.csv")))[-1]
    tile, tiling = rows["tile"], rows["tiling"]
    assert int(tile["n_contacts"]) > 100
    assert int(tiling["n_contacts"]) == 2 * int(tile["n_contacts"])
    for key in ("p", "q", "porosity", "unbalanced"):
        a, b = float(tile[key]), float(tiling[key])
        scale = float(tile["p"]) if key == "q" else abs(a)
        assert abs(a - b) <= 1e-6 * scale, (key, a, b)
