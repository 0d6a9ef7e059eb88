"""Is it MuJoCo's sliding coupling that lets the medium trot's feet go? An intervention (gap 7, session 25).

    python studies/mujoco_friction_ref.py      # 12 episodes of 12 s and the sphere, about 15 s on 2 cores

studies/sliding_contact.py shows MuJoCo lifting a sphere pulled to slide (0.9 mm at its 2 ms contact); there the
lift falls 13-fold when the friction directions alone get a softer reference (``solreffriction`` 20 ms instead of
the contact's 2 ms), while the sphere still slides as Coulomb friction says. Here the same change is made on the
feet (``physics.mujoco_friction_timeconst``: explicit foot-ground contact pairs, the normal direction left at 2 ms) and the 1.08 m/s trot rerun, seeds 0-1
with k2 = 0.07 and seed 0 with k2 = 0: if the coupling is what ends the stance early, the duty factor should rise
towards the rigid engines' 0.56 and the flight fall. Also printed: the feet's slide over the whole stance and over its
last 20 ms (short airs filled, as ``foot_slip.py stances``), since softer friction lets a loaded foot creep.
"""
from __future__ import annotations

from multiprocessing import get_context

FRICTION_TIMECONSTS = [None, 0.002, 0.005, 0.02]   # s; None: no pairs (the shipped MuJoCo contact); 0.002: pairs, same reference
EPISODES = [(0, 0.07), (1, 0.07), (0, 0.0)]   # (seed, k2)


def sphere_lift(friction_timeconst: float | None) -> float:
    """The sphere of sliding_contact.py (2 ms contact), its rise in mm with the friction's own reference."""
    from sliding_contact import MASS, MU, RADIUS, STEP, mujoco_pull
    extra = f'solreffriction="{friction_timeconst} 1"' if friction_timeconst else ""
    xml = (f'<mujoco><option timestep="{STEP}" cone="elliptic" solver="Newton" iterations="50"/><worldbody>'
           '<geom name="g" type="plane" size="0 0 1" contype="0" conaffinity="0"/>'
           f'<body pos="0 0 {RADIUS}"><joint type="slide" axis="1 0 0"/><joint type="slide" axis="0 0 1"/>'
           f'<geom name="s" type="sphere" size="{RADIUS}" mass="{MASS}" contype="0" conaffinity="0"/></body>'
           f'</worldbody><contact><pair geom1="s" geom2="g" condim="3" friction="{MU} {MU} 0.005 0.0001 0.0001" '
           f'solref="0.002 1" {extra}/></contact></mujoco>')
    z, _, _, z0, _ = mujoco_pull(xml)
    return 1000 * (max(z0, *z) - z0)


def one(job) -> dict:
    tc, seed, k2 = job
    import numpy as np
    from foot_slip import stance_rows
    from gaitsim.analysis import summarize
    from gaitsim.config import load_config
    from gaitsim.episode import run_episode
    from quick import MODEL  # studies/ is the script's folder, hence on sys.path

    pairs = [] if tc is None else [f"physics.mujoco_friction_timeconst={tc}"]
    r = run_episode(load_config(MODEL, ["duration=12", "analysis.warmup=5", "speed=1.08", f"seed={seed}",
                                        f"feedback.k2={k2}", "physics.engine=mujoco", *pairs]))
    row = summarize(r.traces, r.attrs())
    feet = stance_rows(r.traces, r.attrs())
    return {"friction_ref_ms": "contact's (2)" if tc is None else f"{1000 * tc:g}", "seed": seed, "k2": k2,
            "gait": row["gait"], "duty": row["duty_factor"], "flight": row["flight_fraction"],
            "slide_mm": 1000 * np.median([f["slide"] for f in feet]),
            "last_20ms_mm": 1000 * np.median([f["slide_last"] for f in feet])}


if __name__ == "__main__":
    import pandas as pd
    for tc in FRICTION_TIMECONSTS:
        print(f"sphere, friction reference {tc or 'as the contact'}: rise {sphere_lift(tc):.3f} mm")
    with get_context("spawn").Pool(2) as pool:
        df = pd.DataFrame(pool.map(one, [(tc, s, k2) for tc in FRICTION_TIMECONSTS for s, k2 in EPISODES]))
    print(df.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
