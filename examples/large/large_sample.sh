#!/usr/bin/env bash
# A dense sample of a million spheres in minutes: a 10 000-sphere sample prepared by radius
# growth in a periodic cell (15 kPa, as the paper's preparation), tiled a x b x c into a cell
# a x b x c times larger (bench/tile_packing.py --periodic: the tiles meet as the cell meets
# its images, so the tiling is in equilibrium as it stands). The tile and the tiling are then
# held at 15 kPa, dry and wet (10 kPa suction), for STEPS steps: the table compares their
# porosity, coordination, stress and unbalanced force (the tiling must keep the tile's), their
# particle-steps per second (summary.json, set-up included: the tile is also held for 20 times
# as many steps, "tile, long", so that its set-up weighs as little) and peak memory per sphere.
#   bash examples/large/large_sample.sh [OUTDIR] [a b c]
#     (default results/large, 5 5 4: 1 000 000 spheres; about 10 minutes on 2 cores)
# TRIAXIAL=1 also runs the paper's dry and wet 15 kPa tests (examples/paper/{dry,wet}_15kPa.toml)
# on the tiling in the cell to 1 % axial strain (at 100 000 spheres, 5 2 1: about 15 minutes).
# THREADS (default 2), STEPS (default 1000), PENDULAR (the binary; default: build/, built first).
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-results/large}
tiles=("${2:-5}" "${3:-5}" "${4:-4}")
threads=${THREADS:-2}
steps=${STEPS:-1000}
if [[ -z "${PENDULAR:-}" ]]; then bash scripts/build.sh; fi
pendular=${PENDULAR:-./build/apps/pendular/pendular}
mkdir -p "$out"
tile=$out/tile_10000.txt
if [[ ! -f "$tile" ]]; then
  /usr/bin/time -f "prepare the 10 000-sphere tile: %e s" $pendular run --quiet --no-figures \
    --threads "$threads" --set sample.spheres=10000 --set capillary.mode=\"dry\" \
    --set boundary.kind=\"periodic\" --set protocol.final_axial_strain=1e-4 \
    --set output.fabric_strains=[] --set output.packing_file=\"$tile\" -o "$out/prepare_tile"
fi
n=$((10000 * tiles[0] * tiles[1] * tiles[2]))
tiling=$out/packing_$n.txt
/usr/bin/time -f "tile ${tiles[*]}: %e s" /usr/bin/python3 bench/tile_packing.py --periodic \
  "$tile" "$tiling" "${tiles[@]}"
hold() { # mode steps
  if [[ $1 = dry ]]; then printf '[capillary]\nmode = "dry"\n'
  else printf '[capillary]\nmode = "suction"\nsuction = 1e4\n'; fi
  printf '[[stage]]\nkind = "friction"\nstress = 1.5e4\n'
  if [[ $1 = wet ]]; then printf '[[stage]]\nkind = "wetting"\n'; fi
  printf '[[stage]]\nkind = "hold"\nsteps = %d\n' "$2"
}
for mode in dry wet; do
  hold $mode "$steps" > "$out/hold_${mode}_tile.toml"
  hold $mode $((20 * steps)) > "$out/hold_${mode}_tile_long.toml"
  hold $mode "$steps" > "$out/hold_${mode}_tiling.toml"
done
for mode in dry wet; do
  for name in tile tile_long tiling; do
    packing=$([[ $name = tiling ]] && echo "$tiling" || echo "$tile")
    /usr/bin/time -f "%M" -o "$out/hold_${mode}_$name.rss" $pendular run "$out/hold_${mode}_$name.toml" \
      --quiet --no-figures --threads "$threads" --set boundary.kind=\"periodic\" \
      --set output.fabric_strains=[] --set sample.packing_file=\"$packing\" \
      -o "$out/hold_${mode}_$name" > /dev/null
  done
done
if [[ "${TRIAXIAL:-0}" = 1 ]]; then
  for mode in dry wet; do
    /usr/bin/time -f "%M" -o "$out/triaxial_$mode.rss" $pendular run \
      "examples/paper/${mode}_15kPa.toml" --quiet --no-figures --threads "$threads" \
      --set boundary.kind=\"periodic\" --set sample.packing_file=\"$tiling\" \
      --set protocol.final_axial_strain=0.01 -o "$out/triaxial_$mode" > /dev/null
  done
fi
/usr/bin/python3 - "$out" "$n" <<'PY'
import csv, json, os, sys
out, n = sys.argv[1], int(sys.argv[2])
print("| run | spheres | porosity | coordination | p (kPa) | unbalanced | M particle-steps/s "
      "| s | peak memory (B per sphere) |")
print("|---|---|---|---|---|---|---|---|---|")
runs = [(f"hold {m}, {k.replace('_', ', ')}", f"hold_{m}_{k}") for m in ("dry", "wet")
        for k in ("tile", "tiling", "tile_long")]
runs += [(f"triaxial {m} to 1 %", f"triaxial_{m}") for m in ("dry", "wet")]
for label, d in runs:
    if not os.path.exists(f"{out}/{d}/summary.json"):
        continue
    s = json.load(open(f"{out}/{d}/summary.json"))
    row = list(csv.DictReader(open(f"{out}/{d}/series.csv")))[-1]
    rss = int(open(f"{out}/{d}.rss").read().split()[-1]) * 1024
    print(f"| {label} | {s['spheres']} | {float(row['porosity']):.4f} | "
          f"{float(row['coordination']):.3f} | {float(row['p']) / 1e3:.3f} | "
          f"{float(row['unbalanced']):.2e} | {s['particle_steps_per_second'] / 1e6:.2f} | "
          f"{s['wall_seconds']:.1f} | {rss / s['spheres']:.0f} |")
PY
