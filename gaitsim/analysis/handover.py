"""What a diagonal pair's first lift-off follows: the last touchdown of another foot before it.

The paper reads the load difference within a pair from the body's tilt over the pair's stance
(nose down loads the fore leg, so the hind leg lifts first). A walk has a second source of that
difference: a foot that lands takes load from the feet already down (unloading is the classic
trigger of swing, the load feedback of Fig. 1), so the leg of a pair that lifts first may be the
one a neighbour has just relieved. This module names, for each stride and pair, the leg that lifted
first (by the CPG's swing onsets, as the lags) and the foot that landed last before that onset: its
relation to the lifting leg (ipsilateral, contralateral or diagonal) and how long before.

Touchdowns are the starts of ``footfalls.stance`` (impact rebounds filled). A touchdown more than
one stride before the onset is not counted (a foot that did not land in that stride).
"""
from __future__ import annotations

import numpy as np

from gaitsim.analysis.footfalls import touchdowns
from gaitsim.analysis.gaits import PAIRS

RELATIONS = ("ipsilateral", "contralateral", "diagonal")


def relation(leg: int, other: int) -> str:
    """How ``other`` stands to ``leg`` (indices LF, RF, LH, RH = 0-3): same side, same girdle, or diagonal."""
    if leg == other:
        raise ValueError("a leg has no relation to itself here")
    same_girdle = (leg < 2) == (other < 2)
    same_side = (leg % 2) == (other % 2)
    if same_girdle:
        return "contralateral"
    return "ipsilateral" if same_side else "diagonal"


def last_touchdown(td: list[np.ndarray], leg: int, t: float, within: float) -> tuple[int, float] | None:
    """(foot, time) of the latest touchdown of a foot other than ``leg`` in (t - within, t); None if none."""
    best = None
    for j, times in enumerate(td):
        if j == leg:
            continue
        before = times[(times < t) & (times > t - within)]
        if len(before) and (best is None or before[-1] > best[1]):
            best = (j, float(before[-1]))
    return best


def pair_handovers(traces: dict, strides_: list) -> list[dict]:
    """Per stride (``gaits.Stride``), per pair: ``{pair: (first, relation, delay)}``.

    ``first`` is 'fore' or 'hind' (the pair's leg whose swing onset is earlier), ``relation`` the
    foot that landed last before that onset as seen from the lifting leg, ``delay`` the time from
    that touchdown to the onset in s. ('none', 'none', nan) when an onset or a touchdown is missing."""
    td = touchdowns(traces["legs/contact"], traces["time"])
    out = []
    for s in strides_:
        row = {}
        for name, (fore, hind) in PAIRS.items():
            row[name] = ("none", "none", float("nan"))
            on = s.pair_onsets(name)
            if on is None:
                continue
            t_f, t_h = on
            first, leg, t = ("fore", fore, t_f) if t_f <= t_h else ("hind", hind, t_h)
            hit = last_touchdown(td, leg, t, within=s.period)
            if hit is not None:
                row[name] = (first, relation(leg, hit[0]), t - hit[1])
        out.append(row)
    return out
