"""Checks on the gait names themselves, from the per-stride table of a report (``report.collect``).

- ``footfall_crosstab``: every stride named twice, from its swing onsets (the paper's names) and
  from its footfall order alone (``footfalls``);
- ``level_threshold_sensitivity``: how many steady episodes of each gait there would be were the
  lag threshold that separates "level" from a split pair another value, and how many of them would sit in
  their own 3x3 cell (a reading aid: the configured threshold is not re-tuned to it).
"""
from __future__ import annotations

import pandas as pd

from gaitsim.analysis.gaits import GAITS, gait_name, longest_run, most_common_state
from gaitsim.analysis.table import rule_share

LEVEL_THRESHOLDS = (0.03, 0.04, 0.05, 0.06, 0.07)   # fraction of a stride
NEAR = 0.005   # half-width of the |lag| band counted around each threshold


def footfall_crosstab(st: pd.DataFrame) -> str:
    """Markdown: strides named from their swing onsets (rows) and from their footfall order alone
    (columns; 'other': an order no gait name implies, 'none': a foot did not land exactly once)."""
    if st.empty or "footfall_gait" not in st:
        return "(no strides)\n"
    cols = [g for g in GAITS if (st.footfall_gait == g).any()] + \
        [c for c in ("other", "none") if (st.footfall_gait == c).any()]
    lines = ["| by swing onsets \\ by footfalls | " + " | ".join(cols) + " | strides | same name |",
             "|---|" + "---|" * (len(cols) + 2)]
    for g in [g for g in GAITS if (st.gait == g).any()]:
        d = st[st.gait == g]
        counts = d.footfall_gait.value_counts()
        same = int(counts.get(g, 0))
        lines.append(f"| {g} | " + " | ".join(str(int(counts.get(c, 0))) for c in cols)
                     + f" | {len(d)} | {100 * same / len(d):.0f}% |")
    return "\n".join(lines) + "\n"


def relabel_episodes(st: pd.DataFrame, threshold: float, steady_strides: int) -> pd.DataFrame:
    """Per episode (file): the gait held longest when the strides' lags are named with ``threshold``,
    and whether it held ``steady_strides`` in a row (as ``gaits.episode_gait`` does). Where the strides carry
    their tilts (``tilt_pair1/2``), also the episode's tilts over that gait's strides, as ``summarize`` reads them."""
    rows = []
    tilts = {"tilt_pair1", "tilt_pair2"} <= set(st.columns)
    for f, d in st.groupby("file", sort=False):
        labels = [gait_name(a, b, threshold) for a, b in zip(d.lag1, d.lag2)]
        g, run = longest_run(labels)
        row = {"file": f, "gait": g, "steady": run >= steady_strides}
        if tilts:
            mine = d[[x == g for x in labels]]
            mine = mine if len(mine) else d
            row.update(tilt_pair1=most_common_state(mine.tilt_pair1), tilt_pair2=most_common_state(mine.tilt_pair2))
        rows.append(row)
    return pd.DataFrame(rows)


def _rule_share(e: pd.DataFrame) -> str:
    """'k of n (p%)': the steady episodes with a tilt on both pairs that sit in their gait's 3x3 cell."""
    k, n = rule_share(e)
    return f"{k} of {n} ({100 * k / n:.0f}%)" if n else "-"


def level_threshold_sensitivity(st: pd.DataFrame, steady_strides: int,
                                thresholds=LEVEL_THRESHOLDS, configured: float = 0.05) -> str:
    """Markdown: steady episodes per gait (rows) at each level threshold (columns)."""
    if st.empty:
        return "(no strides)\n"
    counts, shares = {}, {}
    for th in thresholds:
        e = relabel_episodes(st, th, steady_strides)
        counts[th] = e[e.steady].gait.value_counts()
        shares[th] = _rule_share(e) if "tilt_pair1" in e else None
    head = [f"{th:g}" + (" (configured)" if abs(th - configured) < 1e-12 else "") for th in thresholds]
    lines = ["| gait | " + " | ".join(head) + " |", "|---|" + "---|" * len(thresholds)]
    for g in GAITS:
        cells = [str(int(counts[th].get(g, 0))) for th in thresholds]
        lines.append(f"| {g} | " + " | ".join(cells) + " |")
    lines.append("| not steady | " + " | ".join(
        str(st.file.nunique() - int(counts[th].sum())) for th in thresholds) + " |")
    if all(v is not None for v in shares.values()):
        lines.append("| in their 3x3 cell | " + " | ".join(shares[th] for th in thresholds) + " |")
    # how many pair-strides sit at the threshold: a threshold in a valley of the |lag| distribution renames few
    lags = pd.concat([st.lag1, st.lag2]).abs()
    lines.append(f"| pair-strides with \\|lag\\| within {NEAR:g} of it | "
                 + " | ".join(str(int(((lags - th).abs() < NEAR).sum())) for th in thresholds) + " |")
    return "\n".join(lines) + "\n"
