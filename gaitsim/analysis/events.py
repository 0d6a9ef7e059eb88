"""Footfall events from recorded boolean traces."""
from __future__ import annotations

import numpy as np


def _rising_index(flags: np.ndarray) -> list[np.ndarray]:
    """Per column of a (T, n) boolean array: the sample indices where it turns False -> True."""
    f = np.asarray(flags, dtype=bool)
    return [np.flatnonzero(~f[:-1, j] & f[1:, j]) + 1 for j in range(f.shape[1])]


def rising_edges(flags: np.ndarray, time: np.ndarray) -> list[np.ndarray]:
    """Per column of a (T, 4) boolean array: times where it turns False -> True."""
    return [time[idx] for idx in _rising_index(flags)]


def swing_onsets(traces: dict) -> list[np.ndarray]:
    """Per leg: the times the CPG's swing phase starts (flexor output y_f turning positive).

    The record's swing flag is sampled at the record rate (2 ms by default: about 0.01 of a fast
    stride, a step that would move a lag across the 0.05 level threshold). The onset is refined
    below one sample by extending the flexor's rise over its first two positive samples back to
    zero (y_f rises smoothly from 0 at the onset), kept inside the sample interval where the flag
    turned. Without ``cpg/flexor`` the sampled flag's edges are returned."""
    time, yf = traces["time"], traces.get("cpg/flexor")
    if yf is None or len(time) < 3:
        return rising_edges(traces["legs/swing"], time)
    yf = np.asarray(yf)
    out = []
    for j, idx in enumerate(_rising_index(traces["legs/swing"])):
        t_on = time[idx].astype(float)
        ok = idx + 1 < len(time)
        i = idx[ok]
        dt = time[i] - time[i - 1]
        slope = (yf[i + 1, j] - yf[i, j]) / (time[i + 1] - time[i])
        back = np.where(slope > 0, yf[i, j] / np.where(slope > 0, slope, 1.0), 0.0)
        t_on[ok] = time[i] - np.clip(back, 0.0, dt)
        out.append(t_on)
    return out


def swing_ends(traces: dict) -> list[np.ndarray]:
    """Per leg: the times the CPG's swing phase ends (flexor output y_f falling to zero), refined below one
    sample as ``swing_onsets`` refines the onsets: the flexor's fall over its last two positive samples extended
    forward to zero, kept inside the sample interval where the flag turned. Without ``cpg/flexor`` the sampled
    flag's falling edges are returned."""
    time, yf = traces["time"], traces.get("cpg/flexor")
    swing = np.asarray(traces["legs/swing"], dtype=bool)
    if yf is None or len(time) < 3:
        return falling_edges(swing, time)
    yf = np.asarray(yf)
    out = []
    for j, idx in enumerate(_rising_index(~swing)):
        t_end = time[idx].astype(float)
        ok = idx >= 2
        i = idx[ok]   # the first sample out of swing; i - 1 and i - 2 the last two in it
        dt = time[i] - time[i - 1]
        slope = (yf[i - 1, j] - yf[i - 2, j]) / (time[i - 1] - time[i - 2])
        ahead = np.where(slope < 0, yf[i - 1, j] / np.where(slope < 0, -slope, 1.0), dt)
        t_end[ok] = time[i - 1] + np.clip(ahead, 0.0, dt)
        out.append(t_end)
    return out


def falling_edges(flags: np.ndarray, time: np.ndarray) -> list[np.ndarray]:
    return rising_edges(~np.asarray(flags, dtype=bool), time)


def wrap(phase):
    """Wrap a phase (fraction of a stride) into [-0.5, 0.5)."""
    return (np.asarray(phase) + 0.5) % 1.0 - 0.5
