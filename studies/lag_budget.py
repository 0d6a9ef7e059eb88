"""Study (session 19): where a pair's lag is built, in the stance (the load feedback) or in the swing (the network).

    python studies/lag_budget.py FOLDER...          # finished sweeps (e.g. results/paper): the k2 > 0 episodes' budgets
    python studies/lag_budget.py --lean FOLDER...   # the same for their lean probes (perturbation.push)
    python studies/lag_budget.py FOLDER --figure docs/figures/lag_budget.png   # and its figure
    python studies/lag_budget.py FOLDER --by cpg.b  # read apart by a swept key (a manifest column)
    python studies/lag_budget.py FOLDER --by perturbation.pitch_damping   # external pitch damper probes too

Stride by stride, for each diagonal pair (fore f, hind h): lift-offs L (the CPG's swing onsets), swing ends D
(events.swing_ends), so that the lag's change from one stride to the next splits exactly into two terms,

    lag(n+1) - lag(n) = [swing_h(n) - swing_f(n)] - [stance_f(n+1) - stance_h(n+1)]     (seconds)

the swing term (both feet in the air: the network and the hip feedback; no load) and the stance term (minus the
fore - hind stance difference of tilt.stance_differences: what the load feedback lengthens). Summed from the first
stride to the gait's steady state, the two terms say where the split was made. The paper's mechanism says the
split is made in the stance: the more loaded leg's stance is extended, so the stance term should build the lag.

In a steady gait the two terms cancel stride by stride; the one that pushes the split outward holds it, the other
restores. (The episodes' first strides start from a random CPG state, with lags of any size, so their formation is
read on the ramps instead, where splits grow out of a trot.)

Session 20: the swing term split again, by the hip angles at lift-off and at the swing end (``swing_parts``): a leg
that lifts off with its hip further forward has less to sweep (the lift-off part, set by where the stance left
the hip), the CPG may end the swing at another angle (the swing end's part: the hip feedback and the network), or
the hip may sweep faster (the rate's part).
"""
from __future__ import annotations

import sys
from pathlib import Path


def pair_budget(traces: dict, t_from: float = 0.5) -> list[dict]:
    """Per stride n and pair: lag(n), lag(n+1) and the two terms of their difference, in strides of stride n's
    period: ``swing`` (hind - fore swing of stride n) and ``stance`` (minus the fore - hind stance before stride n+1's
    onsets); ``check`` is the identity's residual (zero but for rounding). With ``legs/hip_angle`` in the traces,
    also the swing term's three parts by the hip angles (``swing_parts``)."""
    import numpy as np

    from gaitsim.analysis.events import swing_ends, swing_onsets
    from gaitsim.analysis.gaits import PAIRS, strides
    st = strides(swing_onsets(traces), 0.05, t_from=t_from)
    ends = swing_ends(traces)
    time, hip, pitch = traces["time"], traces.get("legs/hip_angle"), traces.get("body/pitch")
    out = []
    for s0, s1 in zip(st[:-1], st[1:]):
        for name, (fore, hind) in PAIRS.items():
            a, b = s0.pair_onsets(name), s1.pair_onsets(name)
            if a is None or b is None:
                continue
            d = []
            for leg, lift, nxt in ((fore, a[0], b[0]), (hind, a[1], b[1])):
                after = ends[leg][(ends[leg] > lift) & (ends[leg] < nxt)]
                d.append(after[0] if len(after) == 1 else np.nan)
            swing = (d[1] - a[1]) - (d[0] - a[0])                 # hind - fore swing
            stance = (b[0] - d[0]) - (b[1] - d[1])                # fore - hind stance (next stride)
            row = dict(time=s0.start, pair=name, lag=s0.lag(name), next_lag=s1.lag(name),
                       swing=swing / s0.period, stance=-stance / s0.period,
                       check=((b[1] - b[0]) - (a[1] - a[0]) - swing + stance) / s0.period)
            if hip is not None and not np.isnan(d).any():
                row.update(swing_parts(hip, time, (fore, hind), (a[0], a[1]), d, s0.period))
                if pitch is not None:   # the torso's pitching between the two lift-offs, part of their angle offset
                    row["lift_off_pitch"] = np.interp(a[1], time, pitch) - np.interp(a[0], time, pitch)
            out.append(row)
    return out


