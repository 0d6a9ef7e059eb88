"""Gait measures from the feet alone: touchdown order and Hildebrand's diagonality.

The gait names (``gaits``) come from the CPG's swing onsets, as the paper orders its gaits by
flexor activation. This module reads the foot contacts (``legs/contact``) instead, a consistency
check that the animal-gait names also hold for the footfalls a biomechanist would film (it reads
the strides the swing onsets cut, with the same 0.05 threshold):

- **touchdowns**: a foot's contact starting after it was off the ground for at least
  ``MIN_AIR`` s. Rigid contacts bounce on impact: in the reproduction's episodes airs shorter
  than 72 ms are bounces, swings keep a foot up 102-190 ms, and no air lasts between
  (docs/analysis.md).
- **footfall order** of a stride: the phases at which the other three feet land between an LF
  touchdown and the next, read as a cycle from LF (as the paper writes its swing orders); feet
  landing within ``together`` of a stride of their neighbour are joined with '+'.
- **diagonality** (Hildebrand 1965): the fraction of the stride by which a fore foot's touchdown
  follows the ipsilateral hind foot's, per side; 0.5 in a trot, < 0.5 in lateral- and > 0.5 in
  diagonal-sequence gaits. Hildebrand defined it for symmetrical gaits (walks, trots), where both
  sides agree; in canters and gallops the two sides differ and are reported apart.
"""
from __future__ import annotations

import numpy as np

from gaitsim.analysis.gaits import LF, LH, RF, RH

LEGS = ("LF", "RF", "LH", "RH")
MIN_AIR = 0.08  # s: shorter airs are impact bounces (see above)

# The footfall order each gait name implies when the feet land in their swing order (paper Fig. 5c).
FOOTFALL_ORDER = {
    "trot": "(LF+RH)-(RF+LH)",
    "LS-walk": "LF-RH-RF-LH",
    "DS-walk": "LF-LH-RF-RH",
    "R-canter": "(LF+RH)-RF-LH",
    "L-canter": "LF-RH-(RF+LH)",
    "U-canter-1": "(LF+RH)-LH-RF",
    "U-canter-2": "LF-(RF+LH)-RH",
    "RT-gallop": "LF-RF-LH-RH",
    "LT-gallop": "LF-RH-LH-RF",
}


def stance(contact: np.ndarray, time: np.ndarray, min_air: float = MIN_AIR) -> np.ndarray:
    """Per leg, the foot contact with its impact bounces filled: True while on the ground.

    An air shorter than ``min_air`` s with contact on both sides is a bounce of the rigid contact,
    not a swing (the same rule ``touchdowns`` uses), so it counts as stance; an air at either end
    of the record is left as recorded. Duty factors and flight fractions are read from this, so a
    foot chattering on landing does not count as time in the air.
    """
    c = np.asarray(contact, dtype=bool).copy()
    t = np.asarray(time, dtype=float)
    for j in range(c.shape[1]):
        off = np.flatnonzero(c[:-1, j] & ~c[1:, j]) + 1     # first sample of each air
        on = np.flatnonzero(~c[:-1, j] & c[1:, j]) + 1      # first sample of each contact
        nxt = np.searchsorted(on, off)                       # the contact ending each air, len(on) if none
        ok = nxt < len(on)
        for a, b in zip(off[ok], on[nxt[ok]]):
            if t[b] - t[a] < min_air:
                c[a:b, j] = True
    return c


def touchdowns(contact: np.ndarray, time: np.ndarray, min_air: float = MIN_AIR) -> list[np.ndarray]:
    """Per leg: the times a foot lands after at least ``min_air`` s off the ground: the starts of
    its ``stance`` (rebounds filled), but not one that only ends an air the record began in."""
    s = stance(contact, time, min_air)
    out = []
    for j in range(s.shape[1]):
        on = np.flatnonzero(~s[:-1, j] & s[1:, j]) + 1
        if len(on) and not s[0, j]:
            on = on[1:]   # no lift-off before it
        out.append(np.asarray(time)[on].astype(float))
    return out


def order_string(offsets: dict[str, float], together: float) -> str:
    """Cyclic landing order read from LF, e.g. '(LF+RH)-RF-LH', from phase offsets in [0, 1)."""
    legs = sorted(offsets, key=lambda k: offsets[k])
    phases = [offsets[k] for k in legs]
    groups = [[legs[0]]]
    for k, a, b in zip(legs[1:], phases[:-1], phases[1:]):
        if b - a < together:
            groups[-1].append(k)
        else:
            groups.append([k])
    if len(groups) > 1 and phases[0] + 1.0 - phases[-1] < together:   # the cycle closes on LF's group
        groups[0] = groups.pop() + groups[0]
    start = next(i for i, g in enumerate(groups) if "LF" in g)
    groups = groups[start:] + groups[:start]
    fmt = [g[0] if len(g) == 1 else "(" + "+".join(sorted(g, key=LEGS.index)) + ")" for g in groups]
    return "-".join(fmt)


def stride_footfalls(td: list[np.ndarray], t0: float, t1: float, together: float) -> tuple[str, float, float]:
    """(footfall order, diagonality left, right) of the stride opened by LF's first touchdown in [t0, t1).

    The stride runs from that touchdown (phase 0) to LF's next one (phase 1); each other foot's
    phase comes from its touchdowns within a quarter stride either side of it, which a foot landing
    once per stride shows once or twice at the same phase (twice when it lands with LF: the
    strides' periods differ by a few ms). ('none', nan, nan) when a foot does not land, or lands at
    two phases more than ``together`` apart (twice in the stride)."""
    none = ("none", float("nan"), float("nan"))
    lf = td[LF][td[LF] >= t0]
    if len(lf) < 2 or lf[0] >= t1:
        return none
    a, b = lf[0], lf[1]
    period = b - a
    offsets = {"LF": 0.0}
    for leg, j in (("RF", RF), ("LH", LH), ("RH", RH)):
        t = td[j][(td[j] >= a - period / 4) & (td[j] < b + period / 4)]
        if len(t) == 0:
            return none
        ph = ((t - a) / period) % 1.0
        m = circular_mean(ph)
        if np.any(np.abs((ph - m + 0.5) % 1.0 - 0.5) >= together):
            return none
        offsets[leg] = m
    # fore touchdown after the ipsilateral hind one, as a phase in [0, 1): LH -> LF (LF at 0), RH -> RF
    left = (-offsets["LH"]) % 1.0
    right = (offsets["RF"] - offsets["RH"]) % 1.0
    return order_string(offsets, together), float(left), float(right)


def episode_footfalls(traces: dict, strides_: list, together: float) -> list[tuple[str, float, float]]:
    """``stride_footfalls`` of every stride (``gaits.Stride``, from its swing-onset start) of a record."""
    td = touchdowns(traces["legs/contact"], traces["time"])
    return [stride_footfalls(td, s.start, s.start + s.period, together) for s in strides_]


def circular_mean(phases) -> float:
    """Mean of phases in [0, 1) on the circle (0.99 and 0.01 average to 0, not 0.5); nan if none."""
    v = np.asarray([p for p in phases if np.isfinite(p)], dtype=float)
    if len(v) == 0:
        return float("nan")
    ang = np.angle(np.mean(np.exp(2j * np.pi * v)))
    return float((ang / (2 * np.pi)) % 1.0)


def footfall_gait(order: str) -> str:
    """The gait whose name implies this footfall order; 'other' for any other order, 'none' for none."""
    if order == "none":
        return "none"
    return FOOTFALL_GAIT.get(order, "other")


FOOTFALL_GAIT = {v: k for k, v in FOOTFALL_ORDER.items()}
