"""Does a Bullet engine parameter let the medium trot's feet go? (gap 7, session 21)

    python studies/bullet_contact_params.py          # 34 episodes of 12 s, about 1 min on 2 cores
    python studies/bullet_contact_params.py webots   # Webots's default soft contact, 12 episodes (session 25)
    python studies/bullet_contact_params.py webots_bounce   # the same with Webots's bounce 0.5 above 0.01 m/s

In Bullet the 1.08 m/s trot's feet stay down under a 1-5 N load until their CPG lifts them, dragged forward by
18-21 mm, and the trot has no flight; in MuJoCo they leave 16-28 ms earlier, do not slide, and the trot flies
(docs/reproduction.md, section 6, gap 7). This reruns seed 0 at 1.08 m/s target, with and without load feedback,
under Bullet's solver and contact parameters one at a time (``pybullet.setPhysicsEngineParameter``, applied with
the body's own call), and under a restitution of the foot-ground contact (``pybullet.changeDynamics``, given to the
feet and the ground, each sqrt(e): Bullet multiplies the two, session 24): duty factor, flight and the feet's
median slide per contact (mm, fore / hind).

``webots``: the paper ran in Webots, whose default contact (ContactProperties: softERP 0.2, softCFM 0.001 m/(N s)
as ODE reads them; bounce 0.5 above 0.01 m/s) is soft and bouncy. ODE turns ERP and CFM at its step h into a spring
k = ERP / (h CFM) and a damper c = (1 - ERP) / CFM: c = 800 N s/m and k = 200 / h N/m. The paper's step is not
known (Webots's default basicTimeStep is 32 ms), so h = 1, 2, 4, 8, 16 and 32 ms. ``webots_bounce`` adds the
bounce (restitution 0.5, Bullet's threshold at 0.01 m/s): in Bullet the soft contact and the restitution together
give, at every h, seed 0's rigid, bounceless numbers (duty 0.558-0.560, slides 17.4-17.9 / 20.7-20.8 mm; session
25), which reads as one of the two settings not taking effect rather than as a contact law.
"""
from __future__ import annotations

import json
from multiprocessing import get_context

import pandas as pd

from quick import run_overrides  # studies/ is the script's folder, hence on sys.path

PARAMETERS = [{}, {"enableConeFriction": 0}, {"enableConeFriction": 1}, {"frictionERP": 0.8}, {"contactERP": 0.8},
              {"erp": 0.8}, {"contactSlop": 0.0}, {"restitutionVelocityThreshold": 0.0}, {"useSplitImpulse": 0},
              {"warmStartingFactor": 0.0}, {"solverResidualThreshold": 1e-9}]
# restitution of the foot-ground contact, e (not an engine parameter: set on the feet and the ground)
# (Bullet ignores it below an impact speed of restitutionVelocityThreshold, 0.2 m/s by default: also without one)
RESTITUTION = ([{"restitution": e} for e in (0.2, 0.5, 0.8)]
               + [{"restitution": e, "restitutionVelocityThreshold": 0.0} for e in (0.2, 0.5, 0.8)])
EPISODES = ("speed=1.08 duration=12 seed=0", "speed=1.08 duration=12 seed=0 feedback.k2=0")
WEBOTS_STEPS = (0.001, 0.002, 0.004, 0.008, 0.016, 0.032)   # s: the Webots step h that ERP and CFM are read at
WEBOTS = [{"webots_step": h} for h in WEBOTS_STEPS]
WEBOTS_BOUNCE = [{"webots_step": h, "restitution": 0.5, "restitutionVelocityThreshold": 0.01} for h in WEBOTS_STEPS]


def webots_contact(h: float, erp: float = 0.2, cfm: float = 0.001) -> list[str]:
    """The overrides of Webots's default soft contact read at ODE step ``h``: k = ERP / (h CFM), c = (1 - ERP) / CFM."""
    return [f"physics.contact_stiffness={erp / (h * cfm):g}", f"physics.contact_damping={(1 - erp) / cfm:g}"]


def one(job: tuple[dict, str]) -> dict:
    extra, overrides = job
    import pybullet as pb
    original = getattr(pb, "_gaitsim_original_set", None) or pb.setPhysicsEngineParameter
    pb._gaitsim_original_set = original          # a pool worker runs several jobs: wrap the originals only
    original_dyn = getattr(pb, "_gaitsim_original_dyn", None) or pb.changeDynamics
    pb._gaitsim_original_dyn = original_dyn
    engine = {k: v for k, v in extra.items() if k not in ("restitution", "webots_step")}
    e = extra.get("restitution")

    def with_extra(**kw):
        return original(**kw, **engine) if "fixedTimeStep" in kw else original(**kw)   # the body's own call

    def with_restitution(*args, **kw):   # the body sets friction on exactly the feet and the ground
        return original_dyn(*args, **kw, restitution=e ** 0.5) if e and "lateralFriction" in kw else \
            original_dyn(*args, **kw)
    pb.setPhysicsEngineParameter, pb.changeDynamics = with_extra, with_restitution
    soft = webots_contact(extra["webots_step"]) if "webots_step" in extra else []
    r = run_overrides(overrides.split() + soft)
    return {"parameter": json.dumps(extra) if extra else "(shipped)", "k2": 0.0 if "k2=0" in overrides else 0.07,
            "gait": r["gait"], "speed": r["speed"], "duty": r["duty_factor"], "flight": r["flight_fraction"],
            "slide_fore_mm": 1000 * r["foot_slide_fore"], "slide_hind_mm": 1000 * r["foot_slide_hind"]}


if __name__ == "__main__":
    import sys
    settings = {"webots": WEBOTS, "webots_bounce": WEBOTS_BOUNCE}.get(" ".join(sys.argv[1:]), PARAMETERS + RESTITUTION)
    jobs = [(p, e) for p in settings for e in EPISODES]
    with get_context("spawn").Pool(2) as pool:
        df = pd.DataFrame(pool.map(one, jobs))
    print(df.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
