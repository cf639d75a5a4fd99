"""Reads a pendular packing file: x y z radius per line (m), with a
"# box x0 y0 z0 x1 y1 z1" line. Shared by bench/tile_packing.py, bench/yade_dem_step.py (run
with PYTHONPATH=bench) and the tests."""


def read_packing(path):
    """Returns (box or None, [[x, y, z, r], ...])."""
    box, spheres = None, []
    for line in open(path):
        words = line.split()
        if not words:
            continue
        if words[0] == "#":
            if len(words) == 8 and words[1] == "box":
                box = [float(w) for w in words[2:]]
            continue
        spheres.append([float(w) for w in words[:4]])
    return box, spheres
