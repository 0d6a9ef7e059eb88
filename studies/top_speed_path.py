"""Study: does the gait at the top speed follow the speed-parameter path or the speed reached?

    python studies/top_speed_path.py      # 64 episodes, about 1 min on 2 cores

A two-point speed map (the slowest point, and one top point of stance hip target T and gain K) at
k2 = 0 and 0.07, seeds 0-1. Result in docs/reproduction.md, section 6.
"""
import itertools
from multiprocessing import get_context

import pandas as pd

from quick import run_overrides  # studies/ is the script's folder, hence on sys.path


def one(job):
    T, K, k2, seed = job
    ov = [f"speed_map=[{{speed: 0.23, stance_hip_target: -0.30, stance_hip_kp: 4.0}}, "
          f"{{speed: 3.0, stance_hip_target: {T}, stance_hip_kp: {K}}}]",
          "speed=3.0", f"feedback.k2={k2}", f"seed={seed}", "duration=20"]
    row = run_overrides(ov)
    row.update(T=T, K=K, k2=k2, seed=seed)
    return row


if __name__ == "__main__":
    jobs = list(itertools.product([-1.05, -1.15, -1.25, -1.35], [11, 13, 15, 19], [0, 0.07], [0, 1]))
    with get_context("spawn").Pool(2) as p:
        df = pd.DataFrame(p.map(one, jobs, chunksize=2))
    pd.set_option("display.width", 250)
    print(df[["T","K","k2","seed","status","speed","flight_fraction","lag1","lag2","gait","steady","pitch_amplitude","leg_body"]].to_string(float_format=lambda v: f"{v:.3f}"))
