"""The top speed point against Fig. 2's pitch: can the k2 = 0 trot pitch more at the top than at
medium speed and keep the unusual canters there? (docs/reproduction.md, section 6, gap 1, session 12)

    python studies/top_pitch.py hip_swing   # stance hip (target, gain) x swing leg gain x Tr, 2.7 m/s
    python studies/top_pitch.py legs        # + the top's swing leg length and stance leg gain
    python studies/top_pitch.py between     # the candidates at 2.4, 2.55 and 2.7 m/s, seeds 0-5
    python studies/top_pitch.py legs --csv /tmp/legs.csv
    gaitsim sweep configs/paper.yaml $(python studies/top_pitch.py sets D) --out results/cand_topD   # C or D

Each setting moves only the top point (speed_map.7, 2.70 m/s). Tr and the swing leg gain are
speed parameters the shipped path holds fixed; setting them at the top means giving every point
a value (the config requires it), the shipped one below the top. Per setting: one k2 = 0 episode
(seed 0: its pitch half peak-to-peak, 1x and 2x parts, flight, mean pitch) and k2 = 0.07 episodes
(seeds 0-3, or 0-5: gait, '~' not steady, lags, tilts of both pairs, mean pitch). Medium speed for
comparison: the main job's k2 = 0 trots pitch 0.40-0.47 deg at 1.08-1.85 m/s.
"""
from __future__ import annotations

import itertools
import sys
from multiprocessing import get_context

import pandas as pd

from quick import run_overrides, study_args

N_POINTS, TOP = 8, 7
SHIPPED = dict(tr=0.0473, swk=1860, ht=-1.10, hk=17.0, swl=0.095, slk=2500)
CANDIDATE_C = dict(SHIPPED, swk=3400, ht=-0.90, hk=23.0)
CANDIDATE_D = dict(SHIPPED, swk=3400, ht=-0.85, hk=24.5, swl=0.100, slk=3500)


def overrides(s: dict) -> list[str]:
    """The override set that gives the top point the setting ``s`` (every other point shipped)."""
    per_point = [f"speed_map.{i}.tr={SHIPPED['tr'] if i < TOP else s['tr']}" for i in range(N_POINTS)]
    per_point += [f"speed_map.{i}.swing_length_kp={SHIPPED['swk'] if i < TOP else s['swk']}" for i in range(N_POINTS)]
    return per_point + [f"speed_map.{TOP}.stance_hip_target={s['ht']}", f"speed_map.{TOP}.stance_hip_kp={s['hk']}",
                        f"speed_map.{TOP}.swing_length_target={s['swl']}",
                        f"speed_map.{TOP}.stance_length_kp={s['slk']}"]


def one(job: dict) -> dict:
    row = run_overrides(overrides(job) + [f"speed={job['speed']}", f"seed={job['seed']}",
                                          f"feedback.k2={job['k2']}", "duration=20"])
    row.update(job)
    return row


GRIDS = {
    "hip_swing": ([dict(SHIPPED, ht=h, hk=k, swk=w, tr=t)
                   for (h, k), w, t in itertools.product(((-1.10, 17.0), (-0.95, 21.0), (-0.90, 23.0), (-0.85, 24.5),
                                                          (-0.80, 26.0)), (1860, 2600, 3400, 4200),
                                                         (0.043, 0.0473, 0.053))], [2.7], range(4)),
    "legs": ([dict(SHIPPED, ht=h, hk=k, swk=w, swl=l, slk=sk)
              for (h, k), w, l, sk in itertools.product(((-0.85, 24.5), (-0.80, 26.0)), (2600, 3400),
                                                        (0.095, 0.100, 0.105, 0.110), (2500, 3000, 3500))], [2.7], range(4)),
    "between": ([SHIPPED, CANDIDATE_C, CANDIDATE_D], [2.4, 2.55, 2.7], range(6)),
}
KEYS = ["tr", "swk", "ht", "hk", "swl", "slk", "speed"]


def table(df: pd.DataFrame) -> pd.DataFrame:
    df = df.assign(g=df.gait.where(df.steady, "~" + df.gait.astype(str)).where(df.status == "ok", "FELL"))
    rows = []
    for k, x in df.groupby(KEYS):
        z, f = x[x.k2 == 0].iloc[0], x[x.k2 > 0].sort_values("seed")
        rows.append(dict(zip(KEYS, k),
                         k2_0=f"{z.g} amp {57.3 * z.pitch_amplitude:.2f} 1x {57.3 * z.pitch_1x:.2f} "
                              f"2x {57.3 * z.pitch_2x:.2f} flight {z.flight_fraction:.2f} mean {57.3 * z.pitch_mean:.2f}",
                         k2_007=" ".join(f.g.str.replace("U-canter-", "U")),
                         lags=" ".join(f"{a:+.3f}/{b:+.3f}" for a, b in zip(f.lag1, f.lag2)),
                         tilts=" ".join(f"{p[0]}{q[0]}" for p, q in zip(f.tilt_pair1.astype(str), f.tilt_pair2.astype(str))),
                         mean=f"{57.3 * f.pitch_mean.mean():.2f}"))
    return pd.DataFrame(rows)


if __name__ == "__main__":
    if sys.argv[1:2] == ["sets"]:   # the candidate as --set arguments for a whole sweep
        print(" ".join(f"--set {o}" for o in overrides({"C": CANDIDATE_C, "D": CANDIDATE_D}[sys.argv[2]])))
        sys.exit(0)
    args = study_args(GRIDS)
    settings, speeds, seeds = GRIDS[args.grid]
    jobs = [dict(s, speed=v, seed=0, k2=0.0) for s in settings for v in speeds]
    jobs += [dict(s, speed=v, seed=i, k2=0.07) for s in settings for v in speeds for i in seeds]
    with get_context("spawn").Pool(2) as pool:
        df = pd.DataFrame(pool.map(one, jobs, chunksize=1))
    if args.csv:
        df.to_csv(args.csv, index=False)
    pd.set_option("display.width", 300, "display.max_colwidth", 200, "display.max_rows", 500)
    print(table(df).to_string(index=False))
