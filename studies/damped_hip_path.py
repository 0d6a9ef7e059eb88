"""Study (session 17): a speed path for a less damped stance hip (gap 2's open lead, docs/reproduction.md).

    python studies/damped_hip_path.py plane [--csv F]   # stance hip target x gain at kd 0.5: speed and gait
    python studies/damped_hip_path.py top   [--csv F]   # the same plane with the shipped top's s and legs
    python studies/damped_hip_path.py ridge [--csv F]   # finer, between the trots and the canters
    python studies/damped_hip_path.py blend [--csv F]   # s and legs part of the way to the top's

With the stance hip's damping at 0.5 N m s/rad instead of 1 (`pd.stance.hip_kd`, `[supp?]`), every point of the
shipped speed path runs 1.6-1.9 times faster and the canters sit at the paper's 2.1-2.5 m/s, but out of order
(`studies/pd_constants.py stance_kd_map`). The stance hip's target and gain set the speed
(docs/modelling-choices.md), so a path re-tuned for the lower damping would pick, for each speed, one
(target, gain) pair. This maps the plane: each job changes the shipped map's 1.08 m/s point (index 3) and runs at
that target, so the start-up still blends in from the slowest point; k2 = 0 (seed 0) gives the point's speed,
k2 = 0.07 (seeds 0-1) its gait. "top" sets that point's s, stance leg and swing leg to the shipped 2.70 m/s
point's (1.45, 2500 N/m, 0.095 m).
"""
from __future__ import annotations

import itertools

import yaml

from quick import MODEL, run_study, setting_row, study_args

KD = "pd.stance.hip_kd=0.5"
TARGETS = [-0.3, -0.45, -0.6, -0.75, -0.9, -1.05, -1.2]
GAINS = [2.0, 3.0, 4.0, 6.0, 8.0, 10.0, 13.0]


def hip(target: float, gain: float, extra: str = "") -> str:
    """The override set of one job: kd 0.5 and the 1.08 m/s point's stance hip (and ``extra``)."""
    return f"{KD} speed_map.3.stance_hip_target={target} speed_map.3.stance_hip_kp={gain} {extra}".strip()


_MAP = yaml.safe_load(MODEL.read_text())["speed_map"]
MID, TOP = _MAP[3], _MAP[-1]   # the shipped 1.08 and 2.70 m/s points


def blend(f: float) -> str:
    """The 1.08 m/s point's s and legs a fraction ``f`` of the way from the shipped mid-speed values to the top's."""
    return " ".join(f"speed_map.3.{k}={MID[k] + f * (TOP[k] - MID[k]):.4g}"
                    for k in ("s", "stance_length_kp", "swing_length_target"))


GRIDS = {
    "plane": [hip(t, k) for t, k in itertools.product(TARGETS, GAINS)],
    "top": [hip(t, k, blend(1.0)) for t, k in itertools.product(TARGETS, GAINS)],
    # the ridge between the trots and the canters at s = 1.71, finer
    "ridge": [hip(t, k) for t, k in itertools.product([-0.6, -0.675, -0.75, -0.825, -0.9, -0.975, -1.05],
                                                      [9.0, 10.0, 11.0, 12.0, 13.0, 14.0])],
    # the canters' and gallops' hip settings with s and the legs part of the way to the top's
    "blend": [hip(t, k, blend(f)) for (t, k), f in
              itertools.product([(-0.9, 10.0), (-1.05, 10.0), (-1.05, 8.0), (-0.75, 13.0)], [0.25, 0.5, 0.75])],
}

if __name__ == "__main__":
    args = study_args(GRIDS)
    jobs = [dict(setting=c, k2=k2, target=1.08, seed=s) for c in GRIDS[args.grid]
            for k2, s in [(0.0, 0), (0.07, 0), (0.07, 1)]]
    run_study(setting_row, jobs, ["setting", "k2"], args.csv)
