"""Study: does the route through the speed parameters move the canter band (1.2-1.45 m/s)?

    python studies/speed_bands.py hip     [--csv F]   # stance hip target x gain at 1.48 and 1.85 m/s
    python studies/speed_bands.py steep   [--csv F]   # steeper targets, higher gains at 1.85 m/s
    python studies/speed_bands.py s_swing [--csv F]   # s x swing leg gain at 1.48 and 1.85 m/s

The paper's canters appear at 2.2 m/s and its gallops at 2.5 (trot at 1.1); on the shipped path
the canters sit at 1.24-1.44 m/s and the gallop sets in from 1.46 (docs/reproduction.md, section 6).
Each job changes one point of the shipped speed_map (configs/model.yaml) with a ``--set
speed_map.N.key=value`` override; the other points keep their values, so the start-up still
blends in from the slowest point. k2 = 0.07, seeds 0-3, 20 s episodes classified after 5 s.
"""
from __future__ import annotations

import itertools

import yaml

from quick import MODEL, run_overrides, run_study, study_args  # studies/ is the script's folder, hence on sys.path

POINT = {p["speed"]: i for i, p in enumerate(yaml.safe_load(MODEL.read_text())["speed_map"])}
PROBES = {
    "hip": [(1.48, {"stance_hip_target": t, "stance_hip_kp": kp}) for t, kp in
            itertools.product([-0.9, -1.1, -1.3], [7.0, 9.0, 11.0])]
           + [(1.85, {"stance_hip_target": t, "stance_hip_kp": kp}) for t, kp in
              itertools.product([-1.0, -1.2, -1.4], [8.0, 10.0, 13.0])],
    # the one setting above that canters at 2.4 m/s is steep: go further
    "steep": [(1.85, {"stance_hip_target": t, "stance_hip_kp": kp}) for t, kp in
              itertools.product([-1.2, -1.4, -1.6, -1.8], [11.0, 13.0, 15.0, 17.0, 19.0])],
    # a larger tonic input and a stiffer swing leg favour the trot (studies/top_speed_levers.py);
    # swing_length_kp is not in the shipped map, so it is set at every point (one value)
    "s_swing": [(t, {"s": s, "@swing_length_kp": kp}) for t, kp, s in
                itertools.product([1.48, 1.85], [1860, 3000, 4500], [1.71, 2.0])],
}


def overrides(target: float, values: dict) -> list[str]:
    ov = []
    for key, v in values.items():
        if key.startswith("@"):   # a parameter the map does not name: one value at every speed
            ov.append(f"pd.swing.length_kp={v}" if key == "@swing_length_kp" else f"{key[1:]}={v}")
        else:
            ov.append(f"speed_map.{POINT[target]}.{key}={v}")
    return ov


def one(job: dict) -> dict:
    row = run_overrides(overrides(job["target"], job["values"])
                        + [f"speed={job['target']}", f"seed={job['seed']}", "feedback.k2=0.07", "duration=20"])
    row.update(target=job["target"], seed=job["seed"], changes=str(job["values"]))
    return row


if __name__ == "__main__":
    args = study_args(PROBES)
    jobs = [dict(target=t, values=v, seed=seed) for t, v in PROBES[args.grid] for seed in [0, 1, 2, 3]]
    run_study(one, jobs, ["target", "changes"], args.csv)
