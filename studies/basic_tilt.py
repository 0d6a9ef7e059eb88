"""Does the tilt of the trot without load feedback set the lag the feedback makes? (session 34)

Across sweep folders that run each set of parameters at k2 = 0 (the control) and k2 > 0 at the same target
speed, pair every k2 > 0 episode whose two diagonal pairs split the same way (trot, LS-walk, DS-walk: the
gaits the lag names symmetric) with the k2 = 0 trot's late-stance pitch at the same parameters and target
(mean over its two pairs and episodes; + nose-down, rad). The tilt rule says a nose-up body loads the hind
legs, so the fore leg lifts first (lag > 0), and nose-down the reverse. Lean probes, initial-posture blocks
and ramps are left out. Prints, per band of the k2 = 0 measured speed, the median lag by bins of that pitch,
how many of the episodes are LS- or DS-walks by the lag, and the Pearson r.

    python studies/basic_tilt.py results/paper results/sensitivity results/swing_s_path ...
    python studies/basic_tilt.py --figure docs/figures/fig_basic_tilt results/paper ...   (.png and .svg)
    python studies/basic_tilt.py --with-pushes results/push_trot   (the pushes as the parameter sets)
    python studies/basic_tilt.py --canters results/paper ...   (also the canters' cells, session 35)
    python studies/basic_tilt.py --with-pushes --map-figure docs/figures/fig_gait_tilt_map results/paper ...
"""
from __future__ import annotations

import argparse
import re
from pathlib import Path

import numpy as np
import pandas as pd

from gaitsim.analysis import GAIT_TABLE
from gaitsim.config import AnalysisConfig

# the gaits whose two pairs share one tilt in the 3x3 table: trot, LS-walk, DS-walk
SYMMETRIC = {gait for (tilt1, tilt2), gait in GAIT_TABLE.items() if tilt1 == tilt2}
FIXED = re.compile(r"(speed|feedback\.k2|seed)=")
BANDS = [(0.0, 0.4), (0.4, 1.2), (1.2, 2.0)]   # k2 = 0 measured speed, m/s: walks, medium trots, fast trots
PITCH_BINS = [-0.05, -0.012, -0.008, -0.005, -0.002, 0.0, 0.002, 0.004, 0.006, 0.01, 0.05]

# each gait's family on the map, and each family's short name (the table) and colour (the figures)
FAMILY = {"trot": "trot", "LS-walk": "LS pattern", "DS-walk": "DS pattern", "L-canter": "L-/R-canter",
          "R-canter": "L-/R-canter", "LT-gallop": "gallop", "RT-gallop": "gallop", "U-canter-1": "unusual canter",
          "U-canter-2": "unusual canter"}
STYLE = {"trot": ("T", "0.55"), "LS pattern": ("LS", "tab:blue"), "DS pattern": ("DS", "tab:red"),
         "L-/R-canter": ("C", "tab:orange"), "gallop": ("G", "tab:green"), "unusual canter": ("U", "tab:purple"),
         "other": ("-", "k")}


def mrad_labels(index) -> list[str]:
    """'-5 to -2' for a pitch bin in rad, as the tables print them."""
    return [f"{iv.left * 1000:+.0f} to {iv.right * 1000:+.0f}" for iv in index]


def paired(folder: Path, with_pushes: bool = False) -> pd.DataFrame:
    """The k2 > 0 episodes of one sweep folder beside the k2 = 0 trot at the same parameters and target.

    ``with_pushes``: keep the episodes with a steady push (studies/push_trot.yaml), each push a parameter set of its
    own, paired with the k2 = 0 trot under the same push: the intervention instead of the comparison."""
    m = pd.read_csv(folder / "manifest.csv")
    m = m[m.status == "ok"]
    for probe in ("initial.pitch",) if with_pushes else ("perturbation.push", "initial.pitch"):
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
            rows.append(dict(folder=folder.name, variant=variant, target=target, push=r.get("perturbation.push", 0.0),
                             speed0=control.measured_speed.mean(), pitch0=pitch0, gait=r.gait,
                             lag=(r.lag1 + r.lag2) / 2, pitch=(r.pitch_pair1 + r.pitch_pair2) / 2,
                             pitch1=r.pitch_pair1, pitch2=r.pitch_pair2, tilt1=r.tilt_pair1, tilt2=r.tilt_pair2,
                             flight=r.get("flight_fraction", float("nan"))))
    return pd.DataFrame(rows)


