"""Study: the rise time constant Tr along the speed path (the one CPG speed parameter kept fixed).

    python studies/tr_path.py medium [--csv F]   # Tr changed from the 1.48 m/s point up, 1.08-2.7 m/s
    python studies/tr_path.py top    [--csv F]   # Tr raised from the 1.85 or 2.26 m/s point up, 1.3-2.7 m/s
    python studies/tr_path.py combined [--csv F] # slower Tr from 1.48 m/s up with a stiffer stance leg there
    python studies/tr_path.py slow_end [--csv F] # Tr changed at the slow end only (the walks), 0.23-1.08 m/s
    python studies/tr_path.py combined_soft      # slower Tr from 1.48 m/s up with a softer stance leg at 1.48-1.85
    python studies/tr_path.py combined_swing     # ... with a shorter swing leg at 1.48-1.85 instead

The paper lists Tr among its seven speed parameters; the shipped path keeps it at the recovered
0.0473 s at every speed (docs/modelling-choices.md). Faster or slower neurons change how far a
given load difference delays a flexor, so a Tr that changes with speed might move the canter band
(1.24-1.44 m/s, paper 2.2) without touching the walks and the medium trot. Each path is monotonic in
speed and sets `speed_map.N.tr` at every point (a point must give the same keys as the others).
k2 = 0.07, seeds 0-3, 20 s episodes classified after 5 s.
"""
from __future__ import annotations

import itertools

from quick import job_row, run_study, study_args  # studies/ is the script's folder, hence on sys.path

TR = 0.0473   # s, the recovered value, kept up to 1.08 m/s by every path
PATHS = {     # Tr at the eight speed_map points (0.23, 0.46, 0.74, 1.08, 1.48, 1.85, 2.26, 2.70 m/s)
    "faster": [TR] * 4 + [0.040, 0.035, 0.035, 0.035],
    "fastest": [TR] * 4 + [0.035, 0.030, 0.030, 0.030],
    "slower": [TR] * 4 + [0.055, 0.060, 0.060, 0.060],
    "slower_from_1.85": [TR] * 5 + [0.055, 0.060, 0.060],
    "gently_from_1.85": [TR] * 5 + [0.052, 0.056, 0.060],
    "slower_from_2.26": [TR] * 6 + [0.055, 0.060],
    # the walks' end (gap 4: the DS-walk is weak and rare): slower or faster neurons when slow
    "slow_060": [0.060, 0.055, 0.050] + [TR] * 5,
    "slow_070": [0.070, 0.060, 0.052] + [TR] * 5,
    "fast_040": [0.040, 0.043, 0.045] + [TR] * 5,
}
# slower neurons from 1.48 m/s up gave an LS-walk pattern at 1.34-1.62 m/s, a stiffer stance leg there
# gallops earlier (studies/stance_leg_path.py): both together, as (Tr path, stance leg gain path [N/m])
COMBINED = {
    "tr55_k1750": ([TR] * 4 + [0.055, 0.060, 0.060, 0.060], [1500] * 4 + [1750, 2000, 2250, 2500]),
    "tr55_k2000": ([TR] * 4 + [0.055, 0.060, 0.060, 0.060], [1500] * 4 + [2000, 2250, 2500, 2500]),
    "tr51_k1750": ([TR] * 4 + [0.051, 0.055, 0.058, 0.060], [1500] * 4 + [1750, 2000, 2250, 2500]),
    "tr51_k1500": ([TR] * 4 + [0.051, 0.055, 0.058, 0.060], [1500] * 6 + [2000, 2500]),
    # session 12: a softer stance leg at 1.48-1.85 m/s instead (it alone gave a DS-walk pattern there),
    # to cancel the slower neurons' LS pattern; Tr one value from 1.48 m/s up
    **{f"tr{int(t * 1000)}_k{k}": ([TR] * 4 + [t] * 4, [1500] * 4 + [k, k, 2000, 2500])
       for t in (0.055, 0.060) for k in (1500, 1250, 1000)},
    # and a shorter swing leg at 1.48-1.85 m/s (alone: a DS pattern near 1.15 m/s), (Tr, stance leg, swing leg)
    **{f"tr{int(t * 1000)}_swing{int(l * 1000)}": ([TR] * 4 + [t] * 4, [], [0.117] * 4 + [l, l, 0.106, 0.095])
       for t in (0.055, 0.060) for l in (0.112, 0.107)},
}
GRIDS = {
    "medium": (["faster", "fastest", "slower"], [1.08, 1.2, 1.3, 1.4, 1.48, 1.7, 1.85, 2.1, 2.4, 2.7]),
    "top": (["slower_from_1.85", "gently_from_1.85", "slower_from_2.26"],
            [1.3, 1.4, 1.48, 1.6, 1.7, 1.85, 2.0, 2.1, 2.26, 2.4, 2.55, 2.7]),
    "combined": (list(COMBINED), [1.08, 1.3, 1.48, 1.6, 1.7, 1.85, 2.0, 2.26, 2.4, 2.7]),
    "slow_end": (["slow_060", "slow_070", "fast_040"], [0.23, 0.35, 0.46, 0.74, 1.08]),
    "combined_soft": ([f"tr{t}_k{k}" for t in (55, 60) for k in (1500, 1250, 1000)], [1.3, 1.48, 1.6, 1.75, 1.9, 2.1]),
    "combined_swing": ([f"tr{t}_swing{l}" for t in (55, 60) for l in (112, 107)], [1.3, 1.48, 1.6, 1.75, 1.9, 2.1]),
}


def one(job: dict) -> dict:
    tr, kp, swing = (tuple(COMBINED[job["path"]]) + ([],))[:3] if job["path"] in COMBINED else (PATHS[job["path"]], [], [])
    trs = [f"speed_map.{i}.tr={v}" for i, v in enumerate(tr)] + \
        [f"speed_map.{i}.stance_length_kp={v}" for i, v in enumerate(kp)] + \
        [f"speed_map.{i}.swing_length_target={v}" for i, v in enumerate(swing)]
    return job_row(job, trs + ["feedback.k2=0.07"])


if __name__ == "__main__":
    args = study_args(GRIDS)
    paths, speeds = GRIDS[args.grid]
    seeds = range(6) if args.grid == "slow_end" else range(4)
    jobs = [dict(path=p, target=t, seed=s) for p, t, s in itertools.product(paths, speeds, seeds)]
    run_study(one, jobs, ["path", "target"], args.csv)
