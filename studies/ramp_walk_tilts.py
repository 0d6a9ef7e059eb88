"""The tilts of the walks a ramp starts or ends in (gap 4, session 12).

    python studies/ramp_walk_tilts.py results/paper

For each k2 > 0 ramp of a finished main job: the last 12 walk strides of a deceleration (the first 12
of an acceleration), counted by (gait, tilt of pair 1 + tilt of pair 2) from the stride-by-stride
timeline (`gaitsim classify --timeline`; tilts as in the 3x3 table: u = up, l = level, d = down).
"""
from __future__ import annotations

import sys
from collections import Counter
from pathlib import Path

import pandas as pd
import yaml

from gaitsim.analysis import gait_timeline
from gaitsim.record import read_episode

N = 12

if __name__ == "__main__":
    out = Path(sys.argv[1])
    summary = pd.read_csv(out / "summary.csv")
    for _, row in summary[summary.ramp & (summary.k2 > 0)].iterrows():
        traces, attrs = read_episode(out / row.file)
        walks = [(s["gait"], s["tilt_pair1"][0] + s["tilt_pair2"][0]) for s in gait_timeline(traces, attrs)
                 if s["gait"].endswith("walk")]
        ramp = yaml.safe_load(attrs["config"])["speed"]   # {start, end, accel}
        decel = ramp["start"] > ramp["end"]
        part = walks[-N:] if decel else walks[:N]
        print(f"{row.file}  {'decel' if decel else 'accel'} at {ramp['accel']} m/s^2, seed {row.seed}: "
              + ", ".join(f"{g} {t} x{n}" for (g, t), n in Counter(part).items()))
