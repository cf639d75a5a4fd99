#!/usr/bin/env python3
"""Replicates a pendular packing file a x b x c times side by side (no rotation).

    /usr/bin/python3 bench/tile_packing.py [--periodic] IN OUT a b c

IN and OUT are packing files (x y z radius per line, m, with a "# box x0 y0 z0 x1 y1 z1"
line). The tiles' wall-side layers meet flat at the seams, so the result is not in
equilibrium: recompact it with servo walls (`pendular run --set sample.packing_file=OUT`,
whose first stage holds the compaction stress until equilibrium) before timing it.

--periodic: IN is a sample prepared in a periodic cell (`boundary.kind = "periodic"`) whose
box is the cell. Every centre is first brought into the cell (x - k L, as the cell's
images), so that the tiles meet as the cell meets its own images: the tiling is the same
periodic sample on a larger cell, in equilibrium as it stands (every pair of the tiling is a
pair of the tile, with the same gap). Run it with `boundary.kind = "periodic"`.
"""
import math
import sys

from packing_text import read_packing


def wrap(x, lo, length):
    """x moved by a whole number of cell lengths into [lo, lo + length)."""
    w = x - math.floor((x - lo) / length) * length
    return w if w < lo + length else w - length


def main(argv):
    periodic = "--periodic" in argv[1:]
    argv = [a for a in argv if a != "--periodic"]
    if len(argv) != 6:
        sys.exit(__doc__)
    src, dst = argv[1], argv[2]
    tiles = [int(w) for w in argv[3:6]]
    if min(tiles) < 1:
        sys.exit("tile counts must be >= 1")
    box, spheres = read_packing(src)
    if box is None:
        sys.exit(f"{src}: no '# box' line")
    length = [box[a + 3] - box[a] for a in range(3)]
    if periodic:
        spheres = [[wrap(s[a], box[a], length[a]) for a in range(3)] + [s[3]] for s in spheres]
    hi = [box[a] + tiles[a] * length[a] for a in range(3)]
    with open(dst, "w") as out:
        out.write("# pendular packing: x y z radius (m), one sphere per line\n")
        out.write(f"# tiled {tiles[0]} x {tiles[1]} x {tiles[2]}"
                  f"{' (periodic)' if periodic else ''} from {src}\n")
        out.write("# box " + " ".join(repr(v) for v in box[:3] + hi) + "\n")
        for a in range(tiles[0]):
            for b in range(tiles[1]):
                for c in range(tiles[2]):
                    shift = (a * length[0], b * length[1], c * length[2])
                    for x, y, z, r in spheres:
                        out.write(f"{x + shift[0]!r} {y + shift[1]!r} {z + shift[2]!r} {r!r}\n")
    print(f"{dst}: {len(spheres) * tiles[0] * tiles[1] * tiles[2]} spheres")


if __name__ == "__main__":
    main(sys.argv)
