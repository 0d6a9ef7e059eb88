"""Analysis: does the k2 = 0 trot's mean tilt predict the k2 > 0 gait at trotting speeds?

    python studies/mean_tilt.py cpg=results/study_cpg/k2_0.csv:setting cpg=results/study_cpg/gaits.csv:setting \
        leg=results/study_leg/k2_0.csv:extra leg=results/study_leg/gaits.csv:extra paper=results/paper/summary.csv

Each argument is LABEL=FILE[:KEY[,KEY...]]: a study's CSV (`--csv` of a grid study) or a sweep's summary.csv.
Rows of the files with the same LABEL are pooled, and a "setting" is (LABEL, the row's KEY values).
For every episode with feedback (k2 = --k2, default 0.07) at a target speed within TROT_SPEEDS, the partner is the
same setting and target speed without feedback (k2 = 0; its mean pitch averaged over its seeds),
kept only where that partner trots. The table: the k2 > 0 gait by the partner's mean pitch (deg,
positive nose-down). The paper's rule read on the mean posture says: both pairs tilted up (nose
up, negative) -> LS-walk, both down -> DS-walk, level -> trot.
"""
from __future__ import annotations

import argparse

import numpy as np
import pandas as pd

TROT_SPEEDS = (0.7, 1.25)  # m/s target: trotting speeds, below every setting's canters (1.3 m/s and up)
BINS = [-np.inf, -0.5, -0.2, 0.0, 0.2, 0.3, 0.4, 0.6, np.inf]   # deg


def load(arg: str) -> pd.DataFrame:
    label, spec = arg.split("=", 1)
    path, _, key = spec.partition(":")
    df = pd.read_csv(path)
    if "ramp" in df:                           # a sweep's summary.csv: constant speeds from the upright start
        df = df[~df.ramp.astype(bool) & (df.initial_pitch == 0)].rename(columns={"speed_target": "target"})
    df = df[df.status == "ok"]
    keys = key.split(",") if key else []
    return df.assign(setting=[(label, *row) for row in df[keys].itertuples(index=False)] if keys else [(label,)] * len(df))[
        ["setting", "target", "k2", "seed", "gait", "pitch_mean"]]


def paired(df: pd.DataFrame, k2: float) -> pd.DataFrame:
    """Every k2 = ``k2`` episode at trotting speeds with its k2 = 0 partner's mean pitch (deg) and gaits."""
    lo, hi = TROT_SPEEDS
    base = (df[df.k2 == 0].groupby(["setting", "target"])
            .agg(p0=("pitch_mean", lambda p: np.degrees(p.mean())), g0=("gait", lambda g: set(g.astype(str)))))
    fb = df[np.isclose(df.k2, k2) & df.target.between(lo, hi)].join(base, on=["setting", "target"], how="inner")
    return fb[fb.g0.apply(lambda g: g == {"trot"})]


def figure(df: pd.DataFrame, k2: float, path: str) -> None:
    """Each feedback episode's gait against its partner's mean pitch (jittered rows), the window shaded."""
    from pathlib import Path

    from gaitsim.figures import GAIT_COLOURS, plt, save
    order = [g for g in ("LS-walk", "trot", "DS-walk", "R-canter", "L-canter", "RT-gallop", "LT-gallop")
             if g in set(df.gait.astype(str))]
    fig, ax = plt.subplots(figsize=(6.5, 3.2))
    ax.axvspan(-0.2, 0.3, color="0.9", label="trot window (-0.2..+0.3 deg)")
    rng = np.random.default_rng(0)
    for i, g in enumerate(order):
        x = df.p0[df.gait.astype(str) == g]
        ax.scatter(x, i + rng.uniform(-0.2, 0.2, len(x)), s=14, color=GAIT_COLOURS.get(g, "0.5"))
    ax.set_yticks(range(len(order)), order)
    ax.set_xlabel("mean pitch of the k2 = 0 trot [deg], positive nose-down")
    ax.set_title(f"gait with k2 = {k2:g} /N at {TROT_SPEEDS[0]}-{TROT_SPEEDS[1]} m/s target "
                 f"({len(df)} episodes, {df.setting.nunique()} model variants)", fontsize=9)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper left")
    fig.tight_layout()
    save(fig, Path(path))


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("files", nargs="+", metavar="LABEL=FILE[:KEY,...]")
    ap.add_argument("--k2", type=float, default=0.07, help="the feedback gain compared with k2 = 0 (1/N)")
    ap.add_argument("--figure", help="also draw the table as a figure here (PNG and SVG)")
    args = ap.parse_args()
    df = paired(pd.concat([load(a) for a in args.files], ignore_index=True), args.k2)
    df = df.assign(p0_deg=pd.cut(df.p0, BINS))
    pd.set_option("display.width", 250, "display.max_columns", 20)
    print(f"{len(df)} episodes with feedback at {TROT_SPEEDS[0]}-{TROT_SPEEDS[1]} m/s target, "
          f"{df.setting.nunique()} settings")
    print(pd.crosstab(df.p0_deg, df.gait.astype(str), margins=True))
    if args.figure:
        figure(df, args.k2, args.figure)
