"""Study: the legs' speed parameters from medium speed up (the top's trend continued downwards).

    python studies/stance_leg_path.py paths  [--csv F]   # four stiffer stance leg paths, k2 = 0.07, 1.08-2.7 m/s
    python studies/stance_leg_path.py softer [--csv F]   # softer at 1.48-1.85 m/s instead
    python studies/stance_leg_path.py swing  [--csv F]   # a shorter swing leg from 1.08 or 1.48 m/s up

Hypothesis (docs/reproduction.md, section 6, gaps 1-2): the trot splits where the stride comes
near the body's pitch frequency, which grows as sqrt(2 k d^2 / I). Wider hips (larger d) moved the
canters from 1.24-1.44 to 1.49-1.64 m/s but lost the unusual canters at the top; a stiffer stance
leg (larger k) raises the pitch frequency as well without touching the body, and the shipped path
already stiffens it above 1.85 m/s (1500 -> 2000 -> 2500 N/m). Each path sets the stance leg gain at
every speed_map point, monotonic in speed, and leaves the walks' points (0.23-0.74 m/s) as shipped.
The shipped top also shortens the swing leg (0.117 -> 0.106 -> 0.095 m), which weakened the top
gallop's splits into unusual canters: the `swing` grid starts that earlier.
"""
from __future__ import annotations

import itertools

from quick import job_row, run_study, study_args  # studies/ is the script's folder, hence on sys.path

KP, SWING = "stance_length_kp", "swing_length_target"
S = 0.117   # m, the shipped swing leg up to 1.85 m/s
PATHS = {     # (speed_map key, its values at the eight points 0.23 ... 2.70 m/s): N/m or m
    "shipped": (KP, [1500, 1500, 1500, 1500, 1500, 1500, 2000, 2500]),
    "2000_from_1.48": (KP, [1500, 1500, 1500, 1500, 2000, 2000, 2000, 2500]),
    "2500_from_1.85": (KP, [1500, 1500, 1500, 1500, 2000, 2500, 2500, 2500]),
    "2250_at_1.48": (KP, [1500, 1500, 1500, 1750, 2250, 2500, 2500, 2500]),
    "2500_from_1.48": (KP, [1500, 1500, 1500, 2000, 2500, 2500, 2500, 2500]),
    # the stiffer paths gallop earlier: the other direction, softer at 1.48-1.85 m/s (not monotonic)
    "1250_at_1.48-1.85": (KP, [1500, 1500, 1500, 1500, 1250, 1250, 2000, 2500]),
    "1000_at_1.48-1.85": (KP, [1500, 1500, 1500, 1500, 1000, 1000, 2000, 2500]),
    "swing_from_1.48": (SWING, [S] * 4 + [0.110, 0.105, 0.100, 0.095]),
    "swing_from_1.08": (SWING, [S] * 3 + [0.112, 0.105, 0.100, 0.097, 0.095]),
    "swing_0.100_at_1.48": (SWING, [S] * 4 + [0.100, 0.095, 0.095, 0.095]),
}
SPEEDS = [1.08, 1.2, 1.3, 1.4, 1.48, 1.6, 1.7, 1.85, 2.1, 2.4, 2.7]
GRIDS = {
    "paths": (list(PATHS)[1:5], 0.07, range(4)),
    "softer": (list(PATHS)[5:7], 0.07, range(4)),
    "swing": (list(PATHS)[7:], 0.07, range(4)),
}


def one(job: dict) -> dict:
    key, values = PATHS[job["path"]]
    kps = [f"speed_map.{i}.{key}={v}" for i, v in enumerate(values)]
    return job_row(job, kps)


if __name__ == "__main__":
    args = study_args(GRIDS)
    paths, k2, seeds = GRIDS[args.grid]
    jobs = [dict(path=p, k2=k2, target=t, seed=s) for p, t, s in itertools.product(paths, SPEEDS, seeds)]
    run_study(one, jobs, ["path", "target"], args.csv)
