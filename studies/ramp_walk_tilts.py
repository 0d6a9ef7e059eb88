"""The tilts of the walks a ramp starts or ends in (gap 4, session 12).

    python studies/ramp_walk_tilts.py results/paper

For each k2 > 0 ramp of a finished main job: the last 12 walk strides of a deceleration (the first 12
of an acceleration), counted by (gait, tilt of pair 1 + tilt of pair 2), the tilts measured as in the
3x3 table (analysis.late_stance, analysis.tilt_threshold; u = up, l = level, d = down).
"""
from __future__ import annotations

import sys
from collections import Counter
from pathlib import Path

import pandas as pd
import yaml

from gaitsim.analysis.events import swing_onsets
from gaitsim.analysis.gaits import strides
from gaitsim.analysis.summary import _analysis_config
from gaitsim.analysis.tilt import stride_tilts
from gaitsim.record import read_episode

N = 12

if __name__ == "__main__":
    out = Path(sys.argv[1])
    summary = pd.read_csv(out / "summary.csv")
    for _, row in summary[summary.ramp & (summary.k2 > 0)].iterrows():
        traces, attrs = read_episode(out / row.file)
        a = _analysis_config(attrs)
        cfg = yaml.safe_load(attrs["config"])
        st = strides(swing_onsets(traces), a.level_threshold, t_from=float(cfg["initial"]["startup"]))
        tilts = stride_tilts(traces, st, a.late_stance, a.tilt_threshold)   # (tilt 1, tilt 2, ...)
        walks = [(s.gait, t[0][0] + t[1][0]) for s, t in zip(st, tilts) if s.gait.endswith("walk")]
        sp = cfg["speed"]
        decel = sp["start"] > sp["end"]
        part = walks[-N:] if decel else walks[:N]
        print(f"{row.file}  {'decel' if decel else 'accel'} {sp['accel']} m/s^2 seed {cfg['seed']}: "
              + ", ".join(f"{g} {t} x{n}" for (g, t), n in Counter(part).items()))
