"""The 3x3 tilt-to-gait table (paper Fig. 5c), built from measured episodes.

Rows: measured late-stance tilt over the 1st diagonal pair (RF+LH); columns: over the 2nd
(LF+RH). Each cell lists the gaits observed there (steady episodes, with counts) beside the
gait the paper's rule predicts for that cell.
"""
from __future__ import annotations

import math

import numpy as np
import pandas as pd

from gaitsim.analysis.gaits import GAIT_TABLE, GAITS, STATES


def obeys_rule(df: pd.DataFrame) -> pd.Series:
    """Per row (steadiness not checked): its measured tilts are the cell whose predicted gait is its gait."""
    return pd.Series([GAIT_TABLE.get((a, b)) == g for a, b, g in zip(df.tilt_pair1, df.tilt_pair2, df.gait)],
                     index=df.index, dtype=bool)


def _rule_episodes(df: pd.DataFrame) -> pd.DataFrame:
    """The episodes the rule's share counts: steady ones with a measured tilt on both pairs."""
    d = _steady(df)
    return d[d.tilt_pair1.isin(STATES) & d.tilt_pair2.isin(STATES)] if not d.empty else d


def rule_share(df: pd.DataFrame) -> tuple[int, int]:
    """(episodes obeying the rule, episodes with a measured tilt on both pairs), steady ones only."""
    d = _rule_episodes(df)
    return (int(obeys_rule(d).sum()), len(d)) if not d.empty else (0, 0)


def rule_share_by_gait(df: pd.DataFrame) -> dict[str, tuple[int, int]]:
    """``rule_share`` per gait: {gait: (episodes obeying, episodes counted)}, the gaits in the order of the table's
    names. The overall share depends on how many episodes of each gait a grid holds; this does not."""
    d = _rule_episodes(df)
    if d.empty:
        return {}
    order = {g: i for i, g in enumerate(GAITS)}
    groups = sorted(d.assign(ok=obeys_rule(d)).groupby("gait").ok, key=lambda kv: order.get(kv[0], len(order)))
    return {g: (int(ok.sum()), len(ok)) for g, ok in groups}


ROLE = {"up": "fore first", "level": "in phase", "down": "hind first"}  # a pair's lag as its gait's name has it


# What a pair's tilt is read against: its lag (+ fore leg first; the rule's way is the opposite sign of the pitch),
# or its fore - hind stance duration (the load feedback's own effect; the rule's way is the pitch's sign).
MEASURES = {"lag": ("lag{k}", -1), "stance": ("stance_diff_pair{k}", +1)}


def lag_tilt_gradient(df: pd.DataFrame, measure: str = "lag", feedback: bool = True) -> pd.DataFrame:
    """The rule read as a gradient, without the tilt and lag thresholds. Each pair of a steady episode has the
    role its gait's name gives it (in phase, fore leg first, hind leg first: the cell of Fig. 5c the gait is
    named from); per gait and role: the least-squares slope of the pair's ``measure`` on the pitch over its stance
    (stride per rad, across the gait's episodes), Pearson's r, and how many pairs go the rule's way. For the lag
    (``measure="lag"``): pitch > 0, nose-down, loads the fore leg, whose swing then starts later: lag < 0;
    nose-up, lag > 0. For ``measure="stance"`` the fore minus hind stance duration (``tilt.stance_differences``):
    nose-down, the fore stance longer (> 0). A row "all" per role pools the gaits (sign count only). The 3x3
    table asks whether an in-phase pair's tilt lies in the level band; this asks whether its small lag still
    follows its tilt, as the rule's mechanism says it should; the stance reading asks whether the feedback
    lengthens the loaded leg's stance even where the lag, the offset the pair landed with, does not follow.
    ``feedback=False``: the same on the steady k2 = 0 episodes (trots), the control: what the stance differences
    do without the load feedback."""
    column, way = MEASURES[measure]
    d = _steady(df, feedback)
    cols = ["gait", "pair", "pairs", "slope", "r", "rule_sign", "tilt_min", "tilt_max"]
    need = {"pitch_pair1", "pitch_pair2", column.format(k=1), column.format(k=2)}
    if d.empty or not need <= set(d.columns):
        return pd.DataFrame(columns=cols)
    d = d[d.gait.isin(GAITS) & np.isfinite(d[sorted(need)].astype(float)).all(axis=1)]
    if d.empty:
        return pd.DataFrame(columns=cols)
    named = {g: cell for cell, g in GAIT_TABLE.items()}
    pairs = pd.DataFrame([{"gait": r.gait, "pair": ROLE[named[r.gait][k]],
                           "tilt": float(getattr(r, f"pitch_pair{k + 1}")),
                           "y": float(getattr(r, column.format(k=k + 1)))}
                          for r in d.itertuples() for k in (0, 1)])
    rows = []
    for role in ROLE.values():
        for g in [*GAITS, "all"]:
            sub = pairs[(pairs.pair == role) & ((pairs.gait == g) | (g == "all"))]
            if sub.empty:
                continue
            x, y = sub.tilt.to_numpy(), sub.y.to_numpy()
            # pooled over gaits, slope and r would mostly measure the gaits' clusters: the sign count only
            varied = g != "all" and len(x) >= 3 and np.ptp(x) > 0 and np.ptp(y) > 0
            rows.append({"gait": g, "pair": role, "pairs": len(x),
                         "slope": float(np.polyfit(x, y, 1)[0]) if varied else np.nan,
                         "r": float(np.corrcoef(x, y)[0, 1]) if varied else np.nan,
                         "rule_sign": int((np.sign(y) == way * np.sign(x)).sum()),
                         "tilt_min": float(x.min()), "tilt_max": float(x.max())})
    return pd.DataFrame(rows, columns=cols)


