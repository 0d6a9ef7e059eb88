"""Study: the leg's length, the scale model-notes.md calls "the main unknown".

    python studies/leg_length.py k2_0  [--csv F]   # k2 = 0, seed 0: speeds, the trot, the body rhythm (gap 1)
    python studies/leg_length.py gaits [--csv F]   # k2 = 0.07, seeds 0-1: the gait bands (gap 2)
    python studies/leg_length.py k1_k2_0|k1_gaits [--csv F]   # the same with a larger hip feedback gain k1

The recovered leg-length targets (130 mm stance, 57 mm swing) are read as slider positions on a
leg whose fixed part (hip to slider, slider to foot) is 60 mm, so the stance leg is 0.19 m hip to
foot. The fixed part is our choice. Here it grows by `extra` (0-100 mm): the same slider positions,
hence the same 73 mm swing retraction and the same speed path, on a longer leg. At the same hip
angles a longer leg steps further, so every measured speed rises; the question is whether the gait
boundaries rise with it (the paper's canters at 2.2 m/s, gallops at 2.5; ours at 1.24-1.44 and from
1.46 m/s) and whether the k2 = 0 pitch rhythm changes. Body, controller, k2 and every other speed
parameter are the shipped ones.
"""
from __future__ import annotations

import itertools

from quick import job_row, run_study, study_args  # studies/ is the script's folder, hence on sys.path

SWING = [0.117, 0.117, 0.117, 0.117, 0.117, 0.117, 0.106, 0.095]   # shipped speed_map swing_length_target, m
EXTRA = [0.0, 0.03, 0.06, 0.10]                                     # m added to the leg's fixed part
SPEEDS = [0.23, 0.74, 1.08, 1.48, 1.85, 2.26, 2.7]
GAIT_SPEEDS = [0.23, 0.35, 0.74, 1.08, 1.2, 1.3, 1.4, 1.48, 1.85, 2.1, 2.4, 2.7]
# a longer leg runs nose-up, a larger hip feedback gain k1 nose-down (studies/cpg_constants.py): together
K1 = [(0.02, 3.25), (0.03, 3.25), (0.03, 3.5)]                      # (extra m, k1)
GRIDS = {   # (extra, k1) pairs, k2, seeds, target speeds
    "k2_0": ([(e, 3.0) for e in EXTRA], 0.0, [0], SPEEDS),
    "gaits": ([(e, 3.0) for e in EXTRA], 0.07, [0, 1], GAIT_SPEEDS),
    "k1_k2_0": (K1, 0.0, [0], SPEEDS),
    "k1_gaits": (K1, 0.07, [0, 1], GAIT_SPEEDS),
}


def leg_overrides(extra: float) -> list[str]:
    """The body and length targets of a leg ``extra`` m longer in its fixed part."""
    # the swing length target is a speed parameter: the map's points carry it (pd.swing.length_target is shadowed)
    return ([f"model.geometry.upper_length={0.04 + extra:.4f}", f"pd.stance.length_target={0.19 + extra:.4f}"]
            + [f"speed_map.{i}.swing_length_target={v + extra:.4f}" for i, v in enumerate(SWING)])


def one(job: dict) -> dict:
    return job_row(job, leg_overrides(job["extra"]) + [f"feedback.k1={job['k1']}"])


if __name__ == "__main__":
    args = study_args(GRIDS)
    legs, k2, seeds, speeds = GRIDS[args.grid]
    jobs = [dict(extra=e, k1=k1, k2=k2, target=t, seed=s) for (e, k1), t, s in itertools.product(legs, speeds, seeds)]
    run_study(one, jobs, ["extra", "k1", "target"], args.csv)
