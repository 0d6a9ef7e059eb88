"""Noise on the load sensors: what a real tactile sensor adds to the contact force it reads.

The paper's feet carry tactile sensors; the simulated foot reports the exact contact normal force.
To ask whether the emergent gaits hinge on that exactness, ``feedback.load_noise`` adds zero-mean
Gaussian noise to each foot's load *before* the feedback (the CPG sees it; the recorded
``legs/load`` stays the physical force, ``legs/load_feedback`` holds what the CPG got).

The noise is an Ornstein-Uhlenbeck process per foot, independent between feet, with standard
deviation ``sigma`` (N) and correlation time ``tau`` (s): a sensor's noise band-limited to about
1 / (2 pi tau). ``tau = 0`` gives white noise at the physics step, which the CPG's rise time
(Tr = 47 ms) averages away almost entirely, hence the default of 10 ms. The noise is not clipped:
a reading below zero is kept, so the noise adds no mean load (clipping at 0 would add about
0.4 sigma in every swing, a bias rather than noise).

It is drawn from its own random stream, ``numpy.random.default_rng([seed, 1])``, so the same seed
gives the same noise and the CPG's initial state (gaitsim.cpg.initial_state) is untouched by it.
"""
from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

NOISE_STREAM = 1   # the second entry of the seed list: tells this stream from any other drawn from `seed`


class NoiseParams(NamedTuple):
    decay: float    # per step: exp(-dt / tau) (0 for white noise)
    gain: float     # per step: sigma * sqrt(1 - decay^2), so the stationary deviation is sigma
    sigma: float


def noise_params(sigma: float, tau: float, dt: float) -> NoiseParams:
    decay = 0.0 if tau == 0 else math.exp(-dt / tau)
    return NoiseParams(decay, sigma * math.sqrt(1.0 - decay * decay), sigma)


def noise_step(noise: tuple, unit_normals, p: NoiseParams) -> tuple:
    """One exact step of the Ornstein-Uhlenbeck process (pure: the normals are passed in)."""
    return tuple(p.decay * n + p.gain * xi for n, xi in zip(noise, unit_normals))


class LoadNoise:
    """The four feet's sensor noise over one episode: ``add(load)`` advances it one physics step
    and returns the load as the sensors read it."""

    def __init__(self, sigma: float, tau: float, dt: float, seed: int):
        self.params = noise_params(sigma, tau, dt)
        self._rng = np.random.default_rng([seed, NOISE_STREAM])
        self.value = tuple(sigma * x for x in self._rng.standard_normal(4))  # starts stationary

    def add(self, load: tuple) -> tuple:
        read = tuple(f + n for f, n in zip(load, self.value))
        self.value = noise_step(self.value, self._rng.standard_normal(4), self.params)
        return read


def load_noise_for(cfg) -> LoadNoise | None:
    """The episode's load noise, or None when ``feedback.load_noise`` is 0 (no random draw at all,
    so a noiseless episode is bit for bit what it was before the option existed)."""
    fb = cfg.feedback
    if fb.load_noise == 0:
        return None
    return LoadNoise(fb.load_noise, fb.load_noise_tau, cfg.physics.timestep, cfg.seed)
