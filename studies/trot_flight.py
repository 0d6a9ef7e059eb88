"""Flight in the medium-speed trot (docs/reproduction.md, section 6, gap 7; summary row 2b).

The paper's trot at 1.1 m/s has flight phases (Fig. 3c caption); the shipped model's k2 = 0.07
trot at 1.03 m/s has none (duty 0.56). One speed parameter of the 1.08 m/s point moved at a time
(and the swing leg gain, held at every speed), k2 = 0.07 seeds 0-3 and k2 = 0 seed 0, 20 s each:

    python studies/trot_flight.py [one] [--csv F]   # 35 episodes, about 1 min on 2 cores
    python studies/trot_flight.py with_hip          # stance leg 2000/2500 N/m x stance hip target
                                                    # -0.55/-0.75/-0.95 rad x gain 7/9 N m/rad at the
                                                    # 1.08 m/s point, k2 = 0.07 seeds 0-1 and k2 = 0
                                                    # seed 0: 36 episodes, about 1 min
    python studies/trot_flight.py more              # Tr / swing leg length at the 1.08 m/s point, the
                                                    # stance leg's length target / damping: 35 episodes
    python studies/trot_flight.py damping           # stance leg damping 15-40 N s/m, seeds 0-5: 35 episodes
"""
from __future__ import annotations

import argparse
from multiprocessing import get_context

import pandas as pd

from quick import run_overrides  # studies/ is the script's folder, hence on sys.path

ONE_AT_A_TIME = {
    "shipped": [],
    "stance leg 2500": ["speed_map.3.stance_length_kp=2500"],
    "stance leg 3500": ["speed_map.3.stance_length_kp=3500"],
    "swing leg kp 3000": ["pd.swing.length_kp=3000"],
    "stance hip kp 12": ["speed_map.3.stance_hip_kp=12"],
    "s 2.0": ["speed_map.3.s=2.0"],
    "s 2.5": ["speed_map.3.s=2.5"],
}


WITH_HIP = {f"stance leg {kp}, hip {tgt} / {hkp}": [f"speed_map.3.stance_length_kp={kp}",
                                                    f"speed_map.3.stance_hip_target={tgt}",
                                                    f"speed_map.3.stance_hip_kp={hkp}"]
            for kp in (2000, 2500) for tgt in (-0.55, -0.75, -0.95) for hkp in (7.0, 9.0)}

def _tr_at_1p08(tr: float) -> list[str]:
    """Tr at the 1.08 m/s point only (index 3): a speed-map key must be given at every point, the
    others get the model's cpg.tr."""
    from quick import MODEL
    from gaitsim.config import load_config
    cfg = load_config(MODEL)
    assert cfg.speed_map[3].speed == 1.08, "the 1.08 m/s point moved: update this study"
    return [f"speed_map.{i}.tr={tr if i == 3 else cfg.cpg.tr}" for i in range(len(cfg.speed_map))]


# session 14: the levers "one" left out: the neurons' speed (Tr) and the swing leg's length at the
# 1.08 m/s point, and two fixed leg parameters (the stance leg's length target and damping)
MORE = {
    "shipped": [],
    "Tr 0.040 at 1.08": _tr_at_1p08(0.040),
    "Tr 0.055 at 1.08": _tr_at_1p08(0.055),
    "swing leg 0.105 m": ["speed_map.3.swing_length_target=0.105"],
    "swing leg 0.130 m": ["speed_map.3.swing_length_target=0.130"],
    "stance leg target 0.200 m": ["pd.stance.length_target=0.200"],
    "stance leg damping 20": ["pd.stance.length_kd=20"],
}
# "more" found a first flight with the stance leg damped 20 instead of 40 N s/m: around it
DAMPING = {f"stance leg damping {kd}": [f"pd.stance.length_kd={kd}"] for kd in (15, 20, 25, 30, 40)}
GRIDS = {"one": (ONE_AT_A_TIME, range(4)), "with_hip": (WITH_HIP, range(2)), "more": (MORE, range(4)),
         "damping": (DAMPING, range(6))}


def one(job: tuple[list[str], str, float, int]) -> dict:
    overrides, name, k2, seed = job
    row = run_overrides(overrides + [f"feedback.k2={k2}", "speed=1.08", f"seed={seed}", "duration=20"])
    row.update(variant=name, k2=k2, seed=seed)
    return row


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("grid", nargs="?", default="one", choices=sorted(GRIDS))
    ap.add_argument("--csv")
    args = ap.parse_args()
    variants, seeds = GRIDS[args.grid]
    jobs = ([(ov, v, 0.07, s) for v, ov in variants.items() for s in seeds]
            + [(ov, v, 0.0, 0) for v, ov in variants.items()])
    with get_context("spawn").Pool(2) as pool:
        df = pd.DataFrame(pool.map(one, jobs, chunksize=2))
    if args.csv:
        df.to_csv(args.csv, index=False)
    g = df.groupby(["variant", "k2"], sort=False).agg(
        gaits=("gait", " ".join), speed=("speed", "median"), duty=("duty_factor", "median"),
        flight=("flight_fraction", "median"), stride=("stride_period", "median"),
        pitch_mean=("pitch_mean", "median"), lag1=("lag1", "median"), lag2=("lag2", "median"))
    with pd.option_context("display.width", 200):
        print(g.round(3).to_string())


if __name__ == "__main__":
    main()
