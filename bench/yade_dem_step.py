# Run under YADE (PYTHONPATH=bench yade -j THREADS -n -x bench/yade_dem_step.py): per-step
# cost of YADE on a pendular packing with the same law and damping as bench_dem_step (linear
# normal spring Kn = 2 E R1 R2/(R1+R2), Kt/Kn = 0.5, Coulomb 30 deg, Cundall damping 0.2,
# frictionless fixed walls, no gravity). Walls: pendular's Kn = 2 E R (a wall is a rigid
# sphere of the grain's radius); YADE's FrictPhys gives 2 E1 E2 R / (E1 + E2) for a wall
# contact, so the walls' Young's modulus is taken as 1e30 (Kn = 2 E R to 1e-22; with the
# grains' E it would be E R, half as stiff). Environment: PACKING (pendular packing file), STEPS, DT (s).
# Prints one JSON line. Needs PYTHONPATH=bench (bench/packing_text.py).
import json
import math
import os
import time

from yade import *  # noqa: F401,F403  (YADE's batch namespace)
from yade import utils

from packing_text import read_packing  # bench/, on PYTHONPATH

path = os.environ["PACKING"]
steps = int(os.environ.get("STEPS", "2000"))
dt = float(os.environ["DT"])
box, spheres = read_packing(path)
O.materials.append(FrictMat(young=1.5e8, poisson=0.5, frictionAngle=math.radians(30),
                            density=2600, label="grains"))
O.materials.append(FrictMat(young=1e30, poisson=0.5, frictionAngle=0, density=0,
                            label="walls"))
for axis in range(3):
    O.bodies.append(utils.wall(box[axis], axis=axis, sense=1, material="walls"))
    O.bodies.append(utils.wall(box[axis + 3], axis=axis, sense=-1, material="walls"))
for x, y, z, r in spheres:
    O.bodies.append(utils.sphere((x, y, z), r, material="grains"))
O.engines = [
    ForceResetter(),
    InsertionSortCollider([Bo1_Sphere_Aabb(), Bo1_Wall_Aabb()]),
    InteractionLoop([Ig2_Sphere_Sphere_ScGeom(), Ig2_Wall_Sphere_ScGeom()],
                    [Ip2_FrictMat_FrictMat_FrictPhys()],
                    [Law2_ScGeom_FrictPhys_CundallStrack()]),
    NewtonIntegrator(damping=0.2, gravity=(0, 0, 0)),
]
O.dt = dt
O.run(200, True)  # warm-up: collider, interactions
collider = O.engines[1]
runs_before = collider.numAction  # collision detection runs: pendular's list rebuilds
t0 = time.time()
O.run(steps, True)
wall = time.time() - t0
rebuilds = collider.numAction - runs_before
n = len(spheres)
contacts = sum(1 for i in O.interactions if i.isReal)
# bodies 0-5 are the walls
wall_contacts = sum(1 for i in O.interactions if i.isReal and min(i.id1, i.id2) < 6)
print(json.dumps({"program": "yade", "spheres": n, "steps": steps, "seconds": wall,
                  "ms_per_step": 1e3 * wall / steps,
                  "particle_steps_per_second": n * steps / wall,
                  "real_interactions": contacts, "sphere_contacts": contacts - wall_contacts,
                  "wall_contacts": wall_contacts, "rebuilds": rebuilds,
                  "threads": O.numThreads}))