def swing_parts(hip, time, legs, lifts, ends, period: float) -> dict:
    """The swing term (hind - fore swing duration, strides) split exactly into three parts by the hip angles
    (``legs/hip_angle``, relative to the torso) at the two legs' lift-offs and swing ends:

        T_h - T_f = (S_h - S_f) w + S (w_h - w_f),   S = end - lift-off angle (the sweep), w = T / S,

    w and S the two legs' means; S_h - S_f = (end_h - end_f) - (lift_h - lift_f). So ``lift_off`` (-(lift_h -
    lift_f) w: a leg that lifts off further forward has less to sweep, its swing is shorter), ``swing_end`` ((end_h
    - end_f) w: where the CPG ends the swing, by the hip feedback and the network) and ``rate`` (S (w_h - w_f):
    how fast the hip sweeps). The lift-off angle is where the stance before left the hip. Also the two angle
    differences themselves (rad, hind - fore)."""
    import numpy as np
    on = [np.interp(t, time, hip[:, leg]) for leg, t in zip(legs, lifts)]
    end = [np.interp(t, time, hip[:, leg]) for leg, t in zip(legs, ends)]
    dur = [e - t for t, e in zip(lifts, ends)]
    sweep = [e - o for o, e in zip(on, end)]
    w = [t / s for t, s in zip(dur, sweep)]
    wm, sm = (w[0] + w[1]) / 2, (sweep[0] + sweep[1]) / 2
    return dict(lift_off=-(on[1] - on[0]) * wm / period, swing_end=(end[1] - end[0]) * wm / period,
                rate=sm * (w[1] - w[0]) / period, lift_off_angle=on[1] - on[0], swing_end_angle=end[1] - end[0])


TERMS = ("stance", "swing", "lift_off", "swing_end", "rate")   # pair_budget's per-stride terms, in strides
ANGLES = ("lift_off_angle", "swing_end_angle", "lift_off_pitch")   # hind - fore: hip angles at lift-off, swing end;
#                                                                   pitch at the hind's lift-off minus at the fore's


def _value(v) -> str:
    """A swept key's value as it reads in a label: numbers short (0.5, -0.4), anything else as it is."""
    return f"{v:g}" if isinstance(v, (int, float)) else str(v)


def budgets(folders: list[str], lean: bool = False, png: str | None = None, by: list[str] = ()) -> None:
    """Steady pairs (split and in phase; k2 = 0 trots as the control): the two terms per stride after the warm-up and
    the swing term's parts, signed toward the pair's lag (+ pushes the split outward). Ramps: over the strides in which
    a pair's split grows out of near in phase (|lag| < 0.05 and growing), each term's share of the growth, signed
    the same way. ``by``: swept keys (manifest columns, e.g. ``cpg.b``) to read the steady pairs apart by."""
    import numpy as np
    import pandas as pd

    from gaitsim.analysis.gaits import GAIT_TABLE
    from gaitsim.analysis.table import ROLE
    from gaitsim.record import read_episode
    named = {g: cell for cell, g in GAIT_TABLE.items()}
    for out in map(Path, folders):
        d = pd.read_csv(out / "summary.csv")
        if by:
            # a swept key the summary also has (speed: the target there, the measured speed here) reads as swept
            d = d.merge(pd.read_csv(out / "manifest.csv")[["file", *by]], on="file", suffixes=("_measured", ""))
        pushed = d.push.fillna(0) != 0
        damped = d.pitch_damping.fillna(0) != 0   # the damper probes only when read apart by their damping
        d = d[(d.status == "ok") & (pushed if lean else ~pushed) & (~damped | ("perturbation.pitch_damping" in by))]
        d = d[(d.k2 > 0) | (d.steady & (d.gait == "trot") & ~d.ramp.astype(bool))]   # k2 = 0: the control
        steady, growth = [], []
        for c in d.itertuples():
            if not c.ramp and not (c.steady and c.gait in named):
                continue
            traces, _ = read_episode(out / c.file)
            b = pd.DataFrame(pair_budget(traces)).dropna()
            if b.empty:
                continue
            assert np.max(abs(b.check)) < 1e-9   # the two terms add up to the lag's change exactly
            if c.ramp:
                row = dict(ramp=f"{c.ramp_kind} {c.ramp_accel:g} m/s^2", seed=c.seed, stance=0.0, swing=0.0,
                           split_stance=0.0, split_swing=0.0)
                for _, q in b.groupby("pair"):
                    lag, nxt = q.lag.to_numpy(), q.next_lag.to_numpy()
                    for i in np.flatnonzero((abs(lag) < 0.05) & (abs(nxt) > abs(lag))):
                        sign = np.sign(nxt[i])
                        terms = sign * q.stance.iloc[i], sign * q.swing.iloc[i]
                        row["stance"] += terms[0]
                        row["swing"] += terms[1]
                        if np.any(sign * nxt[i:i + 4] > 0.05):   # growth that reaches a split within 3 strides
                            row["split_stance"] += terms[0]
                            row["split_swing"] += terms[1]
                growth.append(row)
                continue
            swept = [d.loc[d.file == c.file, key].iloc[0] for key in by]   # this episode's swept values
            label = c.gait + (" k2=0" if c.k2 == 0 else "") + "".join(
                f" {key}={_value(v)}" for key, v in zip(by, swept))
            for k, pair in ((0, "pair1"), (1, "pair2")):
                p = b[(b.pair == pair) & (b.time >= 5.0)]
                sign = np.sign(getattr(c, f"lag{k + 1}"))   # an in-phase pair: toward its own small lag
                steady.append(dict(gait=f"{label} (push {c.push:+g} N)" if lean else label,
                                   order=(c.k2 == 0, c.gait, *swept, c.push if lean else 0),   # numeric order
                                   role=ROLE[named[c.gait][k]], lag=sign * p.lag.median(),
                                   **{t: sign * p[t].median() for t in TERMS if t in p},
                                   **{f"{t}_deg": np.degrees(p[t].median()) for t in ANGLES if t in p}))
        r = pd.DataFrame(steady).sort_values(["order", "role"], kind="stable")
        print(f"{out}: pairs of steady {'lean probes' if lean else 'episodes'} (k2 = 0: trots, the control) after the "
              "warm-up, per stride, + pushing the split outward (an in-phase pair: away from in phase, toward its own "
              "small lag; episode medians, then their median). The swing term's parts: the lift-off angle's, the "
              "swing end's and the sweep rate's (swing_parts):")
        for (g, role), q in r.groupby(["gait", "role"], sort=False):
            parts = (f" = lift-off {q.lift_off.median():+.4f} + end {q.swing_end.median():+.4f} + rate "
                     f"{q.rate.median():+.4f} (hind - fore hip at lift-off {q.lift_off_angle_deg.median():+.2f} deg, "
                     f"of it the torso's pitch {q.lift_off_pitch_deg.median():+.2f}; at swing end "
                     f"{q.swing_end_angle_deg.median():+.2f})" if "lift_off" in q else "")
            print(f"  {g:10s} {role:10s} {len(q):3d} pairs: |lag| {q.lag.median():.3f}, stance "
                  f"{q.stance.median():+.4f}, swing {q.swing.median():+.4f}{parts}; the stance term outward in "
                  f"{int((q.stance > 0).sum())} of {len(q)}")
        r = r[r.role != "in phase"]   # the figure: the split pairs
        if png:
            _figure(r, pd.DataFrame(growth), png, f"{out}" + (", lean probes" if lean else ""))
        if growth:
            gr = pd.DataFrame(growth)
            print("  ramps, strides where a split grows out of |lag| < 0.05 (sums, toward the new sign; then only the "
                  "growth that reaches |lag| > 0.05 within 3 strides):")
            for q in gr.itertuples():
                print(f"    {q.ramp} seed {q.seed}: stance {q.stance:+.3f}, swing {q.swing:+.3f} (stance "
                      f"{q.stance / (q.stance + q.swing):.0%}); to a split: stance {q.split_stance:+.3f}, swing "
                      f"{q.split_swing:+.3f} ({q.split_stance / (q.split_stance + q.split_swing):.0%})")