def distinct(d: pd.DataFrame) -> pd.DataFrame:
    """Each run once: folders that share a setting (a candidate path's main job and the shipped one at the slow
    points they share, a sensitivity sweep's shipped rows) hold the same episode again, bit for bit, under another
    name; keep its first folder's row. (session 35)"""
    return d.drop_duplicates(["target", "push", "gait", "lag", "pitch"], ignore_index=True)


# the canters: which pair the 3x3 table has level (in phase) and which up, from GAIT_TABLE
CANTERS = {gait: (tilt1, tilt2) for (tilt1, tilt2), gait in GAIT_TABLE.items() if gait.endswith("-canter")
           and not gait.startswith("U")}
CANTER_BINS = [-0.05, -0.005, -0.002, 0.0, 0.002, 0.004, 0.05]


def canter_cells(d: pd.DataFrame) -> pd.DataFrame:
    """The L- and R-canters of the paired episodes: the late-stance pitch over the pair the table wants level (the
    in-phase pair) and whether the canter sits in its own cell, beside the k2 = 0 trot's pitch. (session 35)"""
    rows = []
    for _, r in d[d.gait.isin(CANTERS)].iterrows():
        want = CANTERS[r.gait]
        level_pair = 1 if want[0] == "level" else 2
        rows.append(dict(r, in_phase_pitch=r[f"pitch{level_pair}"], in_phase_tilt=r[f"tilt{level_pair}"],
                         own_cell=(r.tilt1, r.tilt2) == want))
    return pd.DataFrame(rows)


def fast_trots(d: pd.DataFrame) -> pd.DataFrame:
    """The trots of the paired episodes in the canters' band of the k2 = 0 speed (BANDS' last, 1.2-2.0 m/s)."""
    lo, hi = BANDS[-1]
    return d[(d.gait == "trot") & (d.speed0 >= lo) & (d.speed0 < hi)]


def canter_table(c: pd.DataFrame, trots: pd.DataFrame | None = None) -> pd.DataFrame:
    """Per bin of the k2 = 0 trot's pitch: canters, how many in their own cell, and what their in-phase pair reads;
    with ``trots`` (``fast_trots``), also how many of those read level over both pairs in the same bin."""
    t = c.groupby(pd.cut(c.pitch0, CANTER_BINS), observed=False).agg(
        canters=("gait", "size"), own_cell=("own_cell", "sum"),
        in_phase_down=("in_phase_tilt", lambda x: int((x == "down").sum())),
        median_in_phase_pitch_mrad=("in_phase_pitch", lambda x: 1000 * x.median()),
        target_speeds=("target", lambda x: f"{x.min():.2f}-{x.max():.2f}" if len(x) else "-"))
    if trots is not None:
        level = (trots.tilt1 == "level") & (trots.tilt2 == "level")
        g = level.groupby(pd.cut(trots.pitch0, CANTER_BINS), observed=False)
        t["fast_trots_level"] = [f"{int(k)} of {n}" for k, n in zip(g.sum(), g.size())]
    t.index = mrad_labels(t.index)
    t.index.name = "k2 = 0 late-stance pitch, mrad"
    return t




