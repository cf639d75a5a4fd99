#!/usr/bin/env python3
"""Replicates a pendular packing file a x b x c times side by side (no rotation).

    /usr/bin/python3 bench/tile_packing.py IN OUT a b c

IN and OUT are packing files (x y z radius per line, m, with a "# box x0 y0 z0 x1 y1 z1"
line). The tiles' wall-side layers meet flat at the seams, so the result is not in
equilibrium: recompact it with servo walls (`pendular run --set sample.packing_file=OUT`,
whose first stage holds the compaction stress until equilibrium) before timing it.
"""
import sys

from packing_text import read_packing


def main(argv):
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
    hi = [box[a] + tiles[a] * length[a] for a in range(3)]
    with open(dst, "w") as out:
        out.write("# pendular packing: x y z radius (m), one sphere per line\n")
        out.write(f"# tiled {tiles[0]} x {tiles[1]} x {tiles[2]} from {src}\n")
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
