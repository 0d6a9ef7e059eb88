"""Figure: the slow trot's lags on the way down, by where the deceleration started (gap 5).

    gaitsim sweep studies/decel_history.yaml && python studies/decel_history_figure.py results/decel_history \
        --out docs/figures/fig_decel_history

For every deceleration in the sweep folder, the mean of the two diagonal pairs' lags of each trot stride
below 1.1 m/s target, against the target speed; one line per episode, coloured by the walk it ends in
(the last run of 3 or more walk strides), one panel per (start speed, rate). Lag > 0: the fore leg of a
pair lifts first (the LS-walk's side); < 0 the hind leg (the DS-walk's).

    gaitsim sweep studies/push_walk.yaml && python studies/decel_history_figure.py results/push_walk --by push \
        --out docs/figures/fig_push_walk

``--by push``: one panel per (k2, perturbation.push) instead, for the pushed decelerations of push_walk.yaml.
"""
from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from gaitsim.analysis.summary import final_walk
from gaitsim.report import collect

WALKS = ("LS-walk", "DS-walk")


def trot_lags(timeline: list[dict], below: float = 1.1) -> tuple[np.ndarray, np.ndarray]:
    """(target speed, mean pair lag) of the trot strides below ``below`` m/s target."""
    rows = np.array([(s["speed_target"], 0.5 * (s["lag1"] + s["lag2"])) for s in timeline
                     if s["gait"] == "trot" and s["speed_target"] < below]).reshape(-1, 2)
    return rows[:, 0], rows[:, 1]


def decelerations(folder: Path) -> list[dict]:
    """The sweep folder's decelerations (the report's ramp records) with their final walk and trot lags."""
    _, ramps, _ = collect(folder)
    return [{**r, "walk": final_walk(r["timeline"]), "lags": trot_lags(r["timeline"])}
            for r in ramps if r["ramp_kind"] == "decel"]


PANELS = {  # --by: (key of a deceleration, sort key, panel title)
    "start": (lambda r: (r["ramp_start"], r["ramp_accel"]), lambda k: (-k[1], k[0]),
              lambda k: f"from {k[0]:g} m/s at {k[1]:g} m/s$^2$"),
    "push": (lambda r: (r["k2"], r["push"]), lambda k: k,
             lambda k: f"k2 = {k[0]:g} /N, push {k[1]:+g} N"),
}


def figure(rows: list[dict], path: Path, by: str = "start") -> list[Path]:
    from gaitsim.figures import GAIT_COLOURS, plt, save
    key, order, title = PANELS[by]
    panels = sorted({key(r) for r in rows}, key=order)
    fig, axes = plt.subplots(1, len(panels), figsize=(3.0 * len(panels), 3.0), sharey=True, squeeze=False)
    for ax, panel in zip(axes[0], panels):
        mine = [r for r in rows if key(r) == panel]
        for r in mine:
            ax.plot(*r["lags"], color=GAIT_COLOURS.get(r["walk"], "0.5"), lw=1, alpha=0.8)
        counts = ", ".join(f"{w} {sum(r['walk'] == w for r in mine)}" for w in WALKS)
        ax.set_title(f"{title(panel)}\n{counts}", fontsize=9)
        ax.axhline(0, color="0.6", lw=0.5)
        ax.invert_xaxis()   # time runs left to right on a deceleration
        ax.set_xlabel("target speed [m/s]")
    axes[0][0].set_ylabel("trot strides' mean pair lag [stride]\n+ fore first (LS side), - hind first (DS side)")
    for w in WALKS:
        axes[0][-1].plot([], [], color=GAIT_COLOURS[w], label=f"ends in {w}")
    axes[0][-1].legend(fontsize=8)
    what = {"start": "by history", "push": "by the push during the ramp (forward +)"}[by]
    fig.suptitle(f"Which walk ends a deceleration: the slow trot's lags {what} (docs/reproduction.md, gap 5)",
                 fontsize=10, y=1.08)
    return save(fig, path)


if __name__ == "__main__":
    ap = argparse.ArgumentParser()
    ap.add_argument("folder", type=Path)
    ap.add_argument("--out", type=Path, default=Path("results/fig_decel_history"))
    ap.add_argument("--by", choices=sorted(PANELS), default="start", help="one panel per start and rate, or per k2 and push")
    args = ap.parse_args()
    rows = decelerations(args.folder)
    for p in figure(rows, args.out, args.by):
        print("wrote", p)
