"""Gait names from the swing onsets of the four legs (the paper's nine classes).

Lag of a diagonal pair = (hind swing onset - fore swing onset) / stride, the hind onset
being the one nearest to the fore onset (a lag beyond half a stride, from a missed onset, is NaN). Positive: the fore leg lifts first, which the paper's rule ties to the body
tilted *up* over that pair (the hind leg is more loaded and held longer in stance);
negative: tilted *down*; |lag| < level_threshold: level (in phase).

1st diagonal pair = RF + LH, 2nd = LF + RH (paper Fig. 5).
"""
from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

import numpy as np

from gaitsim.analysis.events import wrap

LF, RF, LH, RH = 0, 1, 2, 3
PAIRS = {"pair1": (RF, LH), "pair2": (LF, RH)}  # (fore, hind)
STATES = ("down", "level", "up")

# (1st pair, 2nd pair) -> gait, paper Fig. 5(c) / model-notes.md.
GAIT_TABLE = {
    ("level", "level"): "trot",
    ("up", "up"): "LS-walk",
    ("down", "down"): "DS-walk",
    ("up", "level"): "R-canter",
    ("level", "up"): "L-canter",
    ("down", "level"): "U-canter-1",
    ("level", "down"): "U-canter-2",
    ("up", "down"): "RT-gallop",
    ("down", "up"): "LT-gallop",
}
GAITS = tuple(GAIT_TABLE.values())
DESCRIPTION = {
    "trot": "trot (diagonal pairs in phase)",
    "LS-walk": "lateral sequence walk, LF-RH-RF-LH",
    "DS-walk": "diagonal sequence walk, LF-LH-RF-RH",
    "R-canter": "right-lead canter, (LF+RH)-RF-LH",
    "L-canter": "left-lead canter, LF-RH-(RF+LH)",
    "U-canter-1": "unusual canter: 1st pair down, 2nd level (not seen in animals)",
    "U-canter-2": "unusual canter: 1st pair level, 2nd down (not seen in animals)",
    "RT-gallop": "right-lead transverse gallop, LF-RF-LH-RH",
    "LT-gallop": "left-lead transverse gallop, LF-RH-LH-RF",
}
# The paper's main gaits, mirror images merged (its Fig. 4 sequences are written in these).
FAMILY = {"LS-walk": "walk", "DS-walk": "walk", "trot": "trot", "R-canter": "canter", "L-canter": "canter",
          "RT-gallop": "gallop", "LT-gallop": "gallop", "U-canter-1": "unusual canter",
          "U-canter-2": "unusual canter"}


def follows(gaits: list[str], families: tuple[str, ...] | list[str]) -> bool:
    """True when the families of ``gaits`` contain ``families`` in this order (others between allowed)."""
    it = iter(FAMILY.get(g, g) for g in gaits)
    return all(any(f == want for f in it) for want in families)


def most_common_state(states) -> str:
    """The tilt state most of a gait's strides read ('none' left out; ties to the first met): the episode's tilt
    over a pair (``summarize``, and the report's threshold tables that rename strides)."""
    c = Counter(x for x in states if x != "none")
    return c.most_common(1)[0][0] if c else "none"


def lag_state(lag: float, level_threshold: float) -> str:
    if not np.isfinite(lag):
        return "none"
    if abs(lag) < level_threshold:
        return "level"
    return "up" if lag > 0 else "down"


def gait_name(lag1: float, lag2: float, level_threshold: float) -> str:
    key = (lag_state(lag1, level_threshold), lag_state(lag2, level_threshold))
    return GAIT_TABLE.get(key, "none")


@dataclass
class Stride:
    start: float            # s, LF swing onset that opens the stride
    period: float           # s
    onsets: tuple           # s, the swing onsets paired in this stride: LF (= start), RF, LH, RH (nan if none)
    lag1: float             # 1st pair (RF fore, LH hind), fraction of the stride
    lag2: float             # 2nd pair (LF fore, RH hind)
    gait: str

    def lag(self, pair: str) -> float:
        """The lag of ``pair`` ('pair1' or 'pair2'); nan when an onset was missed."""
        return self.lag1 if pair == "pair1" else self.lag2

    def pair_onsets(self, pair: str) -> tuple[float, float] | None:
        """The swing onsets (fore, hind) of ``pair`` that its lag pairs; None without a lag (an onset
        missed: the far onset kept in ``onsets`` may then be another stride's)."""
        if not np.isfinite(self.lag(pair)):
            return None
        fore, hind = PAIRS[pair]
        return self.onsets[fore], self.onsets[hind]

    @property
    def rf_phase(self) -> float:
        """RF's swing onset within the LF stride, in [0, 1): 0.5 when the fore legs alternate."""
        return (self.onsets[1] - self.start) / self.period


def _nearest(times: np.ndarray, t: float) -> float:
    if len(times) == 0:
        return np.nan
    return float(times[np.argmin(np.abs(times - t))])


def strides(onsets: list[np.ndarray], level_threshold: float, t_from: float = 0.0) -> list[Stride]:
    """Cut the record into strides at LF swing onsets and measure each pair's lag.

    The lag of a pair is taken between a fore-leg onset and the *nearest* hind-leg onset, so
    no wrapping is needed and there is no jump at a window edge; a lag beyond half a stride (the
    nearest onset belongs to another stride: an onset was missed) is NaN.
    """
    ref = onsets[LF][onsets[LF] >= t_from]
    out = []
    for t0, t1 in zip(ref[:-1], ref[1:]):
        period = t1 - t0
        rf = onsets[RF][(onsets[RF] >= t0) & (onsets[RF] < t1)]
        t_rf = float(rf[0]) if len(rf) == 1 else np.nan
        t_lh = _nearest(onsets[LH], t_rf) if np.isfinite(t_rf) else np.nan
        t_rh = _nearest(onsets[RH], t0)
        lag1 = (t_lh - t_rf) / period
        lag2 = (t_rh - t0) / period
        if abs(lag1) > 0.5:
            lag1 = np.nan
        if abs(lag2) > 0.5:
            lag2 = np.nan
        out.append(Stride(float(t0), float(period), (float(t0), t_rf, t_lh, t_rh), float(lag1), float(lag2),
                          gait_name(lag1, lag2, level_threshold)))
    return out


def longest_run(labels: list[str]) -> tuple[str, int]:
    """The label with the longest run of consecutive strides, and that run's length."""
    best, best_n, cur, n = "none", 0, None, 0
    for g in labels:
        n = n + 1 if g == cur else 1
        cur = g
        if n > best_n and g != "none":
            best, best_n = g, n
    return best, best_n


def episode_gait(st: list[Stride], steady_strides: int) -> tuple[str, bool, dict]:
    """(gait, steady?, counts): the gait held longest; steady if it held >= steady_strides in a row."""
    labels = [s.gait for s in st]
    gait, run = longest_run(labels)
    return gait, run >= steady_strides, dict(Counter(labels))