GRADIENT_TITLE = "The rule as a gradient (no thresholds)"   # its section's heading in every table file
GRADIENT_INTRO = ("Steady episodes: each pair by the role its gait's name gives it (in phase, fore leg first, hind "
                  "leg first), its pitch over the pair's stance (the 3x3 table's tilt, + nose-down) against its "
                  "lag (+ fore leg first). The rule's way: nose-down, lag < 0; nose-up, lag > 0. Slope and r are "
                  "across the gait's episodes (gaitsim.analysis.table.lag_tilt_gradient).\n\n")
STANCE_INTRO = ("The same pairs, the pitch against the fore minus hind stance duration (the CPG's stance, from "
                "each leg's swing end to the swing onset the lag takes; episode medians): what the load feedback "
                "itself does. The rule's way: nose-down, the fore stance longer (> 0); nose-up, shorter. The lag is "
                "the touchdown offset minus this difference (docs/analysis.md), so a pair can lag against its "
                "tilt while the feedback lengthens the right leg's stance.\n\n")


def lag_tilt_gradient_markdown(df: pd.DataFrame) -> str:
    """``lag_tilt_gradient`` as Markdown tables under a line saying what each holds, the lag's and (where the
    episodes carry stance differences) the stance durations'; slopes in stride per degree and tilts in degrees
    (prose units)."""
    g = lag_tilt_gradient(df)
    if g.empty:
        return "(no steady k2 > 0 episodes with pair tilts)\n"
    out = GRADIENT_INTRO + _gradient_rows(g, "lag", 4)
    stance = lag_tilt_gradient(df, "stance")
    if not stance.empty:   # stance differences are tens of times smaller than lags: one more digit
        out += "\n" + STANCE_INTRO + _gradient_rows(stance, "fore - hind stance", 5)
        control = lag_tilt_gradient(df, "stance", feedback=False)
        control = control[(control.gait == "trot") & (control.pair == "in phase")]
        for r in control.itertuples():
            slope, corr = _slope_and_r(r, 5)
            out += (f"\nControl without load feedback (k2 = 0, steady trots): fore - hind stance per degree of tilt "
                    f"{slope} stride/deg (r {corr}), the rule's way {r.rule_sign}/{r.pairs} pairs, tilts "
                    f"{math.degrees(r.tilt_min):+.2f} to {math.degrees(r.tilt_max):+.2f} deg.\n")
    return out


def _slope_and_r(r, digits: int) -> tuple[str, str]:
    """A gradient row's slope (stride per degree) and r as text, '-' where not measured."""
    return (f"{r.slope * math.pi / 180:+.{digits}f}" if np.isfinite(r.slope) else "-",
            f"{r.r:+.2f}" if np.isfinite(r.r) else "-")


