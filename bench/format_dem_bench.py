"""One line per bench_dem_step JSON result (stdin): used by bench/run_dem_bench.sh.

Usage: format_dem_bench.py THREADS WET RSS_FILE [JSON_OUT]; with JSON_OUT, the figures are
also written there as one JSON object (bench/run_all.sh, bench/make_readme.py).
"""
import json
import sys

results = json.load(sys.stdin)["benchmarks"]
threads, wet, rss_file = sys.argv[1:4]
rss_mib = int(open(rss_file).read().split()[-1]) / 1024
b = results[0]
print(f"{b['spheres']:>7.0f} spheres  threads {threads}  wet {wet}  {b['real_time']:8.3f} ms/step "
      f"(cpu {b['cpu_time']:.3f})  {b['items_per_second'] / 1e6:6.2f} M particle-steps/s  "
      f"({b['contacts']:.0f} contacts, {b['pairs']:.0f} pairs)  peak RSS {rss_mib:.0f} MiB")
print(f"{'':>7} arrays: {b['bytes_per_sphere']:.0f} bytes per sphere, {b['bytes_per_pair']:.0f} per pair "
      f"({b['bytes_per_pair'] * b['pairs'] / b['contacts']:.0f} per contact)")
out = {"spheres": int(b["spheres"]), "threads": int(threads), "wet": wet == "1",
       "ms_per_step": b["real_time"], "cpu_ms_per_step": b["cpu_time"],
       "particle_steps_per_second": b["items_per_second"], "contacts": int(b["contacts"]),
       "pairs": int(b["pairs"]), "wall_contacts": int(b.get("wall_contacts", 0)),
       "rebuilds": int(b.get("rebuilds", 0)), "peak_rss_mib": rss_mib,
       "bytes_per_sphere": b["bytes_per_sphere"], "bytes_per_pair": b["bytes_per_pair"]}
for r in results[1:]:
    if r["name"].startswith("BM_DemStepWithRebuild"):
        print(f"{'':>7} a step with a neighbour rebuild: {r['real_time']:.3f} ms "
              f"(one rebuild ~ {r['real_time'] - b['real_time']:.3f} ms)")
        out["ms_per_step_with_rebuild"] = r["real_time"]
if len(sys.argv) > 4:
    with open(sys.argv[4], "w") as f:
        json.dump(out, f, indent=1)
