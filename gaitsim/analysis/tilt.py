"""Body tilt over each diagonal pair in the latter part of its stance (the paper's rule).

For each stride and pair, the pair's stance is the interval from the later of its two
legs' swing ends (both feet down per the CPG) to the earlier of its next swing onsets.
Its latter ``late_stance`` fraction is averaged: pitch (positive nose-down) and the load
difference fore - hind. Tilt: 'down' if mean pitch > +threshold, 'up' if < -threshold,
else 'level'. The rule predicts: up -> fore leg lifts first (lag > 0), down -> hind first.
"""
from __future__ import annotations

import numpy as np

from gaitsim.analysis.events import falling_edges, rising_edges
from gaitsim.analysis.gaits import PAIRS


def tilt_state(pitch: float, threshold: float) -> str:
    if not np.isfinite(pitch):
        return "none"
    if pitch > threshold:
        return "down"
    if pitch < -threshold:
        return "up"
    return "level"


def pair_stance_windows(swing: np.ndarray, time: np.ndarray, fore: int, hind: int
                        ) -> list[tuple[float, float]]:
    """(start, end) of each interval where both legs of a pair are in CPG stance, ending at a swing onset."""
    on = rising_edges(swing, time)
    off = falling_edges(swing, time)
    windows = []
    for t_end in np.sort(np.concatenate([on[fore], on[hind]])):
        starts = [off[j][off[j] < t_end] for j in (fore, hind)]
        if any(len(s) == 0 for s in starts):
            continue
        t_start = max(s[-1] for s in starts)
        # both in stance from t_start to t_end (no swing onset of the pair in between)
        if not any(((on[j] > t_start) & (on[j] < t_end)).any() for j in (fore, hind)):
            if t_end - t_start > 0:
                windows.append((float(t_start), float(t_end)))
    return sorted(set(windows))


def late_stance_tilts(traces: dict, late: float, threshold: float, t_from: float = 0.0) -> dict:
    """Per pair: arrays of (window end time, mean pitch, mean load fore-hind, tilt label)."""
    time = traces["time"]
    swing = traces["legs/swing"]
    pitch = traces["body/pitch"]
    load = traces["legs/load"]
    out = {}
    for name, (fore, hind) in PAIRS.items():
        rows = []
        for t0, t1 in pair_stance_windows(swing, time, fore, hind):
            if t1 < t_from:
                continue
            sel = (time >= t1 - late * (t1 - t0)) & (time < t1)
            if not sel.any():
                continue
            p = float(pitch[sel].mean())
            dl = float((load[sel, fore] - load[sel, hind]).mean())
            rows.append((t1, p, dl, tilt_state(p, threshold)))
        out[name] = rows
    return out


def stride_tilts(traces: dict, strides_: list, late: float, threshold: float) -> list[tuple]:
    """Per stride: (tilt pair1, tilt pair2, pitch1, pitch2, load diff1, load diff2).

    Pair 1's tilt is taken from its stance window that ends at its swing onset within the
    stride (around the RF onset); pair 2's from the window that ends around the LF onset.
    """
    rows = late_stance_tilts(traces, late, threshold)
    ends = {k: np.array([r[0] for r in v]) for k, v in rows.items()}
    out = []
    for s in strides_:
        t_pair1 = s.start + (s.phase[1] if np.isfinite(s.phase[1]) else 0.5) * s.period
        vals = []
        for name, t_on in (("pair1", t_pair1), ("pair2", s.start)):
            e = ends[name]
            if len(e) == 0:
                vals.append(None)
                continue
            i = int(np.argmin(np.abs(e - t_on)))
            vals.append(rows[name][i] if abs(e[i] - t_on) < 0.5 * s.period else None)
        a, b = vals
        out.append((a[3] if a else "none", b[3] if b else "none", a[1] if a else np.nan, b[1] if b else np.nan,
                    a[2] if a else np.nan, b[2] if b else np.nan))
    return out
