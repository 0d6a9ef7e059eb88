"""Does MuJoCo's contact impedance let the medium trot fly? (gap 7, session 25)

    python studies/mujoco_solimp.py     # 12 episodes of 12 s, about 15 s on 2 cores

MuJoCo's soft contact enforces a fraction d of each constraint, d growing from solimp[0] to solimp[1] over
solimp[2] m of penetration (default 0.9, 0.95, 0.001). Not a config key: the foot and ground geoms' solimp is set
on a MujocoBody after it is built. The 1.08 m/s trot, seeds 0-1 with k2 = 0.07 and seed 0 with k2 = 0: duty factor
and flight (docs/reproduction.md, section 2, a third engine).
"""
from __future__ import annotations

from multiprocessing import get_context

SOLIMPS = [None, (0.99, 0.99, 0.001), (0.5, 0.95, 0.001), (0.9, 0.95, 0.01)]   # None: MuJoCo's default
EPISODES = [(0, 0.07), (1, 0.07), (0, 0.0)]   # (seed, k2)


def one(job) -> dict:
    solimp, seed, k2 = job
    import gaitsim.body_mujoco as bm
    from gaitsim.analysis import summarize
    from gaitsim.config import load_config
    from gaitsim.episode import run_episode
    from quick import MODEL  # studies/ is the script's folder, hence on sys.path

    class WithSolimp(bm.MujocoBody):
        def __init__(self, cfg):
            super().__init__(cfg)
            if solimp is not None:
                self.model.geom_solimp[:, :3] = solimp
    bm.MujocoBody = WithSolimp   # gaitsim.episode imports it from the module when the episode starts
    r = run_episode(load_config(MODEL, ["duration=12", "analysis.warmup=5", "speed=1.08", f"seed={seed}",
                                        f"feedback.k2={k2}", "physics.engine=mujoco"]))
    row = summarize(r.traces, r.attrs())
    return {"solimp": "default" if solimp is None else str(solimp), "seed": seed, "k2": k2, "gait": row["gait"],
            "duty": row["duty_factor"], "flight": row["flight_fraction"]}


if __name__ == "__main__":
    import pandas as pd
    with get_context("spawn").Pool(2) as pool:
        df = pd.DataFrame(pool.map(one, [(s, seed, k2) for s in SOLIMPS for seed, k2 in EPISODES]))
    print(df.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
