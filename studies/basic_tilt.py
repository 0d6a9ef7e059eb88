"""Does the tilt of the trot without load feedback set the lag the feedback makes? (session 34)

Across sweep folders that run each set of parameters at k2 = 0 (the control) and k2 > 0 at the same target
speed, pair every k2 > 0 episode whose two diagonal pairs split the same way (trot, LS-walk, DS-walk: the
gaits the lag names symmetric) with the k2 = 0 trot's late-stance pitch at the same parameters and target
(mean over its two pairs and episodes; + nose-down, rad). The tilt rule says a nose-up body loads the hind
legs, so the fore leg lifts first (lag > 0), and nose-down the reverse. Lean probes, initial-posture blocks
and ramps are left out. Prints, per band of the k2 = 0 measured speed, the median lag by bins of that pitch,
how many of the episodes are LS- or DS-walks by the lag, and the Pearson r.

    python studies/basic_tilt.py results/paper results/sensitivity results/swing_s_path ...
"""
from __future__ import annotations

import argparse
import re
from pathlib import Path

import numpy as np
import pandas as pd

SYMMETRIC = {"trot", "LS-walk", "DS-walk"}
FIXED = re.compile(r"(speed|feedback\.k2|seed)=")
PITCH_BINS = [-0.05, -0.012, -0.008, -0.005, -0.002, 0.0, 0.002, 0.004, 0.006, 0.01, 0.05]


def paired(folder: Path) -> pd.DataFrame:
    """The k2 > 0 episodes of one sweep folder beside the k2 = 0 trot at the same parameters and target."""
    m = pd.read_csv(folder / "manifest.csv")
    m = m[m.status == "ok"]
    for probe in ("perturbation.push", "initial.pitch"):
        if probe in m:
            m = m[m[probe].isna()]
    m = m[~m["speed"].astype(str).str.startswith("{")].copy()  # ramps
    m["speed"] = m["speed"].astype(float)
    m["variant"] = m.episode.map(lambda ep: ",".join(p for p in ep.split(",") if not FIXED.match(p)))
    rows = []
    for (variant, target), g in m.groupby(["variant", "speed"]):
        control = g[g["feedback.k2"] == 0]
        fed = g[g["feedback.k2"] > 0]
        if control.empty or fed.empty:
            continue
        pitch0 = ((control.pitch_pair1 + control.pitch_pair2) / 2).mean()
        for _, r in fed.iterrows():
            rows.append(dict(folder=folder.name, variant=variant, target=target,
                             speed0=control.measured_speed.mean(), pitch0=pitch0, gait=r.gait,
                             lag=(r.lag1 + r.lag2) / 2, pitch=(r.pitch_pair1 + r.pitch_pair2) / 2))
    return pd.DataFrame(rows)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("folders", nargs="+", type=Path)
    args = ap.parse_args()
    d = pd.concat([paired(f) for f in args.folders], ignore_index=True)
    s = d[d.gait.isin(SYMMETRIC)]
    print(f"{len(d)} k2 > 0 episodes beside a k2 = 0 control ({d.variant.nunique()} parameter sets, "
          f"{d.folder.nunique()} folders); {len(s)} of them trot, LS- or DS-walk")
    for lo, hi in [(0.0, 0.4), (0.4, 1.2), (1.2, 2.0)]:
        x = s[(s.speed0 >= lo) & (s.speed0 < hi)]
        if len(x) < 3:
            continue
        r = np.corrcoef(x.pitch0, x.lag)[0, 1]
        print(f"\nk2 = 0 speed {lo}-{hi} m/s: {len(x)} episodes, r(pitch0, lag) = {r:.2f}")
        t = x.groupby(pd.cut(x.pitch0, PITCH_BINS), observed=True).agg(
            episodes=("lag", "size"), median_lag=("lag", "median"),
            LS=("gait", lambda g: int((g == "LS-walk").sum())), DS=("gait", lambda g: int((g == "DS-walk").sum())))
        t.index = [f"{iv.left * 1000:+.0f} to {iv.right * 1000:+.0f}" for iv in t.index]
        t.index.name = "k2 = 0 late-stance pitch, mrad"
        print(t.round(3).to_string())


if __name__ == "__main__":
    main()
