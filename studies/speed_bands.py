"""Study: can a monotonic speed path keep the trot to about 2 m/s and put the canters near 2.2?

    python studies/speed_bands.py s_swing [--csv F]   # s x swing leg gain at 1.48 and 1.85 m/s
    python studies/speed_bands.py hip     [--csv F]   # stance hip target x gain there
    python studies/speed_bands.py paths   [--csv F]   # whole candidate paths, targets 1.08-2.7 m/s

The paper's canters appear at 2.2 m/s and its gallops at 2.5 (trot at 1.1); on the shipped path
the canters sit at 1.24-1.44 m/s and the gallop sets in from 1.46 (docs/reproduction.md, section 6).
A point of the shipped speed_map (configs/model.yaml) is changed by ``with_changes``; every other
point keeps its values, so the start-up still blends in from the slowest point.
"""
from __future__ import annotations

import argparse
import itertools
from multiprocessing import get_context

import pandas as pd
import yaml

from quick import MODEL, run_overrides  # studies/ is the script's folder, hence on sys.path

_MODEL = yaml.safe_load(MODEL.read_text())
SHIPPED = _MODEL["speed_map"]
# the values of the two speed parameters the shipped path keeps fixed (a map must name the same
# parameters at every point, so a change to one point spells them out at all of them)
FIXED = {"tr": _MODEL["cpg"]["tr"], "swing_length_kp": _MODEL["pd"]["swing"]["length_kp"]}


def speed_map_override(points: list[dict]) -> str:
    return "speed_map=[" + ", ".join("{" + ", ".join(f"{k}: {v}" for k, v in p.items()) + "}"
                                     for p in points) + "]"


def with_changes(changes: dict[float, dict]) -> list[dict]:
    """The shipped map with the points at the given speeds updated (new speeds are inserted)."""
    points = {p["speed"]: {**FIXED, **p} for p in SHIPPED}
    for speed, values in changes.items():
        base = points.get(speed) or dict(points[min(points, key=lambda v: abs(v - speed))], speed=speed)
        points[speed] = {**base, **values}
    return [points[v] for v in sorted(points)]


PROBES = {
    # the tonic input and the swing leg gain at the two points above the canter band
    "s_swing": [(t, {"swing_length_kp": kp, "s": s}) for t, kp, s in
                itertools.product([1.48, 1.85], [1860, 3000, 4500], [1.71, 2.0])],
    # the stance hip target and gain (the path's two main speed levers) at the same points
    "hip": [(1.48, {"stance_hip_target": t, "stance_hip_kp": kp}) for t, kp in
            itertools.product([-0.9, -1.1, -1.3], [7.0, 9.0, 11.0])]
           + [(1.85, {"stance_hip_target": t, "stance_hip_kp": kp}) for t, kp in
              itertools.product([-1.0, -1.2, -1.4], [8.0, 10.0, 13.0])],
    # steeper targets with higher gains (the one setting above that canters at 2.4 m/s)
    "steep": [(1.85, {"stance_hip_target": t, "stance_hip_kp": kp}) for t, kp in
              itertools.product([-1.2, -1.4, -1.6, -1.8], [11.0, 13.0, 15.0, 17.0, 19.0])],
}


def probe_jobs(name: str) -> list[dict]:
    return [dict(target=t, seed=seed, k2=0.07, changes={t: values})
            for t, values in PROBES[name] for seed in [0, 1, 2, 3]]


PATHS: dict[str, dict[float, dict]] = {}


def path_jobs() -> list[dict]:
    return [dict(target=t, seed=seed, k2=k2, path=name, changes=ch)
            for name, ch in PATHS.items() for t in [1.08, 1.48, 1.85, 2.26, 2.7]
            for k2, seeds in [(0.07, [0, 1, 2, 3]), (0.0, [0])] for seed in seeds]


def one(job: dict) -> dict:
    ov = [speed_map_override(with_changes(job["changes"])), f"speed={job['target']}",
          f"seed={job['seed']}", f"feedback.k2={job['k2']}", "duration=20"]
    row = run_overrides(ov)
    row.update({k: v for k, v in job.items() if k != "changes"})
    row["changes"] = str(job["changes"])
    return row


def side_by_side(df: pd.DataFrame, keys: list[str]) -> pd.DataFrame:
    df = df.assign(g=df.gait.where(df.steady, "~" + df.gait.astype(str)).where(df.status == "ok", "FELL"))
    return df.groupby(keys).apply(lambda x: pd.Series({
        "gaits by seed": " ".join(x.sort_values("seed").g), "speed": x.speed.median(),
        "pitch_1x_deg": 57.2958 * x.pitch_1x.median(), "pitch_2x_deg": 57.2958 * x.pitch_2x.median()}),
        include_groups=False).reset_index()


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("grid", choices=["paths", *PROBES])
    ap.add_argument("--csv")
    args = ap.parse_args()
    jobs = path_jobs() if args.grid == "paths" else probe_jobs(args.grid)
    with get_context("spawn").Pool(2) as p:
        df = pd.DataFrame(p.map(one, jobs, chunksize=2))
    if args.csv:
        df.to_csv(args.csv, index=False)
    pd.set_option("display.width", 250, "display.max_rows", 500, "display.max_colwidth", 90)
    keys = ["path", "target", "k2"] if args.grid == "paths" else ["changes", "target", "k2"]
    print(side_by_side(df, keys).to_string(index=False, float_format=lambda v: f"{v:.3f}"))
