"""Matsuoka half-centre CPG network, one oscillator per leg, as a pure step function.

For leg i and half-centre m in {e (extensor, stance), f (flexor, swing)}::

    Tr du_m,i/dt = -u_m,i + c y_m',i + a y_m,contra(i) + b y_m,ipsi(i) - beta v_m,i + s + feed_m,i
    Ta dv_m,i/dt = -v_m,i + y_m,i,         y = max(0, u)

Contralateral pairs (weight a): LF-RF, LH-RH. Ipsilateral pairs (weight b): LF-LH, RF-RH.
There is no diagonal connection: with a, b < 0 the network settles into a trot by itself.

Plain Python floats in tuples, not numpy: for 8 neurons this is several times faster per
step (measured), and the step runs once per physics step.
"""
from __future__ import annotations

import random
from typing import NamedTuple

# Leg order is gaitsim.LEGS = (LF, RF, LH, RH).
CONTRA = (1, 0, 3, 2)
IPSI = (2, 3, 0, 1)


class CPGState(NamedTuple):
    ue: tuple[float, float, float, float]
    uf: tuple[float, float, float, float]
    ve: tuple[float, float, float, float]
    vf: tuple[float, float, float, float]

    @property
    def ye(self) -> tuple[float, ...]:
        return tuple(u if u > 0.0 else 0.0 for u in self.ue)

    @property
    def yf(self) -> tuple[float, ...]:
        return tuple(u if u > 0.0 else 0.0 for u in self.uf)

    @property
    def swing(self) -> tuple[bool, ...]:
        """A leg is in swing while its flexor output is positive (the paper's phase rule)."""
        return tuple(u > 0.0 for u in self.uf)


class CPGWeights(NamedTuple):
    ta: float
    beta: float
    a: float
    b: float
    c: float


def initial_state(seed: int, noise: float) -> CPGState:
    """The seeded initial activity: every u and v drawn uniformly from [0, noise]."""
    rng = random.Random(seed)
    draw = lambda: tuple(rng.uniform(0.0, noise) for _ in range(4))  # noqa: E731
    return CPGState(draw(), draw(), draw(), draw())


def cpg_step(state: CPGState, w: CPGWeights, s: float, tr: float,
             feed_e, feed_f, dt: float) -> CPGState:
    """One explicit-Euler step of the network (dt well below Tr; 1 ms vs 47 ms)."""
    ue, uf, ve, vf = state
    ye = [u if u > 0.0 else 0.0 for u in ue]
    yf = [u if u > 0.0 else 0.0 for u in uf]
    kr = dt / tr
    ka = dt / w.ta
    a, b, c, beta = w.a, w.b, w.c, w.beta
    nue, nuf, nve, nvf = [], [], [], []
    for i in range(4):
        j, k = CONTRA[i], IPSI[i]
        due = -ue[i] + c * yf[i] + a * ye[j] + b * ye[k] - beta * ve[i] + s + feed_e[i]
        duf = -uf[i] + c * ye[i] + a * yf[j] + b * yf[k] - beta * vf[i] + s + feed_f[i]
        nue.append(ue[i] + kr * due)
        nuf.append(uf[i] + kr * duf)
        nve.append(ve[i] + ka * (ye[i] - ve[i]))
        nvf.append(vf[i] + ka * (yf[i] - vf[i]))
    return CPGState(tuple(nue), tuple(nuf), tuple(nve), tuple(nvf))
