"""Study: search body variants (Geometry fields x global config overrides) for steady canters.

    python studies/body_search.py                # the grid below, about 4 min on 2 cores
    python studies/body_search.py --csv out.csv  # also keep every episode's summary row

For each body: k2 = 0.07 episodes over the trot-gallop band, and a count of the episodes that hold
a canter of the paper's shape (steady, one pair split >= 0.08 of a stride, the other within 0.03).
A search tool, not a result: whatever it finds must then pass the whole configs/paper.yaml.
"""
from __future__ import annotations

import argparse
import itertools
import tempfile
from multiprocessing import get_context
from pathlib import Path

import pandas as pd

from gaitsim.model import Geometry, quadruped_urdf
from quick import HIP_ONLY_MAP, run_overrides  # studies/ is the script's folder, hence on sys.path

GEOMETRY = {"hip_x": [0.12, 0.15, 0.18], "torso_length": [0.36, 0.50]}
CONFIG = {"pd.stance.length_kp": [1500, 1970, 2500]}
SPEEDS = [1.3, 1.45, 1.6, 1.75, 1.9]
SEEDS = [0, 1, 2, 3]


def one(job: tuple[str, list[str]]) -> dict:
    body, overrides = job
    row = run_overrides(overrides)
    row["body"] = body
    row["overrides"] = " ".join(overrides)
    return row


def canter_shaped(row) -> bool:
    lags = sorted([abs(row.lag1), abs(row.lag2)])
    return bool(row.steady) and "canter" in row.gait and not row.gait.startswith("U") \
        and lags[0] <= 0.03 and lags[1] >= 0.08


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--csv")
    args = ap.parse_args()
    tmp = Path(tempfile.mkdtemp(prefix="gaitsim_bodies_"))
    jobs = []
    gkeys, ckeys = list(GEOMETRY), list(CONFIG)
    for gvals in itertools.product(*GEOMETRY.values()):
        g = Geometry(**dict(zip(gkeys, gvals)))
        urdf = tmp / ("_".join(f"{k}{v}" for k, v in zip(gkeys, gvals)) + ".urdf")
        urdf.write_text(quadruped_urdf(g))
        for cvals in itertools.product(*CONFIG.values()):
            body = " ".join(f"{k}={v}" for k, v in zip(gkeys + ckeys, gvals + cvals))
            # on the speed path of its time (only the stance hip target and gain vary with speed), where
            # pd.stance.length_kp acts at every speed; the shipped map gives it per point instead
            base = [HIP_ONLY_MAP, f"model.urdf={urdf}"] + [f"{k}={v}" for k, v in zip(ckeys, cvals)]
            for v, s in itertools.product(SPEEDS, SEEDS):
                jobs.append((body, base + [f"speed={v}", f"seed={s}", "duration=20"]))
    with get_context("spawn").Pool(2) as pool:
        df = pd.DataFrame(pool.map(one, jobs, chunksize=4))
    df["canter_shaped"] = df.apply(canter_shaped, axis=1)
    if args.csv:
        df.to_csv(args.csv, index=False)
    df["gait_s"] = df.gait.where(df.steady, df.gait + "?")
    out = df.groupby("body").agg(
        canters=("canter_shaped", "sum"), fell=("status", lambda s: int((s != "ok").sum())),
        gaits=("gait_s", lambda s: ", ".join(f"{k} {v}" for k, v in s.value_counts().items())))
    pd.set_option("display.width", 250, "display.max_colwidth", 160)
    print(out.sort_values("canters", ascending=False).to_string())


if __name__ == "__main__":
    main()