def _gradient_rows(g: pd.DataFrame, what: str, digits: int) -> str:
    lines = [f"| gait | pair (as named) | pairs | {what} per degree of tilt [stride/deg] | Pearson r | "
             f"{what} the rule's way | tilt range [deg] |", "|---|---|---|---|---|---|---|"]
    for r in g.itertuples():
        slope, corr = _slope_and_r(r, digits)
        lines.append(f"| {r.gait} | {r.pair} | {r.pairs} | {slope} | {corr} | {r.rule_sign}/{r.pairs} | "
                     f"{math.degrees(r.tilt_min):+.2f} to {math.degrees(r.tilt_max):+.2f} |")
    return "\n".join(lines) + "\n"


POPULATION = "steady constant-speed episodes with k2 > 0"


def wilson_interval(k: int, n: int, z: float = 1.96) -> tuple[float, float]:
    """Wilson score interval (95% for z = 1.96) of a share k/n, as fractions.

    Used as a reading aid for the rule's agreement: it treats each episode as an independent
    trial over initial states, which the speeds sharing seeds only approximate. Unlike the normal
    approximation it stays inside [0, 1] and is usable at small n and at k = 0 or n.
    """
    if n <= 0:
        return math.nan, math.nan
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, centre - half), min(1.0, centre + half)


def chance_share(df: pd.DataFrame, permutations: int = 10000, seed: int = 0) -> dict:
    """What the rule's agreement would be by chance: the gaits shuffled among the same episodes.

    The episodes of ``rule_share`` (steady, both tilts measured) keep their measured tilts; their
    gait labels are permuted ``permutations`` times (a fixed ``seed``, so the report is
    reproducible). Returns the observed count ``k`` of ``n``, the shuffles' mean and central 95%
    range, and the one-sided permutation p-value (1 + shuffles reaching k) / (1 + permutations).
    The gait mix and the tilt mix are kept, so a table that agreed only because most episodes
    are level trots would score about as well shuffled. Like ``wilson_interval`` it treats the
    episodes as exchangeable, which episodes sharing seeds and speeds only approximate."""
    d = _rule_episodes(df)
    n = len(d)
    if n == 0:
        return {"k": 0, "n": 0, "mean": math.nan, "lo": math.nan, "hi": math.nan, "p": math.nan,
                "reached": 0, "permutations": permutations}
    # obeys_rule's comparison, vectorised for the shuffles: the cell's predicted gait against the label
    predicted = np.array([GAIT_TABLE[(a, b)] for a, b in zip(d.tilt_pair1, d.tilt_pair2)])
    gaits = d.gait.to_numpy()
    k = int((predicted == gaits).sum())   # obeys_rule(d).sum(), rule_share's count (tested)
    rng = np.random.default_rng(seed)
    hits = np.array([(predicted == rng.permutation(gaits)).sum() for _ in range(permutations)])
    lo, hi = np.percentile(hits, [2.5, 97.5])
    return {"k": k, "n": n, "mean": float(hits.mean()), "lo": float(lo), "hi": float(hi),
            "reached": int((hits >= k).sum()), "permutations": permutations,
            "p": (1 + int((hits >= k).sum())) / (1 + permutations)}


def chance_text(df: pd.DataFrame) -> str:
    """One line: the agreement against the shuffled gaits' (all episodes, and without the trots)."""
    parts, sizes, c = [], [], {}
    for label, sub in (("all", df), ("without the trots", df[df.gait != "trot"] if "gait" in df.columns else df)):
        c = chance_share(sub)
        if c["n"] and c["n"] not in sizes:   # no second line when there is no trot to leave out
            sizes.append(c["n"])
            p = (f"no shuffle reached {c['k']}, p <= {c['p']:.4f}" if not c["reached"]
                 else f"{c['reached']} shuffles reached {c['k']}, p = {c['p']:.4f}")
            parts.append(f"{label}: {c['k']}/{c['n']} against {c['mean']:.1f} by chance (95% of shuffles "
                         f"{c['lo']:.0f}-{c['hi']:.0f}; {p})")
    if not parts:
        return ""
    return (f"By chance (the gaits shuffled among the same episodes, {c['permutations']:,} times, seed 0; "
            "tilts kept): " + "; ".join(parts) + ".")


