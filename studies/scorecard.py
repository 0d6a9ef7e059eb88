"""Tuning helper: score finished sweep folders against the paper's claims, one row each.

    python studies/scorecard.py results/paper results/paper_k2-0.08

The claims traded against each other by the candidate settings of docs/reproduction.md, section 6:
k2 = 0 trots everywhere; steady gaits at constant speed (counts, the canters' and the gallops'
speeds); the unusual canters at the top target; the ramps' sequences (a gait counts when it holds
>= 5 strides in a row, as in the report's ramps.md) and the walk a deceleration ends in (its last run of
>= 3 walk strides, as in studies/decel_history_figure.py); the 3x3
rule share, overall and per gait. Every row counts the unperturbed episodes, as the report's tables do
(gaitsim.report.set_probes_apart), but two: the k2 = 0 control counts the lean probes too (no gait but the
trot without feedback, leaned or not), and the last row counts the lean probes in their own cells (lean.md).
(Before session 24 the gait counts, "U at top" and the overall 3x3 row counted the lean probes as well.)
Reads only the HDF5 files (gaitsim.report.collect), so any folder of any study works.
"""
from __future__ import annotations

import sys
from pathlib import Path

import pandas as pd

from gaitsim.analysis.gaits import FAMILY, follows
from gaitsim.analysis.summary import established_gaits, final_walk
from gaitsim.analysis.table import rule_share, rule_share_by_gait
from gaitsim.report import collect, set_probes_apart

ACCEL_SEQUENCE = ("walk", "trot", "canter", "gallop")  # the paper's Fig. 4, accelerating
DECEL_SEQUENCE = ("gallop", "canter", "trot", "walk")


def established(timeline: list[dict]) -> list[str]:
    """The gaits a ramp held for >= 5 strides in a row, in order (as in the report's ramps.md)."""
    return [g for g, _ in established_gaits(timeline)]


def _range(d: pd.DataFrame) -> str:
    return f"{d.speed.min():.2f}-{d.speed.max():.2f}" if len(d) else "-"


def score(out: Path) -> dict:
    df, ramps, _ = collect(out)
    df, lean, ramps, _ = set_probes_apart(df, ramps)
    const = df[~df.ramp.astype(bool)]
    ok, lean_ok = const[const.status == "ok"], lean[lean.status == "ok"]
    off, on = pd.concat([ok[ok.k2 == 0], lean_ok[lean_ok.k2 == 0]]), ok[ok.k2 > 0]
    steady = on[on.steady.astype(bool)]
    cls = steady.gait.map(FAMILY)
    top = on[on.speed_param >= on.speed_param.max() - 1e-9] if len(on) else on
    row = {"folder": str(out),
           "k2=0 trot (+ leans)": f"{int((off.gait == 'trot').sum())}/{len(off)}",
           "falls (+ leans)": int((const.status != "ok").sum() + (lean.status != "ok").sum()),
           "LS": int((steady.gait == "LS-walk").sum()), "DS": int((steady.gait == "DS-walk").sum()),
           "trot": int((cls == "trot").sum()),
           "canter": int((cls == "canter").sum()), "canter m/s": _range(steady[cls == "canter"]),
           "gallop": int((cls == "gallop").sum()), "gallop m/s": _range(steady[cls == "gallop"]),
           "U": int((cls == "unusual canter").sum()),
           "U at top": f"{int((top.steady.astype(bool) & top.gait.map(FAMILY).eq('unusual canter')).sum())}/{len(top)}"}
    for kind, seq in (("accel", ACCEL_SEQUENCE), ("decel", DECEL_SEQUENCE)):
        rs = [r for r in ramps if r["k2"] > 0 and r["ramp_kind"] == kind and abs(r["ramp_accel"] - 0.14) < 1e-9]
        ok_rs = [r for r in rs if r["status"] == "ok"]
        row[f"{kind} 0.14 full"] = f"{sum(follows(established(r['timeline']), seq) for r in ok_rs)}/{len(rs)}"
        if kind == "decel":
            ends = [final_walk(r["timeline"]) for r in ok_rs]
            row["decel ends DS"] = f"{ends.count('DS-walk')}/{len(rs)}"
    n, d = rule_share(on)
    row["3x3"] = f"{n}/{d} ({100 * n / max(d, 1):.0f}%)"
    # per gait: the share above depends on how many episodes of each gait the grid holds
    for g, (k, m) in rule_share_by_gait(on).items():
        row[f"3x3 {g}"] = f"{k}/{m}"
    k, m = rule_share(lean_ok[lean_ok.k2 > 0])
    row["lean probes in own cell"] = f"{k}/{m}" if m else "-"
    return row


def main(folders: list[str]) -> None:
    rows = [score(Path(f)) for f in folders]
    with pd.option_context("display.width", 250, "display.max_columns", 30):
        print(pd.DataFrame(rows).set_index("folder").fillna("-").T.to_string())


if __name__ == "__main__":
    main(sys.argv[1:])
