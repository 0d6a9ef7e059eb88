"""Study: where do the gait bands sit on other bodies (on the shipped speed path)?

    python studies/body_bands.py coarse [--csv F]   # hips x torso length, k2 = 0.07, seeds 0-1, about 2 min
    python studies/body_bands.py edge   [--csv F]   # the bodies that trot past 1.45 m/s, finely over their edge
    python studies/body_bands.py wide   [--csv F]   # hips +-0.18-0.24 m on short torsos
    python studies/body_bands.py h15    [--csv F]   # hips +-0.15 m: its canter band and top, seeds 0-11
    python studies/body_bands.py narrow [--csv F]   # hips +-0.10/0.11 m: the other side of the trade

On the shipped body the canters sit at 1.24-1.44 m/s and the gallops set in from 1.46, where the
paper has 2.2 and 2.5 m/s (docs/reproduction.md, section 6): the bands follow the measured speed,
not the route through the speed parameters (studies/speed_bands.py). This asks the body instead:
the hip spacing and the torso length (pitch inertia) on the shipped speed path, and at which
measured speed each body leaves the trot. Each body is a `model.geometry` override (docs/config.md).
"""
from __future__ import annotations

import itertools

from quick import job_row, run_study, study_args  # studies/ is the script's folder, hence on sys.path

GRIDS = {   # (hip_x, torso_length) m, target speeds, seeds
    "coarse": (list(itertools.product([0.12, 0.15, 0.18], [0.36, 0.50, 0.64])),
               [0.74, 1.08, 1.3, 1.48, 1.85, 2.1, 2.4, 2.7], [0, 1]),
    "edge": ([(0.15, 0.50), (0.15, 0.64), (0.18, 0.36), (0.18, 0.50), (0.18, 0.64)],
             [1.5, 1.6, 1.7, 1.8, 1.9, 2.0, 2.1], [0, 1, 2, 3]),
    # wider hips on a short torso moved the edge up (hips +-0.18 m on 0.36 m: canters at 1.8 m/s)
    "wide": ([(0.18, 0.36), (0.21, 0.42), (0.24, 0.48)], [1.08, 1.48, 1.7, 1.85, 2.0, 2.2, 2.4, 2.7], [0, 1]),
    "h15": ([(0.15, 0.50)], [1.5, 1.55, 1.6, 1.65, 2.0, 2.4, 2.7], list(range(12))),
    # the unusual canters belong to the narrow hips (+-0.12 m; none at +-0.13-0.15): narrower still
    "narrow": ([(0.10, 0.50), (0.11, 0.50)], [0.23, 0.35, 0.74, 1.08, 1.2, 1.3, 1.4, 1.48, 1.85, 2.1, 2.4, 2.7],
               [0, 1, 2, 3]),
}


def one(job: dict) -> dict:
    return job_row(job, [f"model.geometry.hip_x={job['hip_x']}", f"model.geometry.torso_length={job['torso_length']}",
                         "feedback.k2=0.07"])


if __name__ == "__main__":
    args = study_args(GRIDS)
    bodies, speeds, seeds = GRIDS[args.grid]
    jobs = [dict(hip_x=h, torso_length=L, target=t, seed=s)
            for (h, L), t, s in itertools.product(bodies, speeds, seeds)]
    run_study(one, jobs, ["hip_x", "torso_length", "target"], args.csv)
