"""Footfall events from recorded boolean traces."""
from __future__ import annotations

import numpy as np


def rising_edges(flags: np.ndarray, time: np.ndarray) -> list[np.ndarray]:
    """Per column of a (T, 4) boolean array: times where it turns False -> True."""
    f = np.asarray(flags, dtype=bool)
    out = []
    for j in range(f.shape[1]):
        idx = np.flatnonzero(~f[:-1, j] & f[1:, j]) + 1
        out.append(time[idx])
    return out


def falling_edges(flags: np.ndarray, time: np.ndarray) -> list[np.ndarray]:
    return rising_edges(~np.asarray(flags, dtype=bool), time)


def wrap(phase):
    """Wrap a phase (fraction of a stride) into [-0.5, 0.5)."""
    return (np.asarray(phase) + 0.5) % 1.0 - 0.5