def _figure(steady, growth, png: str, title: str) -> None:
    """Bars: per gait and split pair the steady stance and swing terms (+ outward); the ramps' growth by term."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    med = steady.groupby(["gait", "role"])[[c for c in ("stance", "swing", "lift_off") if c in steady]].median()
    med = med.reset_index()
    labels = [f"{g}\n{r}" for g, r in zip(med.gait, med.role)]
    x = np.arange(len(med))
    fig, axes = plt.subplots(1, 2 if len(growth) else 1, figsize=(12, 4), constrained_layout=True,
                             gridspec_kw={"width_ratios": [3, 1]} if len(growth) else None, squeeze=False)
    a = axes[0, 0]
    a.bar(x - 0.27, med.stance, 0.27, label="stance term (load feedback)", color="tab:blue")
    a.bar(x, med.swing, 0.27, label="swing term", color="tab:orange")
    if "lift_off" in med:   # traces with hip angles (every recorded episode)
        a.bar(x + 0.27, med.lift_off, 0.27, label="of the swing term: the lift-off angle's part", color="tab:orange",
              alpha=0.45, hatch="//")
    a.axhline(0, color="k", lw=0.6)
    a.set_xticks(x, labels, fontsize=7)
    a.set(ylabel="per stride [stride] (+ pushes the split outward)",
          title="steady split pairs: which term holds the split")
    a.legend(fontsize=8)
    if len(growth):
        b = axes[0, 1]
        share = growth.stance / (growth.stance + growth.swing)
        b.bar(np.arange(len(growth)), 100 * share, color="tab:blue")
        b.set_xticks(np.arange(len(growth)), [f"{r.ramp.split()[0][0].upper()}{r.ramp.split()[1]}\ns{r.seed}"
                                              for r in growth.itertuples()], fontsize=7)
        b.set(ylabel="% of the growth by the stance term", ylim=(0, 100), xlabel="A/D: accel/decel [m/s^2], seed",
              title="ramps: splits growing\nout of |lag| < 0.05")
    fig.suptitle(f"Where the lag is made (studies/lag_budget.py, {title})", fontsize=9)
    fig.savefig(png, dpi=120)


if __name__ == "__main__":
    args = sys.argv[1:]
    lean = "--lean" in args   # the lean probes (perturbation.push) instead of the unperturbed episodes
    png = args[args.index("--figure") + 1] if "--figure" in args else None
    by = [args[i + 1] for i, a in enumerate(args) if a == "--by"]   # swept keys to read the pairs apart by
    folders = [a for i, a in enumerate(args)
               if a not in ("--lean", "--figure", "--by") and (i == 0 or args[i - 1] not in ("--figure", "--by"))]
    sys.exit(budgets(folders, lean, png, by))