def share_text(k: int, n: int) -> str:
    """'k/n (p%; 95% interval lo-hi%)' for a share of episodes."""
    if not n:
        return "0/0"
    lo, hi = wilson_interval(k, n)
    return f"{k}/{n} ({100 * k / n:.0f}%; 95% Wilson interval {100 * lo:.0f}-{100 * hi:.0f}%)"


def rule_population(df: pd.DataFrame, feedback: bool = True) -> pd.DataFrame:
    """The episodes the rule is about: finished (status ok), at constant speed, with load feedback.

    A k2 = 0 trot cannot split a pair whatever its tilt, and a ramp has no one gait, so neither
    belongs in the table; the columns ``status``, ``ramp`` and ``k2`` are used where present
    (``classify_file`` and ``classify_sweep`` rows carry them). ``feedback=False`` selects the same
    episodes without load feedback (k2 = 0) instead: the control of ``lag_tilt_gradient``."""
    keep = pd.Series(True, index=df.index)
    if "status" in df.columns:
        keep &= df.status == "ok"
    if "ramp" in df.columns:
        keep &= ~df.ramp.map(lambda v: v is True or str(v) == "True")
    if "k2" in df.columns:
        k2 = pd.to_numeric(df.k2, errors="coerce")
        keep &= k2 > 0 if feedback else k2 == 0
    elif not feedback:
        keep &= False
    return df[keep]


def _steady(df: pd.DataFrame, feedback: bool = True) -> pd.DataFrame:
    need = {"steady", "tilt_pair1", "tilt_pair2", "gait"}
    if not need <= set(df.columns):
        return df.iloc[0:0]
    d = rule_population(df, feedback)
    return d[d.steady.astype(bool)]


def cells_with_their_gait(df: pd.DataFrame) -> set[tuple[str, str]]:
    """The (1st, 2nd) tilt cells in which at least one steady episode shows the gait the rule predicts."""
    d = _steady(df)
    d = d[obeys_rule(d)]
    return set(zip(d.tilt_pair1, d.tilt_pair2))


def tilt_table(df: pd.DataFrame) -> pd.DataFrame:
    """3x3 DataFrame of 'observed (count); rule: predicted' strings."""
    d = _steady(df)
    cells = {}
    for t1 in STATES:
        row = {}
        for t2 in STATES:
            sub = d[(d.tilt_pair1 == t1) & (d.tilt_pair2 == t2)] if not d.empty else d
            counts = sub.gait.value_counts() if not sub.empty else {}
            seen = ", ".join(f"{g} x{n}" for g, n in dict(counts).items()) or "-"
            row[f"2nd {t2}"] = f"{seen} (rule: {GAIT_TABLE[(t1, t2)]})"
        cells[f"1st {t1}"] = row
    return pd.DataFrame(cells).T


def tilt_table_markdown(df: pd.DataFrame) -> str:
    t = tilt_table(df)
    ok, n = rule_share(df)
    lines = ["| 1st pair (RF+LH) \\ 2nd pair (LF+RH) | " + " | ".join(t.columns) + " |",
             "|---|" + "---|" * len(t.columns)]
    for idx, r in t.iterrows():
        lines.append(f"| {idx} | " + " | ".join(r.values) + " |")
    share = share_text(ok, n)
    d = _steady(df)
    pushed = int((pd.to_numeric(d.push, errors="coerce").fillna(0) != 0).sum()) if "push" in d.columns else 0
    lines += ["", f"Of the {POPULATION}, those whose gait is the one the rule predicts from the measured tilts: "
                  f"{share}." + (f" {pushed} of them ran with a push on the torso (perturbation.push)." if pushed else ""),
              ""]
    chance = chance_text(df)
    if chance:
        lines += [chance, ""]
    return "\n".join(lines)


def rule_tables_markdown(df: pd.DataFrame) -> str:
    """The 3x3 table (``tilt_table_markdown``) and, under it, the rule read as a gradient
    (``lag_tilt_gradient_markdown``): what ``gaitsim classify --table`` writes."""
    return tilt_table_markdown(df) + f"\n## {GRADIENT_TITLE}\n\n" + lag_tilt_gradient_markdown(df)
