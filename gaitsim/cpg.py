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
    """One explicit-Euler step of the network (dt well below Tr; 0.5 ms vs 47 ms).

    Written out neuron by neuron: the episode calls it once per physics step and the written-out
    form takes half the time of a loop over the legs (measured, benchmarks/episode_speed.py).
    Leg i's partners are CONTRA[i] (weight a) and IPSI[i] (weight b): LF = 0 with RF = 1 and LH = 2,
    RF with LF and RH = 3, LH with RH and LF, RH with LH and RF. tests/test_cpg.py keeps it equal,
    bit for bit, to the same step written as a loop over the legs and CONTRA / IPSI.
    """
    ue0, ue1, ue2, ue3 = ue = state.ue
    uf0, uf1, uf2, uf3 = uf = state.uf
    ve0, ve1, ve2, ve3 = state.ve
    vf0, vf1, vf2, vf3 = state.vf
    e0, e1, e2, e3 = (u if u > 0.0 else 0.0 for u in ue)   # y = max(0, u)
    f0, f1, f2, f3 = (u if u > 0.0 else 0.0 for u in uf)
    xe0, xe1, xe2, xe3 = feed_e
    xf0, xf1, xf2, xf3 = feed_f
    kr = dt / tr
    ka = dt / w.ta
    a, b, c, beta = w.a, w.b, w.c, w.beta
    return CPGState(
        (ue0 + kr * (-ue0 + c * f0 + a * e1 + b * e2 - beta * ve0 + s + xe0),
         ue1 + kr * (-ue1 + c * f1 + a * e0 + b * e3 - beta * ve1 + s + xe1),
         ue2 + kr * (-ue2 + c * f2 + a * e3 + b * e0 - beta * ve2 + s + xe2),
         ue3 + kr * (-ue3 + c * f3 + a * e2 + b * e1 - beta * ve3 + s + xe3)),
        (uf0 + kr * (-uf0 + c * e0 + a * f1 + b * f2 - beta * vf0 + s + xf0),
         uf1 + kr * (-uf1 + c * e1 + a * f0 + b * f3 - beta * vf1 + s + xf1),
         uf2 + kr * (-uf2 + c * e2 + a * f3 + b * f0 - beta * vf2 + s + xf2),
         uf3 + kr * (-uf3 + c * e3 + a * f2 + b * f1 - beta * vf3 + s + xf3)),
        (ve0 + ka * (e0 - ve0), ve1 + ka * (e1 - ve1), ve2 + ka * (e2 - ve2), ve3 + ka * (e3 - ve3)),
        (vf0 + ka * (f0 - vf0), vf1 + ka * (f1 - vf1), vf2 + ka * (f2 - vf2), vf3 + ka * (f3 - vf3)))