def figure(s: pd.DataFrame, path: Path, analysis: AnalysisConfig = AnalysisConfig()) -> list[Path]:
    """The feedback's lag against the k2 = 0 trot's late-stance pitch, one panel per trotting band; the shaded band
    and the dashed lines are the analysis's tilt and split thresholds."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from gaitsim.figures import save
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6), sharey=True, constrained_layout=True)
    for ax, (lo, hi) in zip(axes, BANDS[1:]):
        x = s[(s.speed0 >= lo) & (s.speed0 < hi)]
        level, split = analysis.tilt_threshold, analysis.level_threshold
        ax.axvspan(-np.degrees(level), np.degrees(level), color="0.9", lw=0)
        for lim in (split, -split):
            ax.axhline(lim, color="k", lw=0.8, ls="--")
        for gait in ("trot", "LS-walk", "DS-walk"):
            colour = STYLE[FAMILY[gait]][1]
            g = x[x.gait == gait]
            ax.scatter(np.degrees(g.pitch0), g.lag, s=7, color=colour, label=f"{gait} ({len(g)})")
        r = np.corrcoef(x.pitch0, x.lag)[0, 1] if len(x) > 2 else float("nan")
        ax.set_title(f"k2 = 0 speed {lo}-{hi} m/s: {len(x)} episodes, r = {r:.2f}", fontsize=9)
        ax.set_xlabel("k2 = 0 trot's late-stance pitch [deg] (+ nose-down)")
        ax.legend(fontsize=7, loc="upper right")
    axes[0].set_ylabel("k2 > 0 lag, mean of the pairs [stride] (+ fore first)")
    fig.suptitle("The feedback splits the trot the way the trot without it is tilted (studies/basic_tilt.py); "
                 "grey: the 'level' band, dashed: the 0.05 split threshold", fontsize=8)
    return save(fig, path)


def canter_figure(c: pd.DataFrame, trots: pd.DataFrame, path: Path,
                  analysis: AnalysisConfig = AnalysisConfig()) -> list[Path]:
    """Left: each L-/R-canter's in-phase pair pitch against the k2 = 0 trot's, filled where the canter is in its own
    cell. Right: each fast trot's pitch over its two pairs against the same, filled where both pairs read level. The
    shaded band is the analysis's 'level'; where both panels are mostly filled is the window for gap 6."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from gaitsim.figures import save
    fig, axes = plt.subplots(1, 2, figsize=(9, 3.6), sharex=True, sharey=True, constrained_layout=True)
    level = np.degrees(analysis.tilt_threshold)
    panels = [(axes[0], c, c.in_phase_pitch, c.own_cell, "tab:orange", "canter's in-phase pair",
               "L-/R-canters", "in their own cell"),
              (axes[1], trots, trots.pitch, (trots.tilt1 == "level") & (trots.tilt2 == "level"), "0.4",
               "trot, mean of its pairs", "trots, k2 = 0 speed 1.2-2.0 m/s", "level over both pairs")]
    for ax, df, y, good, colour, ylabel, what, filled in panels:
        ax.axhspan(-level, level, color="0.9", lw=0)
        ax.axvspan(-level, level, color="0.95", lw=0)
        x = np.degrees(df.pitch0)
        ax.scatter(x[good], np.degrees(y[good]), s=8, color=colour, label=f"{filled} ({int(good.sum())})")
        ax.scatter(x[~good], np.degrees(y[~good]), s=8, facecolors="none", edgecolors=colour, lw=0.6,
                   label=f"not ({int((~good).sum())})")
        ax.set_title(f"{what}: {len(df)}", fontsize=9)
        ax.set_xlabel("k2 = 0 trot's late-stance pitch [deg] (+ nose-down)")
        ax.set_ylabel(f"k2 > 0 late-stance pitch, {ylabel} [deg]", fontsize=8)
        ax.legend(fontsize=7, loc="upper left")
    fig.suptitle("The canters' cell and the fast trot's cell want different k2 = 0 tilts (studies/basic_tilt.py "
                 "--canters); grey: the 'level' band", fontsize=8)
    return save(fig, path)


