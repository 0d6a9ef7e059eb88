"""Body tilt over each diagonal pair during its common stance (the paper's rule).

For each stride and pair, the pair's two swing onsets are the ones the lag pairs (see
``gaits.strides``). The pair's common stance runs from the later of the two legs' previous
swing ends (both feet down, per the CPG) to the earlier of those onsets. Its latter
``late`` fraction is averaged: pitch (positive nose-down) and the load difference fore - hind.
Tilt: 'down' if mean pitch > +threshold, 'up' if < -threshold, else 'level'. The rule predicts:
up -> fore leg lifts first (lag > 0), down -> hind leg first.
"""
from __future__ import annotations

import numpy as np

from gaitsim.analysis.events import falling_edges, swing_ends
from gaitsim.analysis.gaits import PAIRS


def tilt_state(pitch: float, threshold: float) -> str:
    if not np.isfinite(pitch):
        return "none"
    if pitch > threshold:
        return "down"
    if pitch < -threshold:
        return "up"
    return "level"


def pair_window(ends_fore: np.ndarray, ends_hind: np.ndarray, t_fore: float, t_hind: float
                ) -> tuple[float, float] | None:
    """Common stance of a pair before its lift-offs at t_fore and t_hind (None if there is none)."""
    if not (np.isfinite(t_fore) and np.isfinite(t_hind)):
        return None
    prev = []
    for ends, t_on in ((ends_fore, t_fore), (ends_hind, t_hind)):
        before = ends[ends < t_on]
        if len(before) == 0:
            return None
        prev.append(before[-1])
    start, end = max(prev), min(t_fore, t_hind)
    return (float(start), float(end)) if end > start else None


def stride_tilts(traces: dict, strides_: list, late: float, threshold: float) -> list[tuple]:
    """Per stride: (tilt pair1, tilt pair2, pitch1, pitch2, load diff1, load diff2), nan/'none' if no window."""
    time, pitch, load = traces["time"], traces["body/pitch"], traces["legs/load"]
    ends = falling_edges(traces["legs/swing"], time)
    out = []
    for s in strides_:
        row = {}
        for name, (fore, hind) in PAIRS.items():
            on = s.pair_onsets(name)
            w = pair_window(ends[fore], ends[hind], *on) if on is not None else None
            p = dl = np.nan
            if w is not None:
                t0, t1 = w
                # the samples in [t1 - late (t1 - t0), t1): a slice of the sorted time, not a mask of all of it
                i0, i1 = np.searchsorted(time, (t1 - late * (t1 - t0), t1))
                if i1 > i0:
                    p = float(pitch[i0:i1].mean())
                    dl = float((load[i0:i1, fore] - load[i0:i1, hind]).mean())
            row[name] = (tilt_state(p, threshold), p, dl)
        a, b = row["pair1"], row["pair2"]
        out.append((a[0], b[0], a[1], b[1], a[2], b[2]))
    return out


def stance_differences(traces: dict, strides_: list) -> list[tuple[float, float]]:
    """Per stride: (pair1, pair2) fore minus hind stance duration, as a fraction of the stride (nan without both).

    Each leg's stance (the CPG's: flexor off) runs from its previous swing end (``events.swing_ends``) to the
    swing onset the pair's lag takes. The load feedback acts on the stance: a more loaded leg's flexor is held
    down longer (eq. 1), so the rule's mechanism predicts a longer fore stance (> 0) over a nose-down pair. The
    lag is the touchdown offset minus this (lag = hind lift-off - fore lift-off = (hind touchdown - fore
    touchdown) - (fore stance - hind stance)), so a pair can lag against its tilt while its loads still
    lengthen the right leg's stance: the offset it landed with outweighs the feedback's difference."""
    ends = swing_ends(traces)
    out = []
    for s in strides_:
        row = []
        for name, (fore, hind) in PAIRS.items():
            on = s.pair_onsets(name)
            d = np.nan
            if on is not None:
                stance = []
                for leg, t_on in zip((fore, hind), on):
                    before = ends[leg][ends[leg] < t_on]
                    stance.append(t_on - before[-1] if len(before) else np.nan)
                d = (stance[0] - stance[1]) / s.period
            row.append(float(d))
        out.append(tuple(row))
    return out
