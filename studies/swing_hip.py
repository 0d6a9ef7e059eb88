"""Study: the swing hip's PD target and gain, one at a time (session 16; never moved before).

    python studies/swing_hip.py one [--csv F]     # target 1.0 / 1.15 / 1.45 rad, gain 5 / 10 N m/rad; k2 = 0.07 and 0

The swing hip drives the swinging leg forward towards 1.312 rad (75 deg) with 7.6 N m/rad (`[supp?]`, fixed
at every speed; not one of the paper's seven speed parameters). How far forward a leg swings sets where its
foot lands, so these set the touchdown angle, the stride and perhaps the posture the tilt rule reads.
Rows as in cpg_constants.py: each setting's gaits by seed and its medians.
"""
from __future__ import annotations

import itertools

from quick import job_row, run_study, study_args

SETTINGS = ["shipped", "pd.swing.hip_target=1.0", "pd.swing.hip_target=1.15", "pd.swing.hip_target=1.45",
            "pd.swing.hip_kp=5", "pd.swing.hip_kp=10"]
GRIDS = {   # settings, k2 values, seeds, target speeds
    "one": (SETTINGS, [0.07, 0.0], [0, 1, 2], [0.23, 1.08, 1.55, 2.7]),
}


def one(job: dict) -> dict:
    return job_row(job, [] if job["setting"] == "shipped" else job["setting"].split())


if __name__ == "__main__":
    args = study_args(GRIDS)
    settings, k2s, seeds, speeds = GRIDS[args.grid]
    jobs = [dict(setting=c, k2=k, target=t, seed=s) for c, k, t, s in itertools.product(settings, k2s, speeds, seeds)]
    run_study(one, jobs, ["setting", "k2", "target"], args.csv)