def map_figure(d: pd.DataFrame, path: Path, analysis: AnalysisConfig = AnalysisConfig(),
               shipped_folder: str = "paper") -> list[Path]:
    """Every paired k2 > 0 episode at (the k2 = 0 trot's measured speed, its late-stance pitch), coloured by its gait's
    family (a little jitter: the seeds of one setting share a point); the line is the shipped model's k2 = 0 trot
    (the episodes of ``shipped_folder`` without overrides: the main job's folder; other folders may hold a candidate
    set from the command line, which their episode names do not show), the shaded band the analysis's 'level'.
    (session 35)"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from gaitsim.figures import save
    rng = np.random.default_rng(0)
    fig, ax = plt.subplots(figsize=(8, 4.6), constrained_layout=True)
    level = np.degrees(analysis.tilt_threshold)
    ax.axhspan(-level, level, color="0.93", lw=0)
    fam = d.gait.map(lambda g: FAMILY.get(g, "other"))
    for name, (_, colour) in STYLE.items():
        g = d[fam == name]
        if name == "other" and g.empty:
            continue
        x = g.speed0 + rng.uniform(-0.012, 0.012, len(g))
        y = np.degrees(g.pitch0) + rng.uniform(-0.012, 0.012, len(g))
        ax.scatter(x, y, s=5, color=colour, alpha=0.5, lw=0, label=f"{name} ({len(g)})")
    shipped = d[(d.folder == shipped_folder) & (d.variant == "")]
    if len(shipped):
        line = shipped.groupby("target")[["speed0", "pitch0"]].mean().sort_values("speed0")
        ax.plot(line.speed0, np.degrees(line.pitch0), color="k", lw=1.2, label="shipped path, k2 = 0")
    ax.set_xlabel("k2 = 0 trot's measured speed [m/s]")
    ax.set_ylabel("k2 = 0 trot's late-stance pitch [deg] (+ nose-down)")
    ax.legend(fontsize=7, loc="upper left", markerscale=2)
    ax.set_title(f"The k2 > 0 gait by the speed and tilt of the trot without feedback: {len(d)} episodes, "
                 f"{d.variant.nunique()} settings (studies/basic_tilt.py --map-figure)", fontsize=8)
    return save(fig, path)


MAP_SPEED_BINS = [0, 0.4, 0.9, 1.3, 1.6, 2.0, 2.4, 3.2]
MAP_PITCH_BINS = [-0.05, -0.008, -0.004, -0.002, 0.0, 0.002, 0.004, 0.006, 0.01, 0.05]


def family_table(d: pd.DataFrame) -> pd.DataFrame:
    """Episodes of each gait family per band of the k2 = 0 speed (columns) and of its pitch (rows), as 'n family'."""
    short = d.gait.map(lambda g: STYLE[FAMILY.get(g, "other")][0])
    t = pd.crosstab(pd.cut(d.pitch0, MAP_PITCH_BINS), pd.cut(d.speed0, MAP_SPEED_BINS), values=short,
                    aggfunc=lambda x: " ".join(f"{k}{v}" for k, v in x.value_counts().items()))
    t.index = mrad_labels(t.index)
    t.columns = [f"{iv.left:g}-{iv.right:g}" for iv in t.columns]
    t.index.name = "k2 = 0 pitch [mrad] \\ speed [m/s]"
    return t.fillna("")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("folders", nargs="+", type=Path)
    ap.add_argument("--figure", type=Path, help="also draw the two trotting bands here (.png and .svg)")
    ap.add_argument("--with-pushes", action="store_true", help="keep the pushed episodes (studies/push_trot.yaml)")
    ap.add_argument("--canters", action="store_true",
                    help="also the L-/R-canters: their cell and in-phase pair against the k2 = 0 trot's pitch")
    ap.add_argument("--canter-figure", type=Path, help="with --canters, draw them beside the fast trots here")
    ap.add_argument("--map-figure", type=Path, help="every gait by the k2 = 0 trot's speed and tilt, drawn here")
    args = ap.parse_args()
    every = pd.concat([paired(f, args.with_pushes) for f in args.folders], ignore_index=True)
    d = distinct(every)
    s = d[d.gait.isin(SYMMETRIC)]
    print(f"{len(d)} k2 > 0 episodes beside a k2 = 0 control ({d.variant.nunique()} parameter sets, "
          f"{d.folder.nunique()} folders; {len(every) - len(d)} repeats of the same run in another folder left out); "
          f"{len(s)} of them trot, LS- or DS-walk")
    for lo, hi in BANDS:
        x = s[(s.speed0 >= lo) & (s.speed0 < hi)]
        if len(x) < 3:
            continue
        r = np.corrcoef(x.pitch0, x.lag)[0, 1]
        print(f"\nk2 = 0 speed {lo}-{hi} m/s: {len(x)} episodes, r(pitch0, lag) = {r:.2f}")
        t = x.groupby(pd.cut(x.pitch0, PITCH_BINS), observed=True).agg(
            episodes=("lag", "size"), median_lag=("lag", "median"),
            LS=("gait", lambda g: int((g == "LS-walk").sum())), DS=("gait", lambda g: int((g == "DS-walk").sum())))
        t.index = mrad_labels(t.index)
        t.index.name = "k2 = 0 late-stance pitch, mrad"
        print(t.round(3).to_string())
    if args.canters:
        c = canter_cells(d)
        print(f"\nL- and R-canters: {len(c)}, {int(c.own_cell.sum())} in their own cells; "
              f"r(pitch0, in-phase pitch) = {np.corrcoef(c.pitch0, c.in_phase_pitch)[0, 1]:.2f}")
        print(canter_table(c, fast_trots(d)).round(1).to_string())
        if args.canter_figure:
            print("wrote", ", ".join(str(p) for p in canter_figure(c, fast_trots(d), args.canter_figure)))
    if args.map_figure:
        print("\nGait families (T trot, LS / DS patterns, C L-/R-canter, G gallop, U unusual canter) by the k2 = 0 "
              "trot's pitch and speed:")
        print(family_table(d).to_string())
        print("wrote", ", ".join(str(p) for p in map_figure(d, args.map_figure)))
    if args.figure:
        print("wrote", ", ".join(str(p) for p in figure(s, args.figure)))


if __name__ == "__main__":
    main()
