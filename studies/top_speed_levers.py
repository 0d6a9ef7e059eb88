"""Study: can the other speed parameters keep the gallop at the top of the speed range?

    python studies/top_speed_levers.py top      # 192 episodes, about 2 min on 2 cores
    python studies/top_speed_levers.py path     # 270 episodes, about 3 min
    python studies/top_speed_levers.py medium   # 120 episodes, about 1.5 min
    python studies/top_speed_levers.py low      # 56 episodes, under 1 min
    ... --csv F.csv                              # also write every row

Each grid moves speed parameters that the speed path before this study kept fixed (the tonic
input s, the stance leg gain, the swing leg length target and gain) on that path
(``quick.HIP_ONLY_MAP``: only the stance hip target and gain vary with speed). A value applies at
every speed of the episode, start-up included. One row per (grid point, k2), seeds side by side.

- top: the two top targets (2.43, 2.72 m/s), k2 = 0.07, seeds 0-1, s x swing leg x stance leg gain.
- path: targets 1.85-2.43 m/s, s 1.2-1.71 x stance leg gain 1500-2500 x swing leg 0.095/0.117 m,
  k2 = 0.07 seeds 0-3 and k2 = 0 seed 0.
- medium: targets 1.3-2.14 m/s with a larger s (2.1-3.0), stance leg gain 1500/2000.
- low: s = 1.45 at every target up to 1.48 m/s, seeds 0-5 (does a low s everywhere do?).

These grids chose the top of the shipped speed path (configs/model.yaml); the results are in
docs/reproduction.md, section 6.
"""
import itertools

from quick import HIP_ONLY_MAP, run_overrides, run_study, study_args  # studies/ is on sys.path


def _grid(speeds, s, stance_kp, swing_l, swing_kp, k2_seeds):
    return [dict(zip(["speed", "cpg.s", "pd.stance.length_kp", "pd.swing.length_target",
                      "pd.swing.length_kp", "feedback.k2", "seed"], v + (k2, seed)))
            for k2, seeds in k2_seeds for seed in seeds
            for v in itertools.product(speeds, s, stance_kp, swing_l, swing_kp)]


GRIDS = {
    "top": _grid([2.43, 2.72], [1.2, 1.45, 1.71, 2.1], [1500, 2500], [0.095, 0.117, 0.14], [1860, 3000],
                 [(0.07, [0, 1])]),
    "path": _grid([1.85, 2.14, 2.43], [1.2, 1.45, 1.71], [1500, 2000, 2500], [0.095, 0.117], [1860],
                  [(0.07, [0, 1, 2, 3]), (0.0, [0])]),
    "medium": _grid([1.3, 1.48, 1.85, 2.14], [2.1, 2.5, 3.0], [1500, 2000], [0.117], [1860],
                    [(0.07, [0, 1, 2, 3]), (0.0, [0])]),
    "low": _grid([0.23, 0.46, 0.74, 1.08, 1.2, 1.3, 1.4, 1.48], [1.45], [1500], [0.117], [1860],
                 [(0.07, [0, 1, 2, 3, 4, 5]), (0.0, [0])]),
}
LEVERS = ["target", "cpg.s", "pd.stance.length_kp", "pd.swing.length_target", "pd.swing.length_kp", "feedback.k2"]


def one(job: dict) -> dict:
    row = run_overrides([HIP_ONLY_MAP] + [f"{k}={v}" for k, v in job.items()] + ["duration=20"])
    row.update({("target" if k == "speed" else k): v for k, v in job.items()})  # "speed" is the measured one
    return row


if __name__ == "__main__":
    args = study_args(GRIDS)
    run_study(one, GRIDS[args.grid], LEVERS, args.csv, chunksize=4)
