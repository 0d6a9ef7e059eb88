"""The ramps' inertial load shift (docs/reproduction.md, gap 5): is it what picks the walk?

    python studies/inertial_load.py results/held_out_k2-0.08_dt05 [more folders]

A body that speeds up at a (m/s^2) must lean its ground forces back: taking moments about the centre
of mass, the hind feet carry N_hind - N_fore = 2 m a h / L more than the fore feet (h the centre of
mass height, L the fore-hind foot spacing, taken as the hips' 2 * hip_x), as a car squats when it
accelerates. Through the negative load feedback (-k2 * load into each flexor) the more loaded hind legs
stay in stance longer: both diagonal pairs' lags move to the positive (LS-walk) side on an acceleration
and to the negative (DS-walk) side on a deceleration, by the paper's own rule.

For every ramp in the folders, per target-speed bin: the measured acceleration (slope of a straight line
fitted to body/vx over the bin), the time-mean hind-minus-fore load (LH + RH - LF - RF, all four feet's
contact normal forces) and the prediction 2 m a h / L from that acceleration and the mean torso height;
and the mean of the two pairs' lags of the bin's strides. Constant-speed episodes of the same folders
give the unaccelerated reference at their target speed (their bin). A ramp's holds fall into the bins of
its start and end speeds (after the warm-up), which then read little acceleration. Rows are split by k2 and by the
steady push of `perturbation.push` (N, forward +; studies/push_walk.yaml), which at constant speed loads
the feet as a deceleration of push / m would: its shift is in hind_minus_fore, not in predicted.
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from gaitsim.analysis.gaits import LF, LH, RF, RH
from gaitsim.analysis.summary import gait_timeline
from gaitsim.body import EXPECTED_MASS
from gaitsim.config import EpisodeConfig, SpeedRamp
from gaitsim.model import Geometry
from gaitsim.record import EpisodeFileError, read_episode

BINS = np.arange(0.2, 2.81, 0.2)   # target speed, m/s


def body_constants(cfg: EpisodeConfig) -> tuple[float, float]:
    """(total mass kg, fore-hind hip spacing m) of the body the episode ran on (every body that runs
    weighs the paper's 7.0 kg: gaitsim.body checks it)."""
    return EXPECTED_MASS, 2 * Geometry(**cfg.model.geometry_changes()).hip_x


def bin_rows(path: Path) -> list[dict]:
    try:
        traces, attrs = read_episode(path)
    except EpisodeFileError:
        return []
    if attrs.get("status") != "ok":
        return []
    cfg = EpisodeConfig.model_validate(yaml.safe_load(attrs["config"]))
    mass, spacing = body_constants(cfg)
    t, vx, z = traces["time"], traces["body/vx"], traces["body/z"]
    target, load = traces["body/speed_target"], traces["legs/load"]
    hind_minus_fore = load[:, LH] + load[:, RH] - load[:, LF] - load[:, RF]
    ramp = isinstance(cfg.speed, SpeedRamp)
    kind = ("accel" if cfg.speed.end > cfg.speed.start else "decel") if ramp else "constant"
    strides = gait_timeline(traces, attrs)
    keep = t >= cfg.analysis.warmup
    rows = []
    for lo, hi in zip(BINS[:-1], BINS[1:]):
        m = keep & (target >= lo) & (target < hi)
        if m.sum() < 100:
            continue
        accel = np.polyfit(t[m], vx[m], 1)[0]
        lags = [0.5 * (s["lag1"] + s["lag2"]) for s in strides if lo <= s["speed_target"] < hi]
        rows.append({"kind": kind, "k2": cfg.feedback.k2, "push": cfg.perturbation.push, "seed": cfg.seed,
                     "bin": f"{lo:.1f}-{hi:.1f}",
                     "accel": accel, "hind_minus_fore": float(hind_minus_fore[m].mean()),
                     "predicted": 2 * mass * accel * float(z[m].mean()) / spacing,
                     "lag": float(np.nanmean(lags)) if lags else np.nan})
    return rows


def table(folders: list[Path]) -> pd.DataFrame:
    rows = [r for folder in folders for f in sorted(folder.glob("*.h5")) for r in bin_rows(f)]
    df = pd.DataFrame(rows)
    return df[df.k2 > 0].groupby(["bin", "kind", "k2", "push"]).agg(
        n=("seed", "size"), accel=("accel", "mean"), hind_minus_fore=("hind_minus_fore", "mean"),
        predicted=("predicted", "mean"), lag=("lag", "mean")).round(3)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    with pd.option_context("display.max_rows", 200, "display.width", 140):
        print(table([Path(p) for p in sys.argv[1:]]))
